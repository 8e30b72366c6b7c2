#include "plan/BoxSums.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace heatcover::plan {

BoxSums::BoxSums(const HeatGraph& g, const CoveredSet& covered)
    : g_(g), covered_(covered), rows_(g.rows()), cols_(g.cols()),
      // Left uninitialised on purpose: a row is written when first used.
      sum_(new int64_t[size_t(rows_) * (size_t(cols_) + 1)]),
      count_(new int32_t[size_t(rows_) * (size_t(cols_) + 1)]),
      ready_(size_t(rows_), 0) {}

void BoxSums::ensure_row(int r) {
  if (ready_[size_t(r)]) return;
  ready_[size_t(r)] = 1;
  const size_t base = size_t(r) * (size_t(cols_) + 1);
  int64_t s = 0;
  int32_t n = 0;
  sum_[base] = 0;
  count_[base] = 0;
  for (int c = 0; c < cols_; ++c) {
    const Cell cell{r, c};
    if (g_.usable(cell) && !covered_.covered(cell)) {
      s += std::llround(g_.reward(cell) * 1e6);
      ++n;
    }
    sum_[base + c + 1] = s;
    count_[base + c + 1] = n;
  }
}

void BoxSums::cover(Cell c) {
  // A row built later reads the CLOSE set, which already holds c.
  if (!ready_[size_t(c.row)] || !g_.usable(c)) return;
  const size_t base = size_t(c.row) * (size_t(cols_) + 1);
  const int64_t v = std::llround(g_.reward(c) * 1e6);
  for (int k = c.col + 1; k <= cols_; ++k) {
    sum_[base + k] -= v;
    count_[base + k] -= 1;
  }
}

double BoxSums::mean(Cell c, int box) {
  const int h = std::max(0, box / 2);
  const int r0 = std::max(0, c.row - h), r1 = std::min(rows_ - 1, c.row + h);
  const int c0 = std::max(0, c.col - h), c1 = std::min(cols_ - 1, c.col + h);
  if (r0 > r1 || c0 > c1) return -std::numeric_limits<double>::infinity();
  int64_t s = 0;
  int64_t n = 0;
  for (int r = r0; r <= r1; ++r) {
    ensure_row(r);
    const size_t base = size_t(r) * (size_t(cols_) + 1);
    s += sum_[base + c1 + 1] - sum_[base + c0];
    n += count_[base + c1 + 1] - count_[base + c0];
  }
  return n ? double(s) / double(n) * 1e-6 : -std::numeric_limits<double>::infinity();
}

}  // namespace heatcover::plan
