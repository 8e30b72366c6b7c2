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
  RoundRobin,  // one step per UAV in turn (UAVs spread out as they would in flight)
  Sequential   // each UAV plans its whole route before the next starts (default: higher R
               // for every planner in `bench paper --sweep`, see BENCHMARKS.md)
};

struct PlannerOptions {
  // Defaults chosen with `heatcover bench paper --sweep` (best mean R / bound over all the
  // paper's columns; BENCHMARKS.md "Planners: the paper's Tables I, II and III").
  double r_th = 5.0;  // SVeC threshold
  int box = 11;       // VwRR box side in cells (odd)
  FleetOrder order = FleetOrder::Sequential;
  uint64_t seed = 1;
  double time_limit_s = 2.0;  // for anytime optimisers
  long max_iterations = -1;   // -1: until time_limit_s; fixed count makes runs reproducible
  // Worker threads of parallel planners (`best`: its starting walks and its search, whose
  // max_iterations are then steps of `threads` parallel proposals; OrienteeringOptions);
  // 1 = one thread. Reproducible for a fixed count and --iterations.
  int threads = 1;
  long exchange_every = 0;  // > 0: independent searches exchanging every this many iterations
  // Tuning (bench best --async): with max_iterations and threads > 1 on grids, the
  // asynchronous proposals that a time limit alone runs, max_iterations x threads
  // perturbations in all (not reproducible), instead of the stepwise ones.
  bool async_proposals = false;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual Plan plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
                    const ProgressFn& progress) const = 0;
};

// The registered planners (plan/PlannerRegistry.hpp; the first is the default). Throws
// Error(Usage) "unknown algorithm ... (known: ...)" if name is not registered.
std::unique_ptr<Planner> make_planner(const std::string& name);
std::vector<std::string> planner_names();

}  // namespace heatcover::plan
