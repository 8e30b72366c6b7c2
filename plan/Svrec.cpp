#include "plan/Svrec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "plan/BoxSums.hpp"
#include "plan/VertexIndex.hpp"

namespace heatcover::plan {

double vwrr_score(const HeatGraph& g, const CoveredSet& covered, Cell c, int box) {
  const int h = std::max(0, box / 2);
  const int r0 = std::max(0, c.row - h), r1 = std::min(g.rows() - 1, c.row + h);
  const int c0 = std::max(0, c.col - h), c1 = std::min(g.cols() - 1, c.col + h);
  const uint8_t* cov = covered.data();
  const double* rew = g.rewards().data();
  double sum = 0;
  int n = 0;
  for (int r = r0; r <= r1; ++r) {
    const size_t base = size_t(r) * g.cols();
    for (int k = c0; k <= c1; ++k) {
      const size_t i = base + k;
      if (cov[i]) continue;
      if (!g.usable(Cell{r, k})) continue;
      sum += rew[i];
      ++n;
    }
  }
  return n ? sum / n : -std::numeric_limits<double>::infinity();
}

namespace {

// Longest straight jump a UAV could still afford (ignoring the way home, which only
// shortens it), in cell units.
double reach_cells(const Uav& u, const RouteBuilder& b) {
  const Budget& bu = u.budget;
  double reach = bu.max_length_cells - b.length_cells();
  if (std::isfinite(bu.max_time_s)) {
    const double left_s = bu.max_time_s - bu.time_s(b.length_cells(), b.covered_cells() + 1);
    reach = std::min(reach, left_s / bu.time_per_cell_s());
  }
  return reach;
}

class SvrecPolicy : public StepPolicy {
 public:
  SvrecPolicy(const HeatGraph& g, const Fleet& fleet, const PlannerOptions& o, const CoveredSet& covered)
      : g_(g), fleet_(fleet), covered_(covered), r_th_(o.r_th), box_(o.box),
        index_(g, covered, o.r_th), boxes_(g, covered) {}

  void on_move(int, Cell c, bool newly_covered) override {
    if (newly_covered) boxes_.cover(c);
  }

  std::optional<Cell> next(int uav, const RouteBuilder& b) override {
    const Cell here = b.position();
    Cell cand[8];
    int n = 0;
    double sum = 0;
    for (int k = 0; k < 8; ++k) {
      const Cell c{here.row + kNeighbourDr[k], here.col + kNeighbourDc[k]};
      if (!g_.usable(c) || covered_.covered(c) || !g_.segment_clear(here, c)) continue;
      cand[n++] = c;
      sum += g_.reward(c);
    }
    if (n == 0 || sum / n < r_th_) {
      const auto target = index_.nearest(
          here, reach_cells(fleet_.uavs[uav], b), [&](Cell c) { return b.can_move_to(c); },
          [&](Cell c) { return boxes_.mean(c, box_); });
      if (target) return target;
    }
    std::optional<Cell> best;
    double best_r = -std::numeric_limits<double>::infinity();
    double best_tie = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const Cell c = cand[i];
      const double r = g_.reward(c);
      if (r < best_r) continue;
      double tie = 0;
      if (r == best_r) {
        tie = boxes_.mean(c, box_);
        if (tie <= best_tie) continue;
      }
      if (!b.can_move_to(c)) continue;
      if (r > best_r) tie = boxes_.mean(c, box_);
      best_r = r;
      best_tie = tie;
      best = c;
    }
    return best;
  }

 private:
  const HeatGraph& g_;
  const Fleet& fleet_;
  const CoveredSet& covered_;
  double r_th_;
  int box_;
  VertexIndex index_;
  BoxSums boxes_;  // VwRR means, kept in step through on_move
};

}  // namespace

std::unique_ptr<StepPolicy> Svrec::make_policy(const HeatGraph& graph, const Fleet& fleet,
                                               const PlannerOptions& options,
                                               const CoveredSet& covered) const {
  if (options.box < 1 || options.box % 2 == 0)
    fail(ExitCode::Usage, "", "--box must be an odd number of cells (1, 3, 5, ...)");
  return std::make_unique<SvrecPolicy>(graph, fleet, options, covered);
}

}  // namespace heatcover::plan
