#pragma once
// `--algorithm lookahead`: a greedy walk that looks several moves ahead. At each step it
// tries every path of up to `depth` moves to uncovered, usable 8-neighbours with positive
// reward (no cell twice) and takes the first move of the path with the largest
//   sum of rewards - rate x sum of step lengths,
// where `rate` is the reward per cell of length the walk should at least earn (a diagonal
// step must buy more than a side step). When no path is worth its length (value <= 0,
// e.g. trapped among covered or negative cells) it jumps like SVeC: straight to the
// nearest uncovered vertex with r >= r_th in reach, ties by the VwRR box mean.
//
// Compared with SVReC, which looks one move ahead and breaks ties by box means, the
// look-ahead sees that a 5.5 leading to two 10s beats a lone 10, and keeps the walk on
// rich ground. `best` starts its search from whichever of SVReC and this walk is better.
#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

struct LookaheadOptions {
  int depth = 4;      // moves looked ahead (cost grows as 8^depth per step)
  double rate = 4.0;  // reward per cell of length a path must beat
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
