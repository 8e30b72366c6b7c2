#pragma once
// Sums and counts of the uncovered usable cells' rewards in any axis-aligned box, kept up to
// date as cells get covered: per-row prefix sums, O(box rows) per query and O(cols) per
// cover. VwRR asks for box means several times per step; a direct scan of a box x box
// square each time made it the planner's hot spot. Rows are built on first use from the
// CLOSE set, so a large map costs only the rows the UAVs come near. Rewards are summed in
// fixed point (micro-units, exact in int64) so equal boxes compare equal and ties stay ties.
#include <cstdint>
#include <memory>
#include <vector>

#include "plan/HeatGraph.hpp"
#include "plan/Route.hpp"

namespace heatcover::plan {

class BoxSums {
 public:
  BoxSums(const HeatGraph& g, const CoveredSet& covered);

  // Call exactly once for every cell when it becomes covered (after the CLOSE set has it).
  void cover(Cell c);

  // Mean reward of the uncovered usable cells in the box x box square centred on c;
  // -infinity when there is none.
  double mean(Cell c, int box);

 private:
  void ensure_row(int r);

  const HeatGraph& g_;
  const CoveredSet& covered_;
  int rows_, cols_;
  std::unique_ptr<int64_t[]> sum_;   // rows x (cols + 1), micro-reward prefix per row
  std::unique_ptr<int32_t[]> count_; // rows x (cols + 1)
  std::vector<uint8_t> ready_;       // row built
};

}  // namespace heatcover::plan
