#include "plan/RandomMaps.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace heatcover::plan {
namespace {
constexpr float kLevels[5] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
}

std::vector<float> random_heat(int rows, int cols, MapKind kind, uint64_t seed) {
  Rng rng(seed);
  const size_t n = size_t(rows) * cols;
  std::vector<float> heat(n);
  if (kind == MapKind::Independent) {
    for (auto& h : heat) h = kLevels[rng.below(5)];
    return heat;
  }
  if (kind == MapKind::Continuous) {
    for (auto& h : heat) h = float(rng.uniform());
    return heat;
  }
  std::vector<double> field(n, 0.0);
  const long bumps = std::max(1L, long(n / 100));
  for (long b = 0; b < bumps; ++b) {
    const double cr = rng.uniform() * rows, cc = rng.uniform() * cols;
    const double sigma = 2.0 + 4.0 * rng.uniform();
    const double amp = 0.5 + 0.5 * rng.uniform();
    const int reach = int(std::ceil(3 * sigma));
    const int r0 = std::max(0, int(cr) - reach), r1 = std::min(rows - 1, int(cr) + reach);
    const int c0 = std::max(0, int(cc) - reach), c1 = std::min(cols - 1, int(cc) + reach);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const double dr = r + 0.5 - cr, dc = c + 0.5 - cc;
        field[size_t(r) * cols + c] += amp * std::exp(-(dr * dr + dc * dc) / (2 * sigma * sigma));
      }
  }
  double peak = 0;
  for (double v : field) peak = std::max(peak, v);
  for (auto& v : field) v += 0.1 * std::max(peak, 1e-9) * rng.uniform();
  // Quantile cut into five equal shares; ties resolved by cell index for determinism.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return field[a] < field[b]; });
  for (size_t k = 0; k < n; ++k) heat[order[k]] = kLevels[std::min<size_t>(4, k * 5 / n)];
  return heat;
}

HeatGraph random_heat_graph(int rows, int cols, MapKind kind, uint64_t seed) {
  return HeatGraph(rows, cols, random_heat(rows, cols, kind, seed));
}

std::vector<Cell> random_start_cells(const HeatGraph& g, int n, uint64_t seed) {
  Rng rng(seed);
  std::vector<int> usable;
  for (int i = 0; i < g.rows() * g.cols(); ++i)
    if (g.usable(g.cell(i))) usable.push_back(i);
  std::vector<Cell> out;
  if (usable.empty()) return out;
  std::set<int> taken;
  for (int k = 0; k < n; ++k) {
    int idx = usable[rng.below(usable.size())];
    // Distinct while there are enough cells: redraw a few times, then accept a repeat.
    for (int tries = 0; taken.count(idx) && tries < 64 && taken.size() < usable.size(); ++tries)
      idx = usable[rng.below(usable.size())];
    taken.insert(idx);
    out.push_back(g.cell(idx));
  }
  return out;
}

}  // namespace heatcover::plan
