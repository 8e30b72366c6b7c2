#pragma once
// Heuristic Greedy (paper, Algorithm 2): like Naive Greedy, but covered neighbours stay
// candidates with r - 10 (the paper's penalty), so the UAV crosses covered cells (as
// transits, no reward) instead of stopping. It may bounce between covered cells (the
// paper's dynamic Weight Trap) until the budget is spent. Ties: neighbour order.
#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

// The paper's penalty on covered candidates.
constexpr double kCoveredPenalty = 10.0;

class HeuristicGreedy : public StepPlanner {
 public:
  std::string name() const override { return "heuristic-greedy"; }

 protected:
  std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                          const PlannerOptions& options,
                                          const CoveredSet& covered) const override;
};

}  // namespace heatcover::plan
