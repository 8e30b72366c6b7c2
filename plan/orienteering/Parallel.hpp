#pragma once
// The parallel orienteering searches (OrienteeringOptions::threads > 1) and the pieces of
// the one-thread loop (Driver.cpp) they share.
#include <optional>
#include <vector>

#include "plan/Orienteering.hpp"
#include "plan/orienteering/Acceptance.hpp"

namespace heatcover::plan::orienteering {

// Worker k's own copy of p (k >= 1) where p's detour oracle caches and so is not
// thread-safe (a fresh oracle for that thread); empty where the workers can share p.
std::vector<std::optional<OrienteeringProblem>> worker_problems(const OrienteeringProblem& p, int n);

// The local search (and, on grids, route growth) on the starting solution.
void polish_start(Search& s, const OrienteeringProblem& p, const std::vector<int>& all_routes);

// One perturbation of iteration `it`: destroy or re-walk, repair, local search on what
// changed. Returns the customers visited before it; *give_up when nothing fits at all.
int perturb(Search& s, const OrienteeringProblem& p, const SearchParams& params, const std::vector<int>& all_routes,
            long it, bool* give_up);

// The result of a search over one shared solution (the proposals, stepwise or
// asynchronous): best's routes without their depots, or initial when they are not feasible
// or poorer; stats (when given) filled with the counts of the run.
OrienteeringSolution shared_search_result(const OrienteeringProblem& p, const Search::Snapshot& best,
                                          const OrienteeringSolution& initial, OrienteeringStats* stats,
                                          long perturbations, double seconds, int threads, long adoptions);

// Parallel proposals inside one annealing run, step by step (grids, i.e. sparse lists, with
// an iteration count: reproducible; Proposals.cpp).
OrienteeringSolution solve_proposals(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                     const OrienteeringOptions& options, OrienteeringStats* stats);

// The same without steps (grids with a time limit and no iteration count): the workers
// perturb copies of the current solution and submit without waiting (Async.cpp).
OrienteeringSolution solve_async(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                 const OrienteeringOptions& options, OrienteeringStats* stats);

// Independent searches exchanging their best every exchange_every iterations
// (complete neighbour lists, i.e. TOP instances, or OrienteeringOptions::exchange_every > 0;
// Parallel.cpp).
OrienteeringSolution solve_parallel(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                    const OrienteeringOptions& options, OrienteeringStats* stats);

}  // namespace heatcover::plan::orienteering
