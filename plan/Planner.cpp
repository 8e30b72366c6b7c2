#include "plan/Planner.hpp"

#include "core/Error.hpp"
#include "plan/Best.hpp"

namespace heatcover::plan {

std::vector<std::string> planner_names() { return {"best"}; }

std::unique_ptr<Planner> make_planner(const std::string& name) {
  if (name == "best") return std::make_unique<BestPlanner>();
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  fail(ExitCode::Usage, "plan", "", "unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace heatcover::plan
