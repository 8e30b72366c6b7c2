#pragma once
// A grid-bucket spatial index of the uncovered vertices worth a skip-vertex jump
// (r >= r_th). SVeC asks for the nearest one many times; scanning the whole map each time
// would make SVReC O(jumps x cells). Buckets are bucket_cells x bucket_cells squares
// searched in growing square rings around the query; covered vertices are deleted lazily
// (when a scan meets them), so covering a cell costs nothing here.
#include <functional>
#include <optional>
#include <vector>

#include "plan/HeatGraph.hpp"
#include "plan/Route.hpp"

namespace heatcover::plan {

class VertexIndex {
 public:
  // Indexes every usable vertex with reward >= r_th.
  VertexIndex(const HeatGraph& g, const CoveredSet& covered, double r_th, int bucket_cells = 8);

  // The uncovered indexed vertex nearest to `from` (Euclidean) for which accept(cell) is
  // true, considering only vertices within max_distance. Among vertices at the same
  // distance the one with the highest tie_score wins (then the lowest cell index).
  // Returns nullopt when there is none.
  std::optional<Cell> nearest(Cell from, double max_distance,
                              const std::function<bool(Cell)>& accept,
                              const std::function<double(Cell)>& tie_score);

  // Indexed vertices not yet found covered (an upper bound on the uncovered ones).
  long size() const { return live_; }

 private:
  const HeatGraph& g_;
  const CoveredSet& covered_;
  int b_;
  int brows_, bcols_;
  std::vector<std::vector<int>> buckets_;
  long live_ = 0;
};

}  // namespace heatcover::plan
