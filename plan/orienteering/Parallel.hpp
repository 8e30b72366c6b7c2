#pragma once
// The parallel orienteering searches (OrienteeringOptions::threads > 1) and the pieces of
// the one-thread loop (Driver.cpp) they share.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "plan/Orienteering.hpp"
#include "plan/orienteering/Acceptance.hpp"

namespace heatcover::plan::orienteering {

// Worker k's own copy of p (k >= 1) where p's detour oracle caches and so is not
// thread-safe (a fresh oracle for that thread); empty where the workers can share p.
std::vector<std::optional<OrienteeringProblem>> worker_problems(const OrienteeringProblem& p, int n);

// 0, 1, ..., vehicle_count() - 1: what a move may touch when every route may change.
std::vector<int> every_route(const OrienteeringProblem& p);

// The local search (and, on grids, route growth) on the starting solution.
void polish_start(Search& s, const OrienteeringProblem& p, const std::vector<int>& all_routes);

// One perturbation of iteration `it`: destroy or re-walk, repair, local search on what
// changed. Returns the customers visited before it; *give_up when nothing fits at all.
int perturb(Search& s, const OrienteeringProblem& p, const SearchParams& params, const std::vector<int>& all_routes,
            long it, bool* give_up);

// initial with one route per vehicle, scored; m empty routes when it is not feasible.
OrienteeringSolution feasible_start(const OrienteeringProblem& p, const OrienteeringSolution& initial);

// The stop checks of one search that several workers run (the proposal searches).
class WorkerStops {
 public:
  // elapsed_s: seconds since the search started; fraction_done: what options.keep_going is told.
  WorkerStops(const OrienteeringOptions& options, std::function<double()> elapsed_s,
              std::function<double()> fraction_done);
  // A worker stopped the run, Ctrl-C, or the time limit passed.
  bool shared() const;
  // shared(), or options.keep_going said no (asked at most every report interval), which
  // stops every worker: worker 0's check.
  bool caller();
  void stop_all() { stop_.store(true); }
  bool stopped() const { return stop_.load(); }

 private:
  const OrienteeringOptions& options_;
  std::function<double()> elapsed_s_, fraction_done_;
  std::chrono::steady_clock::time_point last_report_;
  std::atomic<bool> stop_{false};
};

// n searches, worker k seeded seed + k on own[k] where that holds a copy of p (else p);
// worker 0 stops on stops.caller(), the others on stops.shared().
std::vector<std::unique_ptr<Search>> make_workers(const OrienteeringProblem& p,
                                                  const std::vector<std::optional<OrienteeringProblem>>& own,
                                                  uint64_t seed, WorkerStops& stops);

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
