#pragma once
// The planners `--algorithm` accepts, in one table: name, one-line summary, factory and
// capabilities. make_planner(), planner_names(), `plan --help`, the bench defaults and the
// "unknown algorithm" message all read it. The product's planners are registered in
// plan/Planners.cpp, one line each; register_planner() adds more from outside the
// library (a test, a plug-in linked into the program) before planning starts.
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plan/Planner.hpp"

namespace heatcover::plan {

enum class PlannerCapability {
  // Searches until PlannerOptions::time_limit_s / max_iterations and, on Ctrl-C
  // (core/Cancel.hpp), ends the search and returns the best plan so far, which is then
  // written. Planners without it ignore the time limit; Ctrl-C stops them without a plan.
  Anytime,
  MultiThread  // honours PlannerOptions::threads
};

struct SortieStats;  // plan/Sorties.hpp

// A planner's own search over several sorties per UAV (plan --sorties K > 1): the
// arguments and result of plan_sorties() (plan/Sorties.hpp).
using SortiesFn = std::function<Plan(const HeatGraph& g, const Fleet& uavs, int sorties, const PlannerOptions& options,
                                     const ProgressFn& progress, SortieStats* stats)>;

struct PlannerEntry {
  std::string name;     // the --algorithm value; also Planner::name() of what make() returns
  std::string summary;  // one line for help texts
  std::function<std::unique_ptr<Planner>()> make;
  std::vector<PlannerCapability> capabilities;
  // The planner's column name in the paper's tables ("Zig-Zag"); empty: not one of the
  // paper's planners (bench paper and bench speed run the paper's by default).
  std::string paper_name;
  // Its own search over K sorties; empty: plan_sorties() runs the planner once on the
  // n x K vehicles and orders the routes into sorties.
  SortiesFn sorties;

  bool has(PlannerCapability c) const;
};

// Adds a planner after those already registered. Throws Error(Internal) for an empty
// name, a name already taken or an entry without a factory. Not thread-safe: register
// before planning starts (static initialisation is fine).
void register_planner(PlannerEntry entry);
// Every planner, in registration order; the first is the default algorithm. References
// stay valid when more are registered.
const std::deque<PlannerEntry>& planner_registry();
// The entry named name, or nullptr.
const PlannerEntry* find_planner(const std::string& name);
// The entry named name; throws Error(Usage) "unknown algorithm 'x' (known: ...)" (the open stage, "plan" when none is).
const PlannerEntry& planner_entry(const std::string& name);
// "best, zigzag, greedy, heuristic-greedy, svrec, lookahead" (registration order).
std::string planner_list(const std::string& separator = ", ");
// The paper's planners (those with a paper_name), in registration order.
std::vector<std::string> paper_planner_names();
// "zigzag, greedy, heuristic-greedy, svrec".
std::string paper_planner_list();
// One line per planner: name, summary and capabilities, for `plan --help`.
std::string planners_help();

// The product's planners, one line each (plan/Planners.cpp); read once by the registry,
// before any planner registered with register_planner().
std::deque<PlannerEntry> builtin_planners();

}  // namespace heatcover::plan
