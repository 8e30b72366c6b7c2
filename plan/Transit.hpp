#pragma once
// Shortest flyable transit between two cells of a Heat-Graph with no-fly cells.
//
// Paths run on the 8-neighbour grid over usable cells (in the graph, not blocked); a
// diagonal move is allowed only when both side cells are not blocked, because the
// diagonal segment touches them at the shared corner (HeatGraph::segment_clear counts a
// touched corner as entering). The grid path found by A* (octile heuristic) is then
// shortened by string pulling: from each kept cell, jump to the farthest later path cell
// whose straight segment is clear. Every segment of the result passes segment_clear, so a
// route through these cells never crosses a no-fly polygon.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "plan/HeatGraph.hpp"

namespace heatcover::plan {

class GridTransit {
 public:
  explicit GridTransit(const HeatGraph& g) : g_(g) {}

  // Flyable polyline a, ..., b (straight segments between consecutive cells all clear);
  // just {a, b} when the straight segment is clear; empty when b cannot be reached.
  std::vector<Cell> path(Cell a, Cell b) const;

  // Length in cell units of path(a, b), cached; kUnreachable when there is none.
  double length(Cell a, Cell b) const;

  static constexpr double kUnreachable = 1e9;

 private:
  std::vector<Cell> grid_path(Cell a, Cell b) const;

  const HeatGraph& g_;
  mutable std::unordered_map<uint64_t, double> cache_;
};

// Exact 8-grid distance (same moves as GridTransit: usable cells, no corner cutting) from
// every cell to one home cell, by Dijkstra, for --return budget checks. A string-pulled
// transit is never longer than this, so a budget that fits this distance fits the flight.
class HomeField {
 public:
  HomeField(const HeatGraph& g, Cell home);
  // kUnreachable when there is no flyable way home.
  double distance(Cell c) const { return dist_[size_t(c.row) * cols_ + c.col]; }

 private:
  int cols_;
  std::vector<double> dist_;
};

}  // namespace heatcover::plan
