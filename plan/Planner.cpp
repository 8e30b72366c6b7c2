#include "plan/Planner.hpp"

#include "core/Error.hpp"

namespace heatcover::plan {

std::vector<std::string> planner_names() { return {}; }

std::unique_ptr<Planner> make_planner(const std::string& name) {
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  fail(ExitCode::Usage, "plan", "", "unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace heatcover::plan
