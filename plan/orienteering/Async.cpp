// Asynchronous parallel proposals for timed runs on grids (OrienteeringOptions::threads > 1,
// a time limit and no iteration count): one annealing run whose perturbations `threads`
// workers compute without waiting for each other.
// The one idea: a worker perturbs its own copy of the current solution outside the lock and
// submits it under the lock; if the routes it changed are unchanged in the current solution
// since its copy, they go through the annealing acceptance as a move of their own (merged
// with what the other workers changed), otherwise the whole proposal replaces the current
// solution only if better. Not reproducible (runs with --iterations use Proposals.cpp). Only
// worker 0 calls keep_going; a stop reaches every worker. In full:
// docs/experiments/file-comments.md.
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/Cancel.hpp"
#include "core/ErrorContext.hpp"
#include "plan/orienteering/Acceptance.hpp"
#include "plan/orienteering/Parallel.hpp"

namespace heatcover::plan::orienteering {
namespace {

using Clock = std::chrono::steady_clock;

int visited_in(const Search::Snapshot& s) {
  int c = 0;
  for (int x : s.cnt) c += x;
  return c;
}

}  // namespace

OrienteeringSolution solve_async(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                 const OrienteeringOptions& options, OrienteeringStats* stats) {
  const int n = std::max(1, options.threads);
  const SearchParams params;
  const int m = p.vehicle_count();
  const auto t0 = Clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const double limit_s = options.time_limit_s;
  const bool timed = limit_s > 0;
  // A count of perturbations (OrienteeringOptions::asynchronous), else -1.
  const long cap = options.max_iterations >= 0 ? options.max_iterations * n : -1;
  std::atomic<long> started{0};

  const OrienteeringSolution init = feasible_start(p, initial);

  const std::vector<std::optional<OrienteeringProblem>> own = worker_problems(p, n);

  // Stops: Ctrl-C, the time limit, the caller (worker 0 only, throttled), an error, the
  // end of the search (everything reachable visited, or nothing fits).
  auto frac_used = [&] {
    double f = cap > 0 ? double(started.load()) / double(cap) : 0.0;
    if (timed) f = std::max(f, elapsed_s() / limit_s);
    return std::min(1.0, f);
  };
  WorkerStops stops(options, elapsed_s, frac_used);
  auto shared_stop = [&] { return stops.shared(); };
  auto caller_stop = [&] { return stops.caller(); };
  std::vector<std::unique_ptr<Search>> searches = make_workers(p, own, options.seed, stops);
  const std::vector<int> all_routes = every_route(p);

  Search& s0 = *searches[0];
  s0.load(init);
  polish_start(s0, p, all_routes);

  double reachable_score = 0;
  for (int u = 0; u < p.customer_count(); ++u)
    if (p.score(u) > 0 && s0.reach_any(u)) reachable_score += p.score(u);

  // ---- the shared state (guarded by mutex) ----
  std::mutex mutex;
  Search::Snapshot cur = s0.snapshot();
  double cur_len = s0.total_length();
  Search::Snapshot best = cur;
  double best_len = cur_len;
  std::vector<uint64_t> version(m, 0);
  std::vector<int> route_of(p.node_count(), -1);  // node -> route in cur (-1: unvisited)
  auto index_routes = [&] {
    std::fill(route_of.begin(), route_of.end(), -1);
    for (int r = 0; r < m; ++r)
      for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) route_of[cur.seq[r][i]] = r;
  };
  index_routes();
  // Exact totals of cur (running sums would add differences of doubles).
  auto total_cur = [&] {
    cur.score = 0;
    cur_len = 0;
    for (int r = 0; r < m; ++r) {
      cur_len += cur.len[r];
      for (size_t i = 1; i + 1 < cur.seq[r].size(); ++i) cur.score += p.score(cur.seq[r][i]);
    }
  };
  // cur changed where `changed` says: new versions, the index, the totals.
  auto replaced = [&](const std::vector<uint8_t>& changed) {
    for (int r = 0; r < m; ++r)
      if (changed[r]) ++version[r];
    index_routes();
    total_cur();
  };
  long since_best = 0, perturbations = 0, stale_taken = 0;

