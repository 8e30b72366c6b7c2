// Driver of the orienteering optimiser behind `--algorithm best` and `bench top`: an iterated
// local search for the team orienteering problem. One iteration: a destroy or re-walk
// perturbation, greedy repair and local search on what changed, then simulated-annealing
// acceptance with a return to the best (and, on complete lists, a stall kick). The phases
// live beside this file (Search.hpp lists them), the constants in SearchParams
// (Acceptance.hpp).
// The one idea for a reader: every long loop polls stop() between moves and leaves a feasible
// state, so the time limit and Ctrl-C return the best solution so far. In full:
// docs/experiments/file-comments.md.
#include <chrono>
#include <numeric>
#include <vector>

#include "core/Cancel.hpp"
#include "plan/orienteering/Acceptance.hpp"
#include "plan/orienteering/Parallel.hpp"
#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

std::vector<int> every_route(const OrienteeringProblem& p) {
  std::vector<int> routes(p.vehicle_count());
  std::iota(routes.begin(), routes.end(), 0);
  return routes;
}

void polish_start(Search& s, const OrienteeringProblem& p, const std::vector<int>& all_routes) {
  std::vector<int> touched = s.visited_nodes();
  for (int k = 0; k < p.vehicle_count(); ++k) touched.push_back(p.start_node(k));
  s.local_search(touched, all_routes);
  // Sparse mode: grow every route into unvisited areas while its budget allows.
  for (bool grown = !s.full(); grown && !s.stopped();) {
    grown = false;
    for (int k = 0; k < p.vehicle_count(); ++k) grown |= s.extend(k);
  }
  if (!s.full() && !s.stopped()) s.local_search(s.visited_nodes(), all_routes);
}

// The stall kick on complete lists (SearchParams::kick_every), applied to the best
// solution: rebuild one route around a random unvisited customer, its old customers left
// out of the repair (so the route goes elsewhere; the local search may take them back),
// or remove a whole route or kick_share of the visited customers and repair with the
// largest noise.
void kick(Search& s, const OrienteeringProblem& p, const SearchParams& params, const std::vector<int>& all_routes) {
  const int visited = s.visited_count();
  const std::vector<int> vis = s.visited_nodes();
  if (vis.empty()) return;
  std::vector<int> removed;
  std::vector<int> ins;
  if (p.vehicle_count() > 1 && s.rng().below(2) == 0) {
    const int k = s.route_of(vis[s.rng().below(int(vis.size()))]);
    for (int u : vis)
      if (s.route_of(u) == k) removed.push_back(u);
    for (int u : removed) s.remove_node(u);
    std::vector<uint8_t> was(p.customer_count(), 0);
    for (int u : removed) was[u] = 1;
    std::vector<int> pool;
    for (int u : s.unvisited_near(std::vector<int>{}))
      if (!was[u]) pool.push_back(u);
    if (!pool.empty()) {
      const int u = pool[s.rng().below(int(pool.size()))];
      const Insertion c = s.best_in_route(u, k);
      if (c.route >= 0) s.insert_at(u, k, c.pos), ins.push_back(u);
    }
    s.repair(pool, params.noise_levels[0], &ins);
  } else {
    if (p.vehicle_count() > 1 && s.rng().below(2) == 0) {
      removed = s.destroy(4, visited);
    } else {
      removed = s.destroy(0, std::max(1, int(params.kick_share * visited)));
    }
    s.repair(s.unvisited_near(removed), params.noise_levels[2], &ins);
  }
  std::vector<int> touched = removed;
  touched.insert(touched.end(), ins.begin(), ins.end());
  s.local_search(touched, all_routes);
}

