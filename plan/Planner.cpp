#include "plan/Planner.hpp"

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "plan/Best.hpp"
#include "plan/HeuristicGreedy.hpp"
#include "plan/Lookahead.hpp"
#include "plan/NaiveGreedy.hpp"
#include "plan/Svrec.hpp"
#include "plan/ZigZag.hpp"

namespace heatcover::plan {

// "best" first: it is the default algorithm.
std::vector<std::string> planner_names() {
  return {"best", "zigzag", "greedy", "heuristic-greedy", "svrec", "lookahead"};
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  const ScopedStage stage("plan");
  if (name == "best") return std::make_unique<BestPlanner>();
  if (name == "zigzag") return std::make_unique<ZigZag>();
  if (name == "greedy") return std::make_unique<NaiveGreedy>();
  if (name == "heuristic-greedy") return std::make_unique<HeuristicGreedy>();
  if (name == "svrec") return std::make_unique<Svrec>();
  if (name == "lookahead") return std::make_unique<Lookahead>();
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  fail(ExitCode::Usage, "", "unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace heatcover::plan
