#pragma once
// Chao's team orienteering benchmark (Chao, Golden & Wasil 1996): reading instances and
// best-known scores, and solving them with the same optimiser as `--algorithm best`.
//
// Instance file: "n N", "m M", "tmax T" lines, then N lines "x y score"; point 1 is the
// start, point N the end (they coincide in set 7); Euclidean distances, not rounded; every
// vehicle's path from start to end has length <= tmax; each score counts once.
#include <map>
#include <string>
#include <vector>

#include "plan/Orienteering.hpp"

namespace heatcover::plan {

struct TopPoint {
  double x = 0, y = 0, score = 0;
};

// Reader limits (Chao's instances have at most 102 points and 4 vehicles): the solver
// keeps a dense distance matrix, so memory grows with the square of points + 2 x vehicles.
constexpr int kMaxTopPoints = 5000;
constexpr int kMaxTopVehicles = 100;

struct TopInstance {
  std::string name;  // file name without ".txt", e.g. "p4.2.a"
  int vehicles = 0;
  double tmax = 0;
  std::vector<TopPoint> points;  // points[0] = start, points.back() = end
  // Every distance truncated to one decimal (floor(10 d) / 10), the convention of a few
  // listed best-known scores (p5.3.e's 110). Off: exact Euclidean lengths, the convention of
  // most of them (BENCHMARKS.md "TOP distances").
  bool truncated_distances = false;
};

// Throws Error(Input) if the file cannot be read, Error(Data) naming the line if malformed.
TopInstance read_top_instance(const std::string& path);

// Best-known scores by instance name ("p4.2.a"). Reads the "pX.m.y.txt score" table
// (chaoResults.txt) or the CSV with columns instance,...,bks_score (chao_top_bks.csv).
std::map<std::string, double> read_top_bks(const std::string& path);

// The instance as an orienteering problem: customers are points 1 .. N-2 (customer id
// i is point i + 1), every vehicle starts at point 0 and ends at point N-1.
OrienteeringProblem top_problem(const TopInstance& inst);

struct TopResult {
  double score = 0;
  std::vector<std::vector<int>> routes;  // per vehicle, point indices (0-based, without start/end)
  std::vector<double> lengths;
  OrienteeringStats stats;
};

TopResult solve_top(const TopInstance& inst, const OrienteeringOptions& options);

// Distance between two points under the instance's convention (exact or truncated).
double top_distance(const TopInstance& inst, int a, int b);

// Length of a path through the given point indices from the start to the end point.
double top_route_length(const TopInstance& inst, const std::vector<int>& route);

}  // namespace heatcover::plan
