#pragma once
// The parallel orienteering search (OrienteeringOptions::threads > 1): see Parallel.cpp.
#include "plan/Orienteering.hpp"

namespace heatcover::plan::orienteering {

OrienteeringSolution solve_parallel(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                    const OrienteeringOptions& options, OrienteeringStats* stats);

}  // namespace heatcover::plan::orienteering
