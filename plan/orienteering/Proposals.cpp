// Stepwise parallel proposals on grids with an iteration count (OrienteeringOptions::threads
// > 1, max_iterations): one annealing run whose steps are `threads` perturbations of the same
// current solution.
// The one idea: the best proposal of a step goes through the acceptance first, then every
// other proposal whose changed routes and newly visited customers no taken proposal touched,
// as a move of its own; so a step often makes two moves, and the result depends on the
// proposals only: the same for a given seed, iteration count and thread count. In full:
// docs/experiments/file-comments.md.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/Cancel.hpp"
#include "plan/orienteering/Acceptance.hpp"
#include "plan/orienteering/Parallel.hpp"

namespace heatcover::plan::orienteering {
namespace {

using Clock = std::chrono::steady_clock;

// The workers 1..n-1 of a step: start() hands them the step, finish() waits for them.
class StepPool {
 public:
  StepPool(int workers, std::function<void(int)> work) : work_(std::move(work)) {
    for (int k = 1; k < workers; ++k) threads_.emplace_back([this, k] { loop(k); });
  }
  ~StepPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
      ++generation_;
    }
    start_cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void start() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = int(threads_.size());
      ++generation_;
    }
    start_cv_.notify_all();
  }
  void finish() {
    std::unique_lock<std::mutex> lock(mutex_);
    done_cv_.wait(lock, [&] { return pending_ == 0; });
  }

 private:
  void loop(int k) {
    uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_cv_.wait(lock, [&] { return generation_ != seen; });
        seen = generation_;
        if (quit_) return;
      }
      work_(k);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (--pending_ == 0) done_cv_.notify_one();
      }
    }
  }

  std::function<void(int)> work_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  std::vector<std::thread> threads_;
  uint64_t generation_ = 0;
  int pending_ = 0;
  bool quit_ = false;
};

}  // namespace

OrienteeringSolution feasible_start(const OrienteeringProblem& p, const OrienteeringSolution& initial) {
  const int m = p.vehicle_count();
  OrienteeringSolution start = initial;
  start.routes.resize(m);
  start.score = orienteering_score(p, start);
  if (!orienteering_feasible(p, start)) start = OrienteeringSolution{std::vector<std::vector<int>>(m), 0};
  return start;
}

WorkerStops::WorkerStops(const OrienteeringOptions& options, std::function<double()> elapsed_s,
                         std::function<double()> fraction_done)
    : options_(options),
      elapsed_s_(std::move(elapsed_s)),
      fraction_done_(std::move(fraction_done)),
      last_report_(Clock::now()) {}

bool WorkerStops::shared() const {
  return stop_.load() || cancel_requested() || (options_.time_limit_s > 0 && elapsed_s_() >= options_.time_limit_s);
}

bool WorkerStops::caller() {
  if (shared()) return true;
  if (options_.keep_going &&
      Clock::now() - last_report_ > std::chrono::milliseconds(SearchParams().report_interval_ms)) {
    last_report_ = Clock::now();
    if (!options_.keep_going(fraction_done_())) {
      stop_all();
      return true;
    }
  }
  return false;
}

std::vector<std::unique_ptr<Search>> make_workers(const OrienteeringProblem& p,
                                                  const std::vector<std::optional<OrienteeringProblem>>& own,
                                                  uint64_t seed, WorkerStops& stops) {
  std::vector<std::unique_ptr<Search>> searches;
  for (size_t k = 0; k < own.size(); ++k) {
    searches.push_back(std::make_unique<Search>(own[k] ? *own[k] : p, seed + uint64_t(k)));
    if (k == 0)
      searches[k]->set_stop([&stops] { return stops.caller(); });
    else
      searches[k]->set_stop([&stops] { return stops.shared(); });
  }
  return searches;
}

OrienteeringSolution shared_search_result(const OrienteeringProblem& p, const Search::Snapshot& best,
                                          const OrienteeringSolution& initial, OrienteeringStats* stats,
                                          long perturbations, double seconds, int threads, long adoptions) {
  OrienteeringSolution out;
  for (const auto& r : best.seq) out.routes.emplace_back(r.begin() + 1, r.end() - 1);
  if (!orienteering_feasible(p, out) || orienteering_score(p, out) < initial.score - 1e-9) out = initial;
  out.score = orienteering_score(p, out);
  if (stats) {
    stats->iterations = perturbations;
    stats->seconds = seconds;
    stats->initial_score = initial.score;
    stats->threads = threads;
    stats->adoptions = adoptions;
  }
  return out;
}

