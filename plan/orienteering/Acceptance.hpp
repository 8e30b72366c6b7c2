#pragma once
// Acceptance phase of the orienteering search, and the tuning of the whole loop in one
// struct: which solution the next iteration starts from (simulated annealing on the score,
// ties broken by length, a return to the best after a run of non-improving iterations).
#include <algorithm>
#include <cmath>

#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

// The loop's constants (tuned on Chao TOP sets 4-7 and on `bench best`'s random grids;
// BENCHMARKS.md). Changing one changes the routes for a given --seed and --iterations.
struct SearchParams {
  // Customers removed per iteration: 1 + uniform below max(2, min(max_destroy,
  // destroy_share x visited + 1)).
  int max_destroy = 40;
  double destroy_share = 0.25;
  // Grids (sparse lists): re-walk a stretch of a route instead of destroy/repair in one
  // iteration of this many (1/3 and 1/2 measured alike, 1/2 slightly ahead on bench best).
  int rewalk_one_in = 2;
  // Repair noise, drawn per iteration: mostly near-greedy, sometimes nearly random order
  // (needed when the optimum packs customers in an order no ratio rule prefers).
  double noise_levels[3] = {0.1, 0.3, 0.9};
  // Annealing temperature: this many times the best solution's mean customer score,
  // falling linearly to zero over the time or iteration budget.
  double temperature_complete = 2.0;  // complete neighbour lists (TOP instances)
  double temperature_sparse = 0.5;    // sparse lists (grids)
  // Probability of accepting a move that keeps the score but is not better.
  double accept_equal = 0.1;
  // Back to the best solution after restart_after + restart_per_visit x visited
  // non-improving iterations.
  long restart_after = 2000;
  long restart_per_visit = 20;
  // Complete lists (TOP): every kick_every non-improving iterations, a kick from the best
  // solution, taken as the current one whatever its score: one route rebuilt around a
  // random unvisited customer without its old customers (or, by a coin, a larger removal:
  // a whole route, or kick_share of the visited customers at random) and repaired. Lets
  // a 2-vehicle route move to another region of the map (p4.2.i: BENCHMARKS.md).
  long kick_every = 500;
  double kick_share = 0.5;
  // Independent parallel workers (TOP instances; Parallel.cpp) exchange their best
  // solutions every this many iterations unless OrienteeringOptions::exchange_every is set.
  long exchange_every = 200;
  // The progress callback is called at most this often (milliseconds).
  int report_interval_ms = 50;
};

// Lexicographic: higher score, then (at equal score) shorter total length.
inline bool better(double s1, double l1, double s2, double l2) {
  return s1 > s2 + 1e-9 || (s1 > s2 - 1e-9 && l1 < l2 - 1e-7);
}

// The temperature at `frac` of the budget used.
inline double temperature(const SearchParams& params, bool complete_lists, double best_score, int visited,
                          double frac) {
  const double avg = best_score / std::max(1, visited);
  return std::max(1e-9, (complete_lists ? params.temperature_complete : params.temperature_sparse) * avg * (1.0 - frac));
}

// Whether the search moves on from the current solution (cur_score, cur_len) to the new
// one (score, length): better, or equal with probability accept_equal, or worse with the
// annealing probability exp(delta / temp). Draws from rng exactly as the loop always has.
inline bool accept(Rng& rng, const SearchParams& params, double score, double length, double cur_score,
                   double cur_len, double temp) {
  bool ok = better(score, length, cur_score, cur_len) || (score >= cur_score - 1e-9 && rng.uniform() < params.accept_equal);
  if (!ok && score < cur_score) ok = rng.uniform() < std::exp((score - cur_score) / temp);
  return ok;
}

}  // namespace heatcover::plan::orienteering
