#pragma once
// The paper's Heat-Graph: one vertex per cell of a rows x cols grid, 8-neighbour
// moves. This header knows nothing of GDAL; coordinates are (row, col) in cell units,
// row 0 at the top. Cost and reward are defined here once and reused by every
// planner, the metrics, the optimiser and the tests.
#include <cstdint>
#include <vector>

namespace heatcover::plan {

struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(const Cell& a, const Cell& b) { return a.row == b.row && a.col == b.col; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
  friend bool operator<(const Cell& a, const Cell& b) {
    return a.row != b.row ? a.row < b.row : a.col < b.col;
  }
};

// Paper, eq. (3): r = 10 if heat == 1.0, else 10 * heat - 2. Heat is in [0, 1].
double reward_from_heat(double heat);

// Edge weight (paper eq. 2): Euclidean distance between cell centres in cell units.
// 1 for a side neighbour, sqrt(2) for a diagonal, and the straight-line length of a jump.
double step_length(Cell a, Cell b);

// The 8 neighbour offsets, in a fixed order (N, NE, E, SE, S, SW, W, NW) so that
// every planner breaks remaining ties the same, documented way.
extern const int kNeighbourDr[8];
extern const int kNeighbourDc[8];

class HeatGraph {
 public:
  HeatGraph() = default;
  // heat: row-major rows*cols; values < 0 or NaN are no-data (not part of the graph).
  HeatGraph(int rows, int cols, const std::vector<float>& heat);
  // From rewards directly (tests, TOP-like inputs). in_graph[i] == 0 removes a vertex.
  static HeatGraph from_rewards(int rows, int cols, std::vector<double> reward,
                                std::vector<uint8_t> in_graph = {});

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int index(Cell c) const { return c.row * cols_ + c.col; }
  Cell cell(int index) const { return {index / cols_, index % cols_}; }
  bool inside(Cell c) const { return c.row >= 0 && c.col >= 0 && c.row < rows_ && c.col < cols_; }

  // A vertex exists (inside, has data) and may be flown to (not in a no-fly zone).
  bool in_graph(Cell c) const { return inside(c) && in_graph_[index(c)] != 0; }
  bool blocked(Cell c) const { return inside(c) && blocked_[index(c)] != 0; }
  bool usable(Cell c) const { return in_graph(c) && !blocked(c); }

  double reward(Cell c) const { return reward_[index(c)]; }
  double heat(Cell c) const { return heat_.empty() ? -1.0 : heat_[index(c)]; }
  const std::vector<double>& rewards() const { return reward_; }

  // Number of vertices in the graph (the denominator of the cover rate sigma).
  int vertex_count() const { return vertex_count_; }

  // No-fly cells: no waypoint there and no straight segment may touch them.
  void set_blocked(const std::vector<uint8_t>& blocked);
  bool has_blocked() const { return blocked_count_ > 0; }

  // True when the straight segment between the centres of a and b touches no blocked
  // cell (supercover test: every cell the segment passes through or touches at a corner).
  // Because a no-fly polygon lies inside the union of its blocked cells (rasterised with
  // ALL_TOUCHED), a clear segment cannot cross the polygon.
  bool segment_clear(Cell a, Cell b) const;

  // Cells searched before this plan (plan --covered): their reward becomes 0 and every
  // planner treats them as covered (flown over as transits, never covered again).
  void set_precovered(const std::vector<uint8_t>& covered);
  bool precovered(Cell c) const { return !precovered_.empty() && inside(c) && precovered_[index(c)] != 0; }
  const std::vector<uint8_t>& precovered_mask() const { return precovered_; }

 private:
  int rows_ = 0;
  int cols_ = 0;
  int vertex_count_ = 0;
  int blocked_count_ = 0;
  std::vector<double> reward_;
  std::vector<float> heat_;
  std::vector<uint8_t> in_graph_;
  std::vector<uint8_t> blocked_;
  std::vector<uint8_t> precovered_;  // empty = none
};

}  // namespace heatcover::plan