  std::vector<std::exception_ptr> errors(n);
  auto work = [&](int k) {
    try {
      Search& s = *searches[k];
      const OrienteeringProblem& pk = own[k] ? *own[k] : p;
      // What this worker's Search was copied from: per route, the version and sequence
      // and length; need[r]: route r differs from that copy (changed by a proposal that
      // was not taken).
      std::vector<uint64_t> base_version;
      std::vector<std::vector<int>> base_seq;
      std::vector<double> base_len;
      std::vector<uint8_t> need(m, 0), changed(m, 0), differ(m, 0);
      std::vector<int> copy;
      // Route r of this worker's plan into the current solution (under the lock).
      auto take_route = [&](int r) {
        cur.seq[r] = s.route_seq(r);
        cur.len[r] = s.route_length(r);
        cur.cnt[r] = s.route_count(r);
      };
      double best_score = 0;
      int visited = 0;
      std::unique_lock<std::mutex> lock(mutex);
      base_version = version;
      base_seq = cur.seq;
      base_len = cur.len;
      if (k > 0) s.restore(cur);
      for (long it = 0;; ++it) {
        // 1. (locked) catch up with the current solution.
        if (stops.stopped()) break;
        if (best.score >= reachable_score - 1e-9) {
          stops.stop_all();
          break;
        }
        // The count is reached: the others finish the perturbations they have begun.
        if (cap >= 0 && started.load() >= cap) break;
        started.fetch_add(1);
        copy.clear();
        for (int r = 0; r < m; ++r)
          if (need[r] || base_version[r] != version[r]) {
            copy.push_back(r);
            base_version[r] = version[r];
            base_seq[r] = cur.seq[r];
            base_len[r] = cur.len[r];
            need[r] = 0;
          }
        s.restore_routes(cur, copy);
        const double base_score = cur.score;
        best_score = best.score;
        visited = visited_in(cur);
        lock.unlock();

        // 2. (unlocked) one perturbation.
        if (k == 0 ? caller_stop() : shared_stop()) {
          stops.stop_all();
          lock.lock();
          break;
        }
        const double temp = temperature(params, s.full(), best_score, visited, frac_used());
        bool give_up = false;
        perturb(s, pk, params, all_routes, it, &give_up);
        if (give_up) {
          stops.stop_all();
          lock.lock();
          break;
        }
        bool any = false;
        double dlen = 0;
        for (int r = 0; r < m; ++r) {
          changed[r] = s.route_seq(r) != base_seq[r];
          if (changed[r]) {
            any = true;
            dlen += s.route_length(r) - base_len[r];
          }
        }
        const double dscore = s.score() - base_score;

        // 3. (locked) submit against the current solution.
        lock.lock();
        ++perturbations;
        if (any) {
          bool clash = false;
          for (int r = 0; r < m && !clash; ++r) clash = changed[r] && version[r] != base_version[r];
          for (int r = 0; r < m && !clash; ++r) {
            if (!changed[r]) continue;
            const auto& seq = s.route_seq(r);
            for (size_t i = 1; i + 1 < seq.size() && !clash; ++i) {
              const int owner = route_of[seq[i]];
              clash = owner >= 0 && !changed[owner];
            }
          }
          bool stale = false;
          for (int r = 0; r < m && !stale; ++r) stale = version[r] != base_version[r];
          if (!clash) {
            const double sc = cur.score + dscore, ln = cur_len + dlen;
            if (accept(s.rng(), params, sc, ln, cur.score, cur_len, temp)) {
              for (int r = 0; r < m; ++r)
                if (changed[r]) take_route(r);
              replaced(changed);
              for (int r = 0; r < m; ++r)
                if (changed[r]) base_version[r] = version[r], base_seq[r] = cur.seq[r], base_len[r] = cur.len[r];
              if (stale) ++stale_taken;
            } else {
              for (int r = 0; r < m; ++r) need[r] |= changed[r];
            }
          } else if (better(s.score(), s.total_length(), cur.score, cur_len)) {
            for (int r = 0; r < m; ++r) {
              differ[r] = s.route_seq(r) != cur.seq[r];
              if (differ[r]) take_route(r);
            }
            replaced(differ);
            for (int r = 0; r < m; ++r)
              base_version[r] = version[r], base_seq[r] = cur.seq[r], base_len[r] = cur.len[r], need[r] = 0;
            ++stale_taken;
          } else {
            for (int r = 0; r < m; ++r) need[r] |= changed[r];
          }
        }
        if (better(cur.score, cur_len, best.score, best_len)) {
          best = cur;
          best_len = cur_len;
          since_best = 0;
        } else {
          ++since_best;
        }
        if (since_best > params.restart_after + params.restart_per_visit * visited) {
          for (int r = 0; r < m; ++r) differ[r] = best.seq[r] != cur.seq[r];
          cur = best;
          replaced(differ);
          since_best = 0;
        }
        if (s.stopped()) {
          stops.stop_all();
          break;
        }
      }
    } catch (...) {
      errors[k] = std::current_exception();
      stops.stop_all();
    }
  };
  {
    std::vector<std::thread> pool;
    for (int k = 1; k < n; ++k) pool.emplace_back(carry_stages(work), k);
    work(0);
    for (auto& t : pool) t.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);

  return shared_search_result(p, best, init, stats, perturbations, elapsed_s(), n, stale_taken);
}

}  // namespace heatcover::plan::orienteering
