// The product's planners: one line each (name, summary, factory, capabilities, the
// paper's name, its own search over several sorties or nullptr). A new planner is its own source file, listed in plan/CMakeLists.txt, and
// one line here; make_planner(), planner_names(), `plan --help` and the messages follow.
#include "plan/Best.hpp"
#include "plan/HeuristicGreedy.hpp"
#include "plan/Lookahead.hpp"
#include "plan/NaiveGreedy.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/Sorties.hpp"
#include "plan/Svrec.hpp"
#include "plan/ZigZag.hpp"

namespace heatcover::plan {
namespace {
template <typename T>
std::unique_ptr<Planner> make() {
  return std::make_unique<T>();
}
using C = PlannerCapability;
}  // namespace

// The first is the default --algorithm.
std::deque<PlannerEntry> builtin_planners() {
  return {
      {"best", "the optimiser: team orienteering search from the better of svrec and lookahead", make<BestPlanner>, {C::Anytime, C::MultiThread}, "", plan_sorties_best},
      {"zigzag", "serpentine bands, one per UAV", make<ZigZag>, {}, "Zig-Zag", nullptr},
      {"greedy", "to the uncovered neighbour with the largest reward", make<NaiveGreedy>, {}, "Na-Greedy", nullptr},
      {"heuristic-greedy", "greedy that crosses covered cells instead of stopping", make<HeuristicGreedy>, {}, "Heu-Greedy", nullptr},
      {"svrec", "greedy with jumps to rewarding cells and VwRR tie-breaks", make<Svrec>, {}, "SVReC", nullptr},
      {"lookahead", "greedy over paths of up to 4 moves, jumps like svrec", make<Lookahead>, {}, "", nullptr},
  };
}

}  // namespace heatcover::plan
