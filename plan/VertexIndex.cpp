#include "plan/VertexIndex.hpp"

#include <algorithm>
#include <cmath>

namespace heatcover::plan {

VertexIndex::VertexIndex(const HeatGraph& g, const CoveredSet& covered, double r_th, int bucket_cells)
    : g_(g), covered_(covered), b_(std::max(1, bucket_cells)) {
  brows_ = (g.rows() + b_ - 1) / b_;
  bcols_ = (g.cols() + b_ - 1) / b_;
  buckets_.resize(size_t(brows_) * bcols_);
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const Cell cell{r, c};
      if (!g.usable(cell) || g.reward(cell) < r_th || covered.covered(cell)) continue;
      buckets_[size_t(r / b_) * bcols_ + c / b_].push_back(g.index(cell));
      ++live_;
    }
}

std::optional<Cell> VertexIndex::nearest(Cell from, double max_distance,
                                         const std::function<bool(Cell)>& accept,
                                         const std::function<double(Cell)>& tie_score) {
  if (live_ == 0 || !(max_distance >= 0)) return std::nullopt;
  const int br = from.row / b_, bc = from.col / b_;
  const double max_d2 = max_distance * max_distance + 1e-9;
  long best_d2 = -1;
  int best_index = -1;
  double best_tie = 0;
  const int max_ring = std::max(std::max(br, brows_ - 1 - br), std::max(bc, bcols_ - 1 - bc));
  auto scan = [&](int rr, int cc) {
    if (rr < 0 || cc < 0 || rr >= brows_ || cc >= bcols_) return;
    std::vector<int>& bucket = buckets_[size_t(rr) * bcols_ + cc];
    for (size_t i = 0; i < bucket.size();) {
      const Cell c = g_.cell(bucket[i]);
      if (covered_.covered(c)) {  // lazy deletion
        bucket[i] = bucket.back();
        bucket.pop_back();
        --live_;
        continue;
      }
      ++i;
      const long dr = c.row - from.row, dc = c.col - from.col;
      const long d2 = dr * dr + dc * dc;
      if (double(d2) > max_d2) continue;
      if (best_d2 >= 0 && d2 > best_d2) continue;
      const int idx = g_.index(c);
      if (best_d2 >= 0 && d2 == best_d2) {
        // Same distance: compare the tie score before the (more expensive) accept test.
        const double t = tie_score(c);
        if (t < best_tie || (t == best_tie && idx > best_index)) continue;
        if (!accept(c)) continue;
        best_tie = t;
        best_index = idx;
        continue;
      }
      if (!accept(c)) continue;
      best_d2 = d2;
      best_index = idx;
      best_tie = tie_score(c);
    }
  };
  for (int k = 0; k <= max_ring; ++k) {
    // Every vertex in ring k is at least (k-1)*b+1 cells away (Chebyshev <= Euclidean).
    const double lower = k == 0 ? 0.0 : double(k - 1) * b_ + 1;
    if (lower * lower > max_d2) break;
    if (best_d2 >= 0 && double(best_d2) < lower * lower) break;
    if (k == 0) {
      scan(br, bc);
    } else {
      for (int cc = bc - k; cc <= bc + k; ++cc) {
        scan(br - k, cc);
        scan(br + k, cc);
      }
      for (int rr = br - k + 1; rr <= br + k - 1; ++rr) {
        scan(rr, bc - k);
        scan(rr, bc + k);
      }
    }
    if (live_ == 0) break;
  }
  if (best_index < 0) return std::nullopt;
  return g_.cell(best_index);
}

}  // namespace heatcover::plan
