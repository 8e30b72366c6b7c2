// Independent parallel runs of the one-thread search (Driver.cpp), for complete neighbour
// lists (TOP instances) or exchange_every > 0: worker k seeded seed + k, the workers meeting
// every exchange_every iterations.
// The one idea: at a meeting each worker k > 0 whose best is worse continues from the best of
// all, while worker 0 stays the one-thread search step for step, so at a fixed iteration count
// more threads never give less; with a time limit nobody waits (post or take the best). In
// full: docs/experiments/file-comments.md.
#include "plan/orienteering/Parallel.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/ErrorContext.hpp"
#include "plan/orienteering/Acceptance.hpp"

namespace heatcover::plan::orienteering {

std::vector<std::optional<OrienteeringProblem>> worker_problems(const OrienteeringProblem& p, int n) {
  std::vector<std::optional<OrienteeringProblem>> own(size_t(n > 0 ? n : 0));
  for (int k = 1; k < n; ++k)
    if (p.detour_oracle())
      if (auto fresh = p.detour_oracle()->for_another_thread()) {
        own[k].emplace(p);
        own[k]->set_detour_oracle(std::move(fresh));
      }
  return own;
}
namespace {

struct Slot {
  OrienteeringSolution best;
  double length = kInf;
  bool valid = false;
};

// The meeting point of the workers. Synchronous (no time limit: reproducible runs): a
// barrier whose last arrival does the exchange. Asynchronous (a time limit: the result
// depends on the clock anyway): a worker never waits; it posts its best if it beats the
// best posted so far, or takes that one if it beats its own.
class Exchange {
 public:
  Exchange(int workers, bool synchronous)
      : synchronous_(synchronous), slots_(workers), inbox_(workers), active_(workers) {}

  // Worker k at an exchange point: true when it is to continue from the solution now in
  // best / length.
  bool meet(int k, OrienteeringSolution& best, double& length) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!synchronous_) {
      if (!global_.valid || better(best.score, length, global_.best.score, global_.length)) {
        global_ = {best, length, true};
        return false;
      }
      if (!better(global_.best.score, global_.length, best.score, length)) return false;
      best = global_.best;
      length = global_.length;
      ++adoptions_;
      return true;
    }
    slots_[k] = {best, length, true};
    inbox_[k].reset();
    const uint64_t generation = generation_;
    if (++arrived_ == active_) {
      release();
    } else {
      cv_.wait(lock, [&] { return generation_ != generation; });
    }
    if (!inbox_[k]) return false;
    best = std::move(inbox_[k]->best);
    length = inbox_[k]->length;
    inbox_[k].reset();
    ++adoptions_;
    return true;
  }

  // Worker k has ended with its final solution: later exchanges still see it.
  void leave(int k, const OrienteeringSolution& final_best, double length) {
    std::unique_lock<std::mutex> lock(mutex_);
    slots_[k] = {final_best, length, true};
    --active_;
    if (synchronous_ && active_ > 0 && arrived_ == active_) release();
  }

  long adoptions() const { return adoptions_; }

 private:
  // Called with the lock held by the last worker to arrive.
  void release() {
    int g = -1;
    for (int k = 0; k < int(slots_.size()); ++k)
      if (slots_[k].valid && (g < 0 || better(slots_[k].best.score, slots_[k].length, slots_[g].best.score, slots_[g].length)))
        g = k;
    if (g >= 0)
      for (int k = 1; k < int(slots_.size()); ++k)
        if (k != g && better(slots_[g].best.score, slots_[g].length, slots_[k].best.score, slots_[k].length))
          inbox_[k] = slots_[g];
    arrived_ = 0;
    ++generation_;
    cv_.notify_all();
  }

  const bool synchronous_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Slot> slots_;
  std::vector<std::optional<Slot>> inbox_;
  Slot global_;  // asynchronous mode: the best posted so far
  int active_ = 0;
  int arrived_ = 0;
  uint64_t generation_ = 0;
  long adoptions_ = 0;
};

double total_length(const OrienteeringProblem& p, const OrienteeringSolution& s) {
  double l = 0;
  for (int k = 0; k < int(s.routes.size()); ++k) l += orienteering_route_length(p, k, s.routes[k]);
  return l;
}

}  // namespace

OrienteeringSolution solve_parallel(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                    const OrienteeringOptions& options, OrienteeringStats* stats) {
  const int n = std::max(1, options.threads);
  const SearchParams params;
  const long every = options.exchange_every > 0 ? options.exchange_every : params.exchange_every;
  // Reproducible runs (no time limit) meet at a barrier; timed runs never wait.
  Exchange exchange(n, !(options.time_limit_s > 0));
  std::atomic<bool> stop_all{false};

  // Per-worker problems only where the shared one is not thread-safe (a caching oracle).
  const std::vector<std::optional<OrienteeringProblem>> own = worker_problems(p, n);

  std::vector<OrienteeringSolution> results(n);
  std::vector<OrienteeringStats> wstats(n);
  std::vector<std::exception_ptr> errors(n);
  auto work = [&](int k) {
    const OrienteeringProblem& pk = own[k] ? *own[k] : p;
    OrienteeringOptions o = options;
    o.threads = 1;
    o.seed = options.seed + uint64_t(k);
    o.exchange_every = every;
    if (k == 0) {
      o.keep_going = [&](double frac) {
        if (stop_all.load()) return false;
        if (options.keep_going && !options.keep_going(frac)) {
          stop_all.store(true);
          return false;
        }
        return true;
      };
    } else {
      o.keep_going = [&](double) { return !stop_all.load(); };
    }
    o.exchange = [&, k](long, OrienteeringSolution& best, double& length) { return exchange.meet(k, best, length); };
    try {
      results[k] = solve_orienteering(pk, initial, o, &wstats[k]);
    } catch (...) {
      errors[k] = std::current_exception();
      stop_all.store(true);
      results[k] = OrienteeringSolution{};
    }
    exchange.leave(k, results[k], errors[k] ? kInf : total_length(pk, results[k]));
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(carry_stages(work), k);
  work(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);

  int g = 0;
  std::vector<double> lengths(n);
  for (int k = 0; k < n; ++k) lengths[k] = total_length(p, results[k]);
  for (int k = 1; k < n; ++k)
    if (better(results[k].score, lengths[k], results[g].score, lengths[g])) g = k;
  if (stats) {
    *stats = wstats[0];
    stats->iterations = 0;
    for (const auto& w : wstats) stats->iterations += w.iterations, stats->seconds = std::max(stats->seconds, w.seconds);
    stats->threads = n;
    stats->adoptions = exchange.adoptions();
  }
  return results[g];
}

}  // namespace heatcover::plan::orienteering
