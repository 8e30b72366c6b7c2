#pragma once
// One interface for every planner (--algorithm). Planners are deterministic for a
// given graph, fleet and options (seed included).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "plan/Fleet.hpp"
#include "plan/HeatGraph.hpp"
#include "plan/Route.hpp"

namespace heatcover::plan {

// How several UAVs share the CLOSE set.
enum class FleetOrder {
  RoundRobin,  // one step per UAV in turn (default: UAVs spread out as they would in flight)
  Sequential   // each UAV plans its whole route before the next starts
};

struct PlannerOptions {
  double r_th = 4.0;  // SVeC threshold (see README for how the default was chosen)
  int box = 5;        // VwRR box side in cells (odd)
  FleetOrder order = FleetOrder::RoundRobin;
  uint64_t seed = 1;
  double time_limit_s = 2.0;  // for anytime optimisers
  long max_iterations = -1;   // -1: until time_limit_s; fixed count makes runs reproducible
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual Plan plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
                    const ProgressFn& progress) const = 0;
};

// "zigzag", "greedy", "heuristic-greedy", "svrec", "best". Throws Error(Usage) if unknown.
std::unique_ptr<Planner> make_planner(const std::string& name);
std::vector<std::string> planner_names();

}  // namespace heatcover::plan