int perturb(Search& s, const OrienteeringProblem& p, const SearchParams& params, const std::vector<int>& all_routes,
            long it, bool* give_up) {
  const int visited = s.visited_count();
  if (visited == 0 && it > 0) {
    // Nothing fits at all; keep trying insertions only.
    std::vector<int> pool = s.unvisited_near(std::vector<int>{});
    if (s.repair(pool, 0.0) == 0 && s.full()) {
      *give_up = true;
      return visited;
    }
  }
  const int qmax = std::max(2, std::min(params.max_destroy, int(params.destroy_share * visited) + 1));
  const int q = 1 + s.rng().below(qmax);
  // Grids (sparse lists) re-walk a stretch of a route (Search::rewalk) in one iteration
  // of params.rewalk_one_in; otherwise destroy q customers and repair greedily.
  const bool rewalk = !s.full() && s.rng().below(params.rewalk_one_in) == 0;
  const int op = s.rng().below(p.vehicle_count() > 1 ? 5 : 4);
  std::vector<int> removed;
  std::vector<int> ins;
  if (rewalk) {
    ins = s.rewalk(q, &removed);
  } else {
    removed = s.destroy(op, q);
  }
  std::vector<int> touched = removed;
  std::vector<int> pool = s.unvisited_near(removed);
  if (!s.full()) {
    pool.insert(pool.end(), removed.begin(), removed.end());
  }
  s.repair(pool, params.noise_levels[s.rng().below(3)], &ins);
  if (!s.full()) s.extend(s.rng().below(p.vehicle_count()), &ins);
  touched.insert(touched.end(), ins.begin(), ins.end());
  // Route neighbours of the removal sites are where 2-opt/relocation can now gain.
  std::vector<int> routes;
  if (s.full()) {
    routes = all_routes;
  } else {
    std::vector<uint8_t> mark(p.vehicle_count(), 0);
    for (int u : touched)
      if (s.route_of(u) >= 0) mark[s.route_of(u)] = 1;
    for (int u : removed)
      for (int v : p.neighbours(u))
        if (s.route_of(v) >= 0) {
          mark[s.route_of(v)] = 1;
          touched.push_back(v);
        }
    for (int k = 0; k < p.vehicle_count(); ++k)
      if (mark[k]) routes.push_back(k);
  }
  s.local_search(touched, routes);
  return visited;
}

}  // namespace heatcover::plan::orienteering

namespace heatcover::plan {
namespace {

using Clock = std::chrono::steady_clock;

// When the search ends: the time limit or the progress callback (throttled to one call
// per report interval). One rule for the polls inside every phase (Search::stop, which
// also checks Ctrl-C) and for the check at the top of each iteration.
class StopRule {
 public:
  StopRule(const OrienteeringOptions& options, const orienteering::SearchParams& params, const long& iteration)
      : options_(options), params_(params), iteration_(iteration), t0_(Clock::now()), last_report_(t0_) {}
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  // Sets *frac to the share of the iteration or time budget used (the larger); true when
  // the time is up or the callback says stop.
  bool due(double* frac) {
    *frac = options_.max_iterations > 0 ? double(iteration_) / double(options_.max_iterations) : 0.0;
    if (options_.time_limit_s > 0) {
      const double e = elapsed_s();
      if (e >= options_.time_limit_s) return true;
      *frac = std::max(*frac, e / options_.time_limit_s);
    }
    if (options_.keep_going && Clock::now() - last_report_ > std::chrono::milliseconds(params_.report_interval_ms)) {
      last_report_ = Clock::now();
      if (!options_.keep_going(*frac)) return true;
    }
    return false;
  }

