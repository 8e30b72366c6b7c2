#pragma once
// The range checks of plan::PlannerOptions (plan/Planner.hpp), shared by plan, run and the
// benchmarks: one line each, Error(Usage) naming the open stage (DefaultStage "plan").
#include <string>

#include "plan/Planner.hpp"

namespace heatcover::plan {

// --r-th a number, --box odd and >= 1, --time-limit >= 0, --iterations >= 0 (-1 = until
// the time limit), --threads >= 1, --exchange-every >= 0.
void validate(const PlannerOptions& options);

// The same, and the search of an anytime planner (plan/PlannerRegistry.hpp, e.g. best) must
// end: a positive time limit or an iteration count (--time-limit 0 without --iterations
// would search until Ctrl-C).
void validate(const PlannerOptions& options, const std::string& algorithm);

}  // namespace heatcover::plan
