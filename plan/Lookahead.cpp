#include "plan/Lookahead.hpp"

#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "plan/BoxSums.hpp"
#include "plan/VertexIndex.hpp"

namespace heatcover::plan {
namespace {

constexpr double kDiagonal = 1.4142135623730951;
// Jump targets whose look-ahead is evaluated before the next one in reach is taken (the
// search then costs at most this many look-aheads). 128: starting-plan ratio 1.144, 512:
// 1.154, 2048: 1.153 but seconds per walk on dense 100 x 100 maps with 6 UAVs.
constexpr int kJumpTries = 512;

class LookaheadPolicy : public StepPolicy {
 public:
  LookaheadPolicy(const HeatGraph& g, const Fleet& fleet, const PlannerOptions& o, const LookaheadOptions& lo,
                  const CoveredSet& covered)
      : g_(g), fleet_(fleet), covered_(covered), box_(o.box), depth_(std::max(1, lo.depth)), rate_(lo.rate),
        jump_gain_(lo.jump_gain), deadline_(lo.deadline),
        index_(g, covered, o.r_th), boxes_(g, covered), on_path_(size_t(g.rows()) * g.cols(), 0) {}

  void on_move(int, Cell c, bool newly_covered) override {
    if (newly_covered) boxes_.cover(c);
  }

  std::optional<Cell> next(int uav, const RouteBuilder& b) override {
    // Past the deadline the walk stops (its plan is then incomplete; callers discard it).
    if ((++moves_ & 63) == 0 && past_deadline()) return std::nullopt;
    const Cell here = b.position();
    const Budget& bu = fleet_.uavs[uav].budget;
    const double reach = reach_cells(bu, b);
    std::optional<Cell> best;
    double best_value = 0;  // a move must be worth its length: value > 0
    double best_tie = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k) {
      const Cell c{here.row + kNeighbourDr[k], here.col + kNeighbourDc[k]};
      if (!open(here, c)) continue;
      const double step = (k % 2) ? kDiagonal : 1.0;
      if (!b.can_move_to(c)) continue;
      on_path_[g_.index(c)] = 1;
      const double value = g_.reward(c) - rate_ * step + deeper(c, depth_ - 1, reach - step);
      on_path_[g_.index(c)] = 0;
      // Ties (equal value, e.g. the same cells in another order) go to the richer box.
      if (value < best_value - 1e-9 || value <= 1e-9) continue;
      const double tie = boxes_.mean(c, box_);
      if (best && value < best_value + 1e-9 && tie <= best_tie) continue;
      best = c, best_value = value, best_tie = tie;
    }
    if (best) return best;
    // Nothing nearby is worth its length: jump like SVeC, to the nearest vertex with
    // r >= r_th from which a path is worth at least jump_gain x rate over the rate (so the
    // walk does not hop between lone cells left in swept ground); else to the nearest.
    // The look-ahead is tried on the kJumpTries nearest targets only; after them the next
    // one in reach is taken, so a jump out of swept ground costs a bounded search.
    if (past_deadline()) return std::nullopt;
    const double min_value = jump_gain_ * rate_;
    int tries = 0;
    const auto good = index_.nearest(
        here, reach,
        [&](Cell c) {
          if (!b.can_move_to(c)) return false;
          if (++tries > kJumpTries || ((tries & 63) == 0 && past_deadline())) return true;
          on_path_[g_.index(c)] = 1;
          const double jump = std::hypot(double(c.row - here.row), double(c.col - here.col));
          const double v = g_.reward(c) - rate_ + deeper(c, depth_ - 1, reach - jump);
          on_path_[g_.index(c)] = 0;
          return v >= min_value;
        },
        [&](Cell c) { return boxes_.mean(c, box_); });
    if (good) return good;
    const auto target = index_.nearest(
        here, reach, [&](Cell c) { return b.can_move_to(c); }, [&](Cell c) { return boxes_.mean(c, box_); });
    if (target) return target;
    // No jump target in reach: the richest rewarding neighbour, while the budget lasts.
    double best_r = 0;
    for (int k = 0; k < 8; ++k) {
      const Cell c{here.row + kNeighbourDr[k], here.col + kNeighbourDc[k]};
      if (open(here, c) && g_.reward(c) > best_r && b.can_move_to(c)) best = c, best_r = g_.reward(c);
    }
    return best;
  }

 private:
  bool past_deadline() const { return deadline_ && std::chrono::steady_clock::now() > *deadline_; }

  static double reach_cells(const Budget& bu, const RouteBuilder& b) {
    double reach = bu.max_length_cells - b.length_cells();
    if (std::isfinite(bu.max_time_s)) {
      const double left_s = bu.max_time_s - bu.time_s(b.length_cells(), b.covered_cells() + 1);
      reach = std::min(reach, left_s / bu.time_per_cell_s());
    }
    return reach;
  }

  bool open(Cell from, Cell c) const {
    return g_.usable(c) && !covered_.covered(c) && !on_path_[g_.index(c)] && g_.reward(c) > 0 &&
           g_.segment_clear(from, c);
  }

  // Best value of continuing from c with `left` more moves and `reach` length left (the
  // way home is checked only for the move actually taken; this is an estimate). Stopping
  // early is worth 0, so a path never takes a move that loses value.
  double deeper(Cell c, int left, double reach) {
    if (left <= 0) return 0;
    double best = 0;
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.row + kNeighbourDr[k], c.col + kNeighbourDc[k]};
      const double step = (k % 2) ? kDiagonal : 1.0;
      if (step > reach || !open(c, n)) continue;
      on_path_[g_.index(n)] = 1;
      const double v = g_.reward(n) - rate_ * step + deeper(n, left - 1, reach - step);
      on_path_[g_.index(n)] = 0;
      best = std::max(best, v);
    }
    return best;
  }

  const HeatGraph& g_;
  const Fleet& fleet_;
  const CoveredSet& covered_;
  int box_;
  int depth_;
  double rate_;
  double jump_gain_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  long moves_ = 0;
  VertexIndex index_;
  BoxSums boxes_;
  std::vector<uint8_t> on_path_;  // cells of the path being explored
};

}  // namespace

std::unique_ptr<StepPolicy> Lookahead::make_policy(const HeatGraph& graph, const Fleet& fleet,
                                                   const PlannerOptions& options,
                                                   const CoveredSet& covered) const {
  if (options.box < 1 || options.box % 2 == 0)
    fail(ExitCode::Usage, "", "--box must be an odd number of cells (1, 3, 5, ...)");
  return std::make_unique<LookaheadPolicy>(graph, fleet, options, o_, covered);
}

}  // namespace heatcover::plan