 private:
  const OrienteeringOptions& options_;
  const orienteering::SearchParams& params_;
  const long& iteration_;
  Clock::time_point t0_, last_report_;
};

}  // namespace

OrienteeringSolution solve_orienteering(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                        const OrienteeringOptions& options, OrienteeringStats* stats) {
  using orienteering::Search;
  // Two threads or more: parallel proposals on grids (sparse lists, where a perturbation
  // changes few routes and two proposals often combine), independent workers exchanging
  // their best on complete lists (TOP instances, where the local search after every
  // perturbation revisits every route, so proposals never combine and one annealing chain
  // of N proposals per step measured worse than N exchanging chains: BENCHMARKS.md).
  // Proposals run step by step with an iteration count (reproducible), asynchronously
  // with a time limit alone (no worker waits for another's perturbation).
  if (options.threads > 1 && !options.exchange) {
    if (options.exchange_every > 0 || p.neighbours_complete())
      return orienteering::solve_parallel(p, initial, options, stats);
    if ((options.time_limit_s > 0 && options.max_iterations < 0) || (options.asynchronous && options.max_iterations >= 0))
      return orienteering::solve_async(p, initial, options, stats);
    return orienteering::solve_proposals(p, initial, options, stats);
  }
  const orienteering::SearchParams params;
  long it = 0, since_best = 0;
  StopRule rule(options, params, it);
  OrienteeringSolution init = initial;
  init.routes.resize(p.vehicle_count());
  init.score = orienteering_score(p, init);
  const bool init_ok = orienteering_feasible(p, init);
  if (!init_ok) init = OrienteeringSolution{std::vector<std::vector<int>>(p.vehicle_count()), 0};

  const bool timed = options.time_limit_s > 0;
  // Polled from inside every phase (see Search::stop): Ctrl-C, the limit, the callback.
  auto should_stop = [&] {
    if (cancel_requested()) return true;
    double frac = 0;
    return rule.due(&frac);
  };

  Search s(p, options.seed);
  s.set_stop(should_stop);
  s.load(init);
  const std::vector<int> all_routes = orienteering::every_route(p);
  orienteering::polish_start(s, p, all_routes);
  auto best = s.snapshot();
  double best_len = s.total_length();
  auto cur = best;
  double cur_score = s.score(), cur_len = best_len;

  // Every reachable customer visited: nothing left to gain.
  double reachable_score = 0;
  for (int u = 0; u < p.customer_count(); ++u)
    if (p.score(u) > 0 && s.reach_any(u)) reachable_score += p.score(u);

  for (;; ++it) {
    if (s.stopped()) break;
    if (options.max_iterations >= 0 && it >= options.max_iterations) break;
    if (best.score >= reachable_score - 1e-9) break;
    if (!timed && options.max_iterations < 0) break;
    double frac = 0;
    if (rule.due(&frac)) break;
    // Parallel search (Parallel.cpp): at fixed iteration counts, maybe continue from the
    // best solution of all workers.
    if (options.exchange && options.exchange_every > 0 && it > 0 && it % options.exchange_every == 0) {
      OrienteeringSolution b;
      for (const auto& r : best.seq) b.routes.emplace_back(r.begin() + 1, r.end() - 1);
      b.score = best.score;
      double bl = best_len;
      if (options.exchange(it, b, bl)) {
        s.load(b);
        best = cur = s.snapshot();
        best_len = cur_len = s.total_length();
        cur_score = best.score;
        since_best = 0;
      }
    }
    bool give_up = false;
    const int visited = orienteering::perturb(s, p, params, all_routes, it, &give_up);
    if (give_up) break;
    const double sc = s.score(), ln = s.total_length();
    if (orienteering::better(sc, ln, best.score, best_len)) {
      best = s.snapshot();
      best_len = ln;
      since_best = 0;
    } else {
      ++since_best;
    }
    // Simulated annealing on the score; ties broken by length (Acceptance.hpp).
    const double temp = orienteering::temperature(params, s.full(), best.score, visited, frac);
    const bool accept = orienteering::accept(s.rng(), params, sc, ln, cur_score, cur_len, temp);
    if (s.full() && params.kick_every > 0 && since_best > 0 && since_best % params.kick_every == 0) {
      // Complete lists: a kick from the best, taken whatever its score (Acceptance.hpp).
      s.restore(best);
      orienteering::kick(s, p, params, all_routes);
      cur = s.snapshot();
      cur_score = s.score(), cur_len = s.total_length();
      if (orienteering::better(cur_score, cur_len, best.score, best_len)) {
        best = cur;
        best_len = cur_len;
        since_best = 0;
      }
    } else if (since_best > params.restart_after + params.restart_per_visit * visited) {
      s.restore(best);
      cur = best;
      cur_score = best.score, cur_len = best_len;
      since_best = 0;
    } else if (accept) {
      cur = s.snapshot();
      cur_score = sc, cur_len = ln;
    } else {
      s.restore(cur);
    }
  }
  s.restore(best);
  OrienteeringSolution out = s.extract();
  // Guard: never return anything infeasible or worse than the start.
  if (!orienteering_feasible(p, out) || out.score < init.score - 1e-9) out = init;
  out.score = orienteering_score(p, out);
  if (stats) {
    stats->iterations = it;
    stats->seconds = rule.elapsed_s();
    stats->initial_score = init.score;
  }
  return out;
}

}  // namespace heatcover::plan
