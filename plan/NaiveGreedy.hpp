#pragma once
// Naive Greedy (paper, Algorithm 1): fly to the uncovered 8-neighbour with the largest r
// (ties: the fixed neighbour order N, NE, E, SE, S, SW, W, NW), among the moves that fit
// the budget. Stops when no uncovered neighbour is left (a Weight Trap, or Weight
// Interference with other UAVs) or none fits.
#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

class NaiveGreedy : public StepPlanner {
 public:
  std::string name() const override { return "greedy"; }

 protected:
  std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                          const PlannerOptions& options,
                                          const CoveredSet& covered) const override;
};

}  // namespace heatcover::plan
