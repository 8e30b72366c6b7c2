#pragma once
// SVReC (paper, Algorithms 3 and 4): greedy coverage with skip-vertex jumps (SVeC) and
// vertex-weight resolution reinforcement (VwRR). At each step, with U the uncovered usable
// 8-neighbours of the current cell:
//  - SVeC: if U is empty (Weight Trap, or Weight Interference with other UAVs) or the mean
//    r over U is below r_th (Weight Sparse), fly straight to the nearest uncovered vertex
//    with r >= r_th that fits the budget (found through VertexIndex, not a map scan). The
//    jump costs its Euclidean length and covers only its end cell (the cells flown over are
//    not searched). Equal-distance targets are ranked by VwRR. When no such vertex is in
//    reach the UAV keeps covering its neighbours greedily, and stops when U is empty.
//  - otherwise: the neighbour of U with the largest r that fits the budget; equal r are
//    ranked by VwRR: the mean reward of the uncovered usable cells in a box x box square
//    centred on the candidate; remaining ties: neighbour order (N, NE, E, ...).
#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

class Svrec : public StepPlanner {
 public:
  std::string name() const override { return "svrec"; }

 protected:
  std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                          const PlannerOptions& options,
                                          const CoveredSet& covered) const override;
};

// VwRR score: mean reward of the uncovered usable cells in the box x box square centred on
// c (c included when uncovered); -infinity when there is none. Exposed for the tests.
double vwrr_score(const HeatGraph& g, const CoveredSet& covered, Cell c, int box);

}  // namespace heatcover::plan
