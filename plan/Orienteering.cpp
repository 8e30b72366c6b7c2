#include "plan/Orienteering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Error.hpp"

namespace heatcover::plan {

OrienteeringProblem::OrienteeringProblem(std::vector<Node> customers,
                                         std::vector<OrienteeringVehicle> vehicles)
    : customers_(int(customers.size())), nodes_(std::move(customers)), vehicles_(std::move(vehicles)) {
  if (vehicles_.empty()) fail(ExitCode::Internal, "", "orienteering problem without vehicles");
  free_end_.assign(nodes_.size(), 0);
  for (const auto& v : vehicles_) {
    nodes_.push_back({v.start_x, v.start_y, 0});
    free_end_.push_back(0);
    nodes_.push_back({v.has_end ? v.end_x : v.start_x, v.has_end ? v.end_y : v.start_y, 0});
    free_end_.push_back(v.has_end ? 0 : 1);
  }
}

double OrienteeringProblem::straight_dist(int a, int b) const {
  if (a == b || free_end_[a] || free_end_[b]) return 0;
  const double dx = nodes_[a].x - nodes_[b].x, dy = nodes_[a].y - nodes_[b].y;
  return std::sqrt(dx * dx + dy * dy);
}

void OrienteeringProblem::build_matrix() {
  const size_t n = nodes_.size();
  matrix_.clear();
  // Doubles, so that budgets like Chao's tmax are checked without rounding drift.
  std::vector<double> m(n * n, 0.0);
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b)
      if (a != b && !free_end_[a] && !free_end_[b]) m[a * n + b] = located_dist(int(a), int(b));
  matrix_ = std::move(m);
}

void OrienteeringProblem::build_neighbours(int k, double max_radius) {
  const int n = node_count();
  neighbours_.assign(n, {});
  complete_ = k >= n;
  if (k >= n) {
    for (int a = 0; a < n; ++a) {
      if (free_end_[a]) continue;
      auto& list = neighbours_[a];
      for (int b = 0; b < n; ++b)
        if (b != a && !free_end_[b]) list.push_back(b);
      std::sort(list.begin(), list.end(), [&](int x, int y) {
        const double dx = dist(a, x), dy = dist(a, y);
        return dx != dy ? dx < dy : x < y;
      });
    }
    return;
  }
  // Bucket grid over the located nodes, cell side = max(radius, spacing guess).
  double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
  for (int a = 0; a < n; ++a) {
    if (free_end_[a]) continue;
    minx = std::min(minx, nodes_[a].x), maxx = std::max(maxx, nodes_[a].x);
    miny = std::min(miny, nodes_[a].y), maxy = std::max(maxy, nodes_[a].y);
  }
  const double side = 2.0;
  const int bw = std::max(1, int((maxx - minx) / side) + 1), bh = std::max(1, int((maxy - miny) / side) + 1);
  std::vector<std::vector<int>> bucket(size_t(bw) * bh);
  auto bx = [&](double x) { return std::min(bw - 1, int((x - minx) / side)); };
  auto by = [&](double y) { return std::min(bh - 1, int((y - miny) / side)); };
  for (int a = 0; a < n; ++a)
    if (!free_end_[a]) bucket[size_t(by(nodes_[a].y)) * bw + bx(nodes_[a].x)].push_back(a);
  std::vector<std::pair<double, int>> cand;
  for (int a = 0; a < n; ++a) {
    if (free_end_[a]) continue;
    const int cx = bx(nodes_[a].x), cy = by(nodes_[a].y);
    cand.clear();
    // Grow the ring until k candidates are known to be the nearest (ring r covers all
    // points within distance (r) * side) or the radius is exhausted.
    for (int r = 0;; ++r) {
      for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x) {
          if (std::max(std::abs(y - cy), std::abs(x - cx)) != r) continue;
          if (x < 0 || y < 0 || x >= bw || y >= bh) continue;
          for (int b : bucket[size_t(y) * bw + x]) {
            if (b == a) continue;
            const double dx = nodes_[a].x - nodes_[b].x, dy = nodes_[a].y - nodes_[b].y;
            const double d = std::sqrt(dx * dx + dy * dy);
            if (d <= max_radius) cand.push_back({d, b});
          }
        }
      const double covered = r * side;
      size_t within = 0;
      for (auto& c : cand) within += c.first <= covered;
      if (within >= size_t(k) || covered > max_radius || (r > bw && r > bh)) break;
    }
    if (cand.size() > size_t(k)) {
      std::partial_sort(cand.begin(), cand.begin() + k, cand.end());
      cand.resize(k);
    } else {
      std::sort(cand.begin(), cand.end());
    }
    auto& list = neighbours_[a];
    for (auto& c : cand) list.push_back(c.second);
  }
}

double orienteering_route_length(const OrienteeringProblem& p, int k, const std::vector<int>& route) {
  double len = 0;
  int prev = p.start_node(k);
  for (int u : route) {
    len += p.dist(prev, u);
    prev = u;
  }
  return len + p.dist(prev, p.end_node(k));
}

double orienteering_score(const OrienteeringProblem& p, const OrienteeringSolution& s) {
  double sc = 0;
  for (const auto& r : s.routes)
    for (int u : r) sc += p.score(u);
  return sc;
}

bool orienteering_feasible(const OrienteeringProblem& p, const OrienteeringSolution& s) {
  if (int(s.routes.size()) != p.vehicle_count()) return false;
  std::vector<uint8_t> seen(p.customer_count(), 0);
  for (int k = 0; k < p.vehicle_count(); ++k) {
    for (int u : s.routes[k]) {
      if (u < 0 || u >= p.customer_count() || seen[u]) return false;
      seen[u] = 1;
    }
    // An empty route is a vehicle that stays on the ground: always feasible.
    if (!s.routes[k].empty() &&
        !p.vehicle(k).budget.fits(orienteering_route_length(p, k, s.routes[k]), int(s.routes[k].size())))
      return false;
  }
  return true;
}

}  // namespace heatcover::plan
