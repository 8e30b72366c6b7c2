#include "plan/HeatGraph.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"

namespace heatcover::plan {

const int kNeighbourDr[8] = {-1, -1, 0, 1, 1, 1, 0, -1};
const int kNeighbourDc[8] = {0, 1, 1, 1, 0, -1, -1, -1};

double reward_from_heat(double heat) {
  // The paper singles out heat 1.0 (its top class) with r = 10; 10*1-2 would be 8.
  if (heat >= 1.0 - 1e-6) return 10.0;
  return 10.0 * heat - 2.0;
}

double step_length(Cell a, Cell b) {
  const double dr = a.row - b.row;
  const double dc = a.col - b.col;
  if (dr == 0 || dc == 0) return std::fabs(dr + dc);  // exact for straight moves
  return std::sqrt(dr * dr + dc * dc);
}

HeatGraph::HeatGraph(int rows, int cols, const std::vector<float>& heat)
    : rows_(rows), cols_(cols) {
  if (rows <= 0 || cols <= 0 || heat.size() != size_t(rows) * size_t(cols))
    fail(ExitCode::Internal, "", "heat grid size does not match rows x cols");
  heat_ = heat;
  reward_.assign(heat.size(), 0.0);
  in_graph_.assign(heat.size(), 0);
  blocked_.assign(heat.size(), 0);
  for (size_t i = 0; i < heat.size(); ++i) {
    const float h = heat[i];
    if (std::isfinite(h) && h >= 0.0f) {
      in_graph_[i] = 1;
      reward_[i] = reward_from_heat(std::min(1.0f, h));
      ++vertex_count_;
    }
  }
}

HeatGraph HeatGraph::from_rewards(int rows, int cols, std::vector<double> reward,
                                  std::vector<uint8_t> in_graph) {
  if (rows <= 0 || cols <= 0 || reward.size() != size_t(rows) * size_t(cols))
    fail(ExitCode::Internal, "", "reward grid size does not match rows x cols");
  HeatGraph g;
  g.rows_ = rows;
  g.cols_ = cols;
  g.reward_ = std::move(reward);
  g.in_graph_ = in_graph.empty() ? std::vector<uint8_t>(g.reward_.size(), 1) : std::move(in_graph);
  g.blocked_.assign(g.reward_.size(), 0);
  g.vertex_count_ = int(std::count(g.in_graph_.begin(), g.in_graph_.end(), uint8_t(1)));
  return g;
}

void HeatGraph::set_precovered(const std::vector<uint8_t>& covered) {
  if (covered.size() != in_graph_.size())
    fail(ExitCode::Internal, "", "covered mask size does not match the grid");
  precovered_.assign(covered.size(), 0);
  for (size_t i = 0; i < covered.size(); ++i)
    if (covered[i] && in_graph_[i]) {
      precovered_[i] = 1;
      reward_[i] = 0.0;
    }
}

void HeatGraph::set_blocked(const std::vector<uint8_t>& blocked) {
  if (blocked.size() != in_graph_.size())
    fail(ExitCode::Internal, "", "no-fly mask size does not match the grid");
  blocked_ = blocked;
  blocked_count_ = int(std::count_if(blocked_.begin(), blocked_.end(), [](uint8_t b) { return b; }));
}

bool HeatGraph::segment_clear(Cell a, Cell b) const {
  if (blocked_count_ == 0) return true;
  if (blocked(a) || blocked(b)) return false;
  // Continuous frame: cell (r, c) is the closed square [r, r+1] x [c, c+1].
  const double y0 = a.row + 0.5, x0 = a.col + 0.5;
  const double y1 = b.row + 0.5, x1 = b.col + 0.5;
  const int rmin = std::min(a.row, b.row), rmax = std::max(a.row, b.row);
  for (int r = rmin; r <= rmax; ++r) {
    // Part of the segment with y in [r, r+1].
    double ylo = std::max<double>(r, std::min(y0, y1));
    double yhi = std::min<double>(r + 1, std::max(y0, y1));
    double xa, xb;
    if (y0 == y1) {
      xa = std::min(x0, x1);
      xb = std::max(x0, x1);
    } else {
      const double ta = (ylo - y0) / (y1 - y0), tb = (yhi - y0) / (y1 - y0);
      xa = x0 + ta * (x1 - x0);
      xb = x0 + tb * (x1 - x0);
      if (xa > xb) std::swap(xa, xb);
    }
    // Closed intervals: touching a cell's edge or corner counts as entering it.
    const int cfirst = std::max(0, int(std::ceil(xa)) - 1);
    const int clast = std::min(cols_ - 1, int(std::floor(xb)));
    for (int c = cfirst; c <= clast; ++c) {
      // Also the rows above/below when the segment runs exactly along a row boundary.
      if (blocked_[size_t(r) * cols_ + c]) return false;
      if (ylo == r && r > 0 && ylo == yhi && blocked_[size_t(r - 1) * cols_ + c]) return false;
    }
  }
  return true;
}

}  // namespace heatcover::plan
