#include "plan/Transit.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace heatcover::plan {
namespace {

double octile(Cell a, Cell b) {
  const double dr = std::abs(a.row - b.row), dc = std::abs(a.col - b.col);
  return std::max(dr, dc) + (std::sqrt(2.0) - 1.0) * std::min(dr, dc);
}

}  // namespace

std::vector<Cell> GridTransit::grid_path(Cell a, Cell b) const {
  const int n = g_.rows() * g_.cols();
  std::vector<double> dist(n, kUnreachable);
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Item = std::pair<double, int>;  // (f, index)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int ia = g_.index(a), ib = g_.index(b);
  dist[ia] = 0;
  open.push({octile(a, b), ia});
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == ib) break;
    const Cell c = g_.cell(i);
    for (int k = 0; k < 8; ++k) {
      const Cell nb{c.row + kNeighbourDr[k], c.col + kNeighbourDc[k]};
      if (!g_.usable(nb)) continue;
      const bool diagonal = kNeighbourDr[k] != 0 && kNeighbourDc[k] != 0;
      if (diagonal && (g_.blocked({c.row + kNeighbourDr[k], c.col}) || g_.blocked({c.row, c.col + kNeighbourDc[k]})))
        continue;
      const int j = g_.index(nb);
      const double d = dist[i] + (diagonal ? std::sqrt(2.0) : 1.0);
      if (d < dist[j] - 1e-12) {
        dist[j] = d;
        parent[j] = i;
        open.push({d + octile(nb, b), j});
      }
    }
  }
  if (!closed[ib]) return {};
  std::vector<Cell> p;
  for (int i = ib; i != -1; i = parent[i]) p.push_back(g_.cell(i));
  std::reverse(p.begin(), p.end());
  return p;
}

std::vector<Cell> GridTransit::path(Cell a, Cell b) const {
  // Canonical direction (smaller index first) so that a -> b and b -> a are the same
  // polyline and length() is symmetric.
  if (g_.index(b) < g_.index(a)) {
    std::vector<Cell> p = path(b, a);
    std::reverse(p.begin(), p.end());
    return p;
  }
  if (a == b) return {a};
  if (!g_.usable(a) || !g_.usable(b)) return {};
  if (g_.segment_clear(a, b)) return {a, b};
  const std::vector<Cell> grid = grid_path(a, b);
  if (grid.empty()) return {};
  // String pulling: the farthest clear cell (within 64 path cells) from each kept one.
  std::vector<Cell> out{grid.front()};
  size_t i = 0;
  while (i + 1 < grid.size()) {
    size_t j = std::min(grid.size() - 1, i + 64);
    while (j > i + 1 && !g_.segment_clear(grid[i], grid[j])) --j;
    out.push_back(grid[j]);
    i = j;
  }
  return out;
}

double GridTransit::length(Cell a, Cell b) const {
  if (a == b) return 0;
  if (!g_.has_blocked()) return step_length(a, b);
  int ia = g_.index(a), ib = g_.index(b);
  if (ia > ib) std::swap(ia, ib);
  const uint64_t key = (uint64_t(uint32_t(ia)) << 32) | uint32_t(ib);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const std::vector<Cell> p = path(g_.cell(ia), g_.cell(ib));
  double len = kUnreachable;
  if (!p.empty()) {
    len = 0;
    for (size_t k = 1; k < p.size(); ++k) len += step_length(p[k - 1], p[k]);
  }
  cache_.emplace(key, len);
  return len;
}

HomeField::HomeField(const HeatGraph& g, Cell home) : cols_(g.cols()) {
  dist_.assign(size_t(g.rows()) * g.cols(), GridTransit::kUnreachable);
  if (!g.usable(home)) return;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist_[size_t(g.index(home))] = 0;
  open.push({0.0, g.index(home)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist_[size_t(i)]) continue;
    const Cell c = g.cell(i);
    for (int k = 0; k < 8; ++k) {
      const Cell nb{c.row + kNeighbourDr[k], c.col + kNeighbourDc[k]};
      if (!g.usable(nb)) continue;
      const bool diagonal = kNeighbourDr[k] != 0 && kNeighbourDc[k] != 0;
      if (diagonal && (g.blocked({c.row + kNeighbourDr[k], c.col}) || g.blocked({c.row, c.col + kNeighbourDc[k]})))
        continue;
      const double nd = d + (diagonal ? std::sqrt(2.0) : 1.0);
      const size_t j = size_t(g.index(nb));
      if (nd < dist_[j] - 1e-12) {
        dist_[j] = nd;
        open.push({nd, int(j)});
      }
    }
  }
}

}  // namespace heatcover::plan
