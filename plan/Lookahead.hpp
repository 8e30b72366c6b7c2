#pragma once
// `--algorithm lookahead`: a greedy walk that looks several moves ahead. At each step it
// tries every path of up to `depth` moves to uncovered, usable 8-neighbours with positive
// reward (no cell twice) and takes the first move of the path with the largest
//   sum of rewards - rate x sum of step lengths,
// where `rate` is the reward per cell of length the walk should at least earn (a diagonal
// step must buy more than a side step). When no path is worth its length (value <= 0,
// e.g. trapped among covered or negative cells) it jumps like SVeC: straight to the
// nearest uncovered vertex with r >= r_th in reach from which a path is worth at least
// jump_gain x rate (so it does not hop between lone cells left in swept ground; failing
// that, the nearest such vertex at all), ties by the VwRR box mean.
//
// Compared with SVReC, which looks one move ahead and breaks ties by box means, the
// look-ahead sees that a 5.5 leading to two 10s beats a lone 10, and keeps the walk on
// rich ground. `best` starts its search from whichever of SVReC and this walk is better.
#include <chrono>
#include <optional>

#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

struct LookaheadOptions {
  int depth = 4;      // moves looked ahead (cost grows as 8^depth per step)
  double rate = 4.0;  // reward per cell of length a path must beat
  // A jump target must start a path worth this x rate over the rate. Chosen with
  // `bench best --trials 2 --seed 5 --iterations 0` (mean ratio of best's starting plan to
  // SVReC over the paper's settings): any target 1.127, 0.75 -> 1.150, 1.5 -> 1.153,
  // 2.5 -> 1.153.
  double jump_gain = 1.5;
  // When set, the walk stops at this moment (a plan cut short; `best` then drops it).
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

class Lookahead : public StepPlanner {
 public:
  explicit Lookahead(LookaheadOptions o = {}) : o_(o) {}
  std::string name() const override { return "lookahead"; }

 protected:
  std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                          const PlannerOptions& options,
                                          const CoveredSet& covered) const override;

 private:
  LookaheadOptions o_;
};

}  // namespace heatcover::plan
