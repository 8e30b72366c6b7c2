#pragma once
// Zig-Zag (the paper's baseline), defined exactly:
//  1. The serpentine order S of the map: row 0 left to right, row 1 right to left, ...,
//     keeping only usable cells (in the graph, not no-fly).
//  2. With n UAVs, S is cut into n consecutive bands of equal cell count (band k holds
//     S[floor(k*|S|/n)] .. S[floor((k+1)*|S|/n) - 1]). UAVs are ranked by the position of
//     their start cell in the full serpentine order (ties: fleet order); the k-th gets band k.
//  3. A UAV's entry is the cell of its band nearest (Euclidean) to its start (the start
//     itself when it lies in the band; ties: earliest in S). From the entry it follows the
//     band in the direction with more cells left to its end, then sweeps the rest of the
//     band (the other side of the entry) starting from whichever of its two ends is nearer.
//  4. Each move goes to the next target when it is an 8-neighbour; otherwise one step
//     toward it (the neighbour along the sign of the row/column difference), or a straight
//     jump when that neighbour is unusable; a target that cannot be reached is skipped.
//     Cells passed again are transits. The UAV stops at the first move that does not fit
//     its budget, or when its band is done.
#include "plan/StepPlanner.hpp"

namespace heatcover::plan {

class ZigZag : public StepPlanner {
 public:
  std::string name() const override { return "zigzag"; }

 protected:
  std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                          const PlannerOptions& options,
                                          const CoveredSet& covered) const override;
};

}  // namespace heatcover::plan