OrienteeringSolution solve_proposals(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                     const OrienteeringOptions& options, OrienteeringStats* stats) {
  const int n = std::max(1, options.threads);
  const SearchParams params;
  const int m = p.vehicle_count();
  const auto t0 = Clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const bool timed = options.time_limit_s > 0;

  const OrienteeringSolution init = feasible_start(p, initial);

  // Per-worker problems only where the shared one is not thread-safe (a caching oracle).
  const std::vector<std::optional<OrienteeringProblem>> own = worker_problems(p, n);

  // Stops: Ctrl-C, the time limit, the caller (worker 0 only, throttled), any error.
  long step = 0;
  auto frac_used = [&] {
    double f = options.max_iterations > 0 ? double(step) / double(options.max_iterations) : 0.0;
    if (timed) f = std::max(f, elapsed_s() / options.time_limit_s);
    return f;
  };
  WorkerStops stops(options, elapsed_s, frac_used);
  auto caller_stop = [&] { return stops.caller(); };
  std::vector<std::unique_ptr<Search>> searches = make_workers(p, own, options.seed, stops);
  const std::vector<int> all_routes = every_route(p);

  Search& s0 = *searches[0];
  s0.load(init);
  polish_start(s0, p, all_routes);
  Search::Snapshot cur = s0.snapshot();
  double cur_len = s0.total_length();
  Search::Snapshot best = cur;
  double best_len = cur_len;
  for (int k = 1; k < n; ++k) searches[k]->restore(cur);

  double reachable_score = 0;
  for (int u = 0; u < p.customer_count(); ++u)
    if (p.score(u) > 0 && s0.reach_any(u)) reachable_score += p.score(u);

  // Node -> route in the current solution (-1: unvisited), kept up to date as proposals
  // are taken.
  std::vector<int> route_of(p.node_count(), -1);
  auto index_routes = [&] {
    std::fill(route_of.begin(), route_of.end(), -1);
    for (int r = 0; r < m; ++r)
      for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) route_of[cur.seq[r][i]] = r;
  };
  index_routes();

  std::vector<uint8_t> give_up(n, 0);
  std::vector<std::exception_ptr> errors(n);
  std::vector<uint8_t> restore_first(n, 0);
  auto propose = [&](int k) {
    try {
      Search& s = *searches[k];
      if (restore_first[k]) s.restore(cur);
      bool g = false;
      perturb(s, own[k] ? *own[k] : p, params, all_routes, step, &g);
      give_up[k] = g;
    } catch (...) {
      errors[k] = std::current_exception();
      stops.stop_all();
    }
  };

  long since_best = 0, perturbations = 0, merged = 0;
  {
    StepPool pool(n, propose);
    std::vector<std::vector<uint8_t>> changed(n, std::vector<uint8_t>(m, 0));
    std::vector<uint8_t> taken_routes(m, 0);
    std::vector<int> order;
    for (;; ++step) {
      bool any_stopped = false;
      for (const auto& s : searches) any_stopped |= s->stopped();
      if (any_stopped || stops.stopped()) break;
      if (options.max_iterations >= 0 && step >= options.max_iterations) break;
      if (best.score >= reachable_score - 1e-9) break;
      if (!timed && options.max_iterations < 0) break;
      if (caller_stop()) break;
      const double frac = frac_used();
      const int visited = s0.visited_count();

      pool.start();
      propose(0);
      pool.finish();
      for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
      perturbations += n;
      if (give_up[0]) break;

      // Which routes each proposal changed; the best proposal first, then by index.
      int b = 0;
      for (int k = 0; k < n; ++k) {
        for (int r = 0; r < m; ++r) changed[k][r] = searches[k]->route_seq(r) != cur.seq[r];
        if (k > 0 && better(searches[k]->score(), searches[k]->total_length(), searches[b]->score(),
                            searches[b]->total_length()))
          b = k;
      }
      order.assign(1, b);
      for (int k = 0; k < n; ++k)
        if (k != b) order.push_back(k);

      const double temp = temperature(params, s0.full(), best.score, visited, frac);
      std::fill(taken_routes.begin(), taken_routes.end(), 0);
      double run_score = cur.score, run_len = cur_len;
      const double base_score = cur.score, base_len = cur_len;
      int taken = 0;
      for (int k : order) {
        Search& s = *searches[k];
        bool any = false, clash = false;
        for (int r = 0; r < m; ++r)
          if (changed[k][r]) {
            any = true;
            clash |= taken_routes[r] != 0;
          }
        if (!any) continue;  // the current solution again: nothing to take
        if (clash) continue;
        for (int r = 0; r < m && !clash; ++r) {
          if (!changed[k][r]) continue;
          const auto& seq = s.route_seq(r);
          for (size_t i = 1; i + 1 < seq.size() && !clash; ++i) {
            const int owner = route_of[seq[i]];
            clash = owner >= 0 && !changed[k][owner];
          }
        }
        if (clash) continue;
        const double sc = run_score + (s.score() - base_score);
        const double ln = run_len + (s.total_length() - base_len);
        if (!accept(s.rng(), params, sc, ln, run_score, run_len, temp)) continue;
        for (int r = 0; r < m; ++r) {
          if (!changed[k][r]) continue;
          for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) route_of[cur.seq[r][i]] = -1;
          cur.seq[r] = s.route_seq(r);
          cur.len[r] = s.route_length(r);
          cur.cnt[r] = s.route_count(r);
          for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) route_of[cur.seq[r][i]] = r;
          taken_routes[r] = 1;
        }
        run_score = sc, run_len = ln;
        ++taken;
      }
      if (taken > 1) merged += taken - 1;
      if (taken > 0) {
        // Exact totals (the running sums add differences of doubles).
        cur.score = 0;
        cur_len = 0;
        for (int r = 0; r < m; ++r) {
          cur_len += cur.len[r];
          for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) cur.score += p.score(cur.seq[r][i]);
        }
      }
      if (better(cur.score, cur_len, best.score, best_len)) {
        best = cur;
        best_len = cur_len;
        since_best = 0;
      } else {
        since_best += n;
      }
      if (since_best > params.restart_after + params.restart_per_visit * visited) {
        cur = best;
        cur_len = best_len;
        index_routes();
        since_best = 0;
      }
      // The next step starts every worker from the current solution (a worker whose
      // proposal was taken whole, or changed nothing, needs no restore).
      for (int k = 0; k < n; ++k) {
        bool same = true;
        for (int r = 0; r < m && same; ++r) same = searches[k]->route_seq(r) == cur.seq[r];
        restore_first[k] = !same;
      }
    }
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);

  return shared_search_result(p, best, init, stats, perturbations, elapsed_s(), n, merged);
}

}  // namespace heatcover::plan::orienteering
