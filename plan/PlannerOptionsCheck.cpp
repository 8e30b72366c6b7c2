#include "plan/PlannerOptionsCheck.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::plan {

void validate(const PlannerOptions& o) {
  const DefaultStage stage("plan");
  if (!std::isfinite(o.r_th)) fail(ExitCode::Usage, "", "--r-th must be a number");
  if (o.box < 1 || o.box % 2 == 0)
    fail(ExitCode::Usage, "", "--box must be an odd number of cells (1, 3, 5, ...)");
  if (!(o.time_limit_s >= 0) || !std::isfinite(o.time_limit_s))
    fail(ExitCode::Usage, "", "--time-limit must not be negative");
  if (o.max_iterations < -1) fail(ExitCode::Usage, "", "--iterations must not be negative");
  if (o.threads < 1) fail(ExitCode::Usage, "", "--threads must be 1 or more");
  if (o.exchange_every < 0) fail(ExitCode::Usage, "", "--exchange-every must not be negative");
}

void validate(const PlannerOptions& o, const std::string& algorithm) {
  const DefaultStage stage("plan");
  validate(o);
  const PlannerEntry* entry = find_planner(algorithm);
  if (entry && entry->has(PlannerCapability::Anytime) && o.time_limit_s == 0 && o.max_iterations < 0)
    fail(ExitCode::Usage, "", "--time-limit 0 without --iterations: the search of " + algorithm +
                                      " would never end; give a positive time limit or --iterations N");
}

}  // namespace heatcover::plan
