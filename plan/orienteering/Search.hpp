#pragma once
// The search state of the orienteering optimiser (plan/Orienteering.hpp): the routes as
// node sequences with their lengths and counts, the node -> (route, position) index, and
// the elementary edits every move is made of. The moves are defined by phase, one file
// each, the way one planning phase is one module:
//   State.cpp        construction, loading a solution, the spatial buckets
//   Insertion.cpp    best insertions, greedy repair (complete and sparse lists), extension
//   LocalSearch.cpp  2-opt, relocation, swaps, tail exchanges, replacement, the local search
//   Destroy.cpp      destroy operators and the segment re-walk (grids)
//   Acceptance.hpp   the search parameters, "better" and simulated-annealing acceptance
//   Driver.cpp       solve_orienteering(): the iterated local search loop
//   Proposals.cpp    threads > 1 on grids with --iterations: the same loop with each step's
//                    perturbations in parallel (reproducible)
//   Async.cpp        threads > 1 on grids with a time limit only: the same loop, each worker
//                    perturbing its own copy of the current solution without waiting
//   Parallel.cpp     threads > 1 on complete lists (TOP) or with exchange_every: independent
//                    loops exchanging their best
// Every move keeps the state feasible (each route within its budget) and the score equal
// to the sum of the visited customers' scores (tests/plan/OrienteeringMovesTest.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "plan/Orienteering.hpp"

namespace heatcover::plan::orienteering {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
// Complete lists: relocation and swaps look at this many nearest nodes only.
constexpr size_t kNear = 20;

// SplitMix64: a tiny, fully specified generator, so runs are identical on every platform.
struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  int below(int n) { return n <= 1 ? 0 : int(next() % uint64_t(n)); }
};

struct Insertion {
  int route = -1;
  int pos = -1;  // index in the route's sequence where the node goes
  double delta = kInf;
  int prev = -1, next = -1;  // the edge it breaks (to revalidate cached insertions)
};

class Search {
 public:
  Search(const OrienteeringProblem& p, uint64_t seed);

  void load(const OrienteeringSolution& s);

  OrienteeringSolution extract() const {
    OrienteeringSolution s;
    for (auto& r : seq_) s.routes.emplace_back(r.begin() + 1, r.end() - 1);
    s.score = score_;
    return s;
  }

  double score() const { return score_; }

  // Stop polling: `work` counts elementary evaluations since the last poll; the stop
  // function (clock, cancel flag, progress callback) runs about every kPollWork of them,
  // i.e. well under a millisecond apart. Once it says stop, every loop winds down.
  void set_stop(std::function<bool()> fn) { stop_fn_ = std::move(fn); }
  bool stop(size_t work = 1) {
    if (stopped_) return true;
    work_ += work;
    if (work_ < kPollWork) return false;
    work_ = 0;
    if (stop_fn_ && stop_fn_()) stopped_ = true;
    return stopped_;
  }
  bool stopped() const { return stopped_; }

  double total_length() const {
    double t = 0;
    for (double l : len_) t += l;
    return t;
  }
  int visited_count() const {
    int c = 0;
    for (int x : cnt_) c += x;
    return c;
  }

  // ---- elementary edits ----
  void insert_at(int u, int k, int pos) {
    auto& s = seq_[k];
    len_[k] += p_.dist(s[pos - 1], u) + p_.dist(u, s[pos]) - p_.dist(s[pos - 1], s[pos]);
    s.insert(s.begin() + pos, u);
    ++cnt_[k];
    score_ += p_.score(u);
    index_route(k, pos);
    mark(s[pos - 1]), mark(u), mark(s[pos + 1]);
  }
  void remove_node(int u) {
    const int k = route_of_[u], pos = pos_of_[u];
    auto& s = seq_[k];
    len_[k] -= p_.dist(s[pos - 1], u) + p_.dist(u, s[pos + 1]) - p_.dist(s[pos - 1], s[pos + 1]);
    s.erase(s.begin() + pos);
    --cnt_[k];
    score_ -= p_.score(u);
    route_of_[u] = -1;
    pos_of_[u] = -1;
    index_route(k, pos);
    mark(s[pos - 1]), mark(s[pos]);
  }

  // Cost of an insertion in "fraction of the vehicle's budget" so that length and time
  // budgets compare alike.
  double resource(int k, double delta) const {
    const auto& b = p_.vehicle(k).budget;
    double r = 0;
    if (std::isfinite(b.max_length)) r = delta / std::max(b.max_length, kEps);
    if (std::isfinite(b.max_time))
      r = std::max(r, (delta * b.time_per_length + b.time_per_visit) / std::max(b.max_time, kEps));
    if (!std::isfinite(b.max_length) && !std::isfinite(b.max_time)) r = delta;
    return r;
  }

  bool fits(int k, double len, int cnt) const { return p_.vehicle(k).budget.fits(len, cnt); }
  // Length route k could still grow by, for one more visit (time budgets included).
  double slack(int k) const {
    const auto& b = p_.vehicle(k).budget;
    double sl = b.max_length - len_[k];
    if (std::isfinite(b.max_time) && b.time_per_length > 0)
      sl = std::min(sl, (b.max_time - (cnt_[k] + 1 + b.base_visits) * b.time_per_visit) / b.time_per_length - len_[k]);
    return sl;
  }

  // near_only: with complete lists, only the edges next to u's nearest kNear nodes
  // (used by relocation, where a far position never shortens anything).
  Insertion best_in_route(int u, int k, bool near_only = false) const;

  Insertion best_insertion(int u, bool near_only = false) const;

  // A cached insertion is still exact while its edge exists and the route still fits.
  bool still_valid(Insertion& c) const {
    if (c.route < 0 || route_of_[c.prev] != c.route || route_of_[c.next] != c.route) return false;
    const int pp = pos_of_[c.prev];
    if (pos_of_[c.next] != pp + 1) return false;
    c.pos = pp + 1;
    return fits(c.route, len_[c.route] + c.delta, cnt_[c.route] + 1);
  }

  // Greedy insertion from a pool of unvisited customers, by score per resource, with
  // multiplicative noise in [1 - noise, 1 + noise]. Complete lists: after an insertion,
  // every candidate's best position in that route is recomputed. Sparse lists: cached
  // insertions stay until their edge breaks (then recomputed lazily), candidates near the
  // inserted node are recomputed at once, and its unvisited neighbours join the pool.
  int repair(std::vector<int> pool, double noise, std::vector<int>* inserted = nullptr);

  // Sparse lists: the same greedy rule through a max-heap of (value, candidate, route)
  // entries, checked lazily when popped: an entry whose edge is gone or whose route no
  // longer fits is recomputed and pushed again. A node's value changes only that way or
  // when a neighbour is inserted next to it (then its entry for that route is pushed
  // anew), so a pick costs O(log pool) instead of a scan of the whole pool.
  struct HeapEntry {
    double value;
    int node, route;
    uint32_t version;
    bool operator<(const HeapEntry& o) const {
      if (value != o.value) return value < o.value;
      if (node != o.node) return node > o.node;
      return route > o.route;
    }
  };
  int repair_sparse(std::vector<int> pool, double noise, std::vector<int>* inserted);

  // ---- local search ----

  // 2-opt within route k, first improvement, from every position (full) or from the
  // given nodes' positions.
  bool two_opt(int k);

  // Sparse 2-opt from the edges next to the given nodes: for edge (a, b) and c near a in
  // the same route, the reversal that creates edge (a, c). Each improving move is applied
  // at once (first improvement); a node's edges are retried until none improves.
  bool two_opt_near(const std::vector<int>& nodes);

  // Moves one customer to its cheapest position in any route when that shortens the
  // fleet's total length (or keeps it and balances nothing: strict decrease only).
  bool relocate(const std::vector<int>& nodes);

  // Exchanges customers u and w of two routes in place when the total length falls and
  // both routes still fit.
  bool swap_between(const std::vector<int>& nodes);

  // 2-opt* between two routes (sparse lists): for edge (a, b) of route k1 and a node c
  // near a in route k2 with edge (c, d), the routes swap the customers after a and after
  // c, each keeping its own end (its launch with --return, or a free end). Applied when
  // the fleet's length falls and both routes fit; untangles routes that cross.
  bool tail_exchange(const std::vector<int>& nodes);

  // An unvisited customer u replaces a visited v of lower score in v's route when the route
  // still fits: u goes into v's place or onto one of the three cheapest edges for u that do
  // not touch v (net of v's removal). Candidate edges and v's: every edge and every
  // visited node (complete lists) or those next to u's neighbours (sparse).
  bool replace(const std::vector<int>& unvisited);

  // Sparse mode: unvisited customers nearest to node a (ring search over a bucket grid),
  // for routes whose neighbourhood is used up but whose budget is not.
  void build_buckets();
  size_t bucket_of(double x, double y) const {
    const int bx = std::min(bw_ - 1, std::max(0, int((x - bminx_) / kBucket)));
    const int by = std::min(bh_ - 1, std::max(0, int((y - bminy_) / kBucket)));
    return size_t(by) * bw_ + bx;
  }
  std::vector<int> far_candidates(int a, int k, int want) const;
  // Inserts the best far candidate next to an anchor of route k (its last customer, or a
  // random one) and grows from there with repair(). Returns true if anything was added.
  bool extend(int k, std::vector<int>* inserted = nullptr);

  const std::vector<int>& near(int u) const { return near_.empty() ? p_.neighbours(u) : near_[u]; }

  bool reach_any(int u) const {
    for (int k = 0; k < p_.vehicle_count(); ++k)
      if (reach_[size_t(u) * p_.vehicle_count() + k]) return true;
    return false;
  }

  std::vector<int> visited_nodes() const {
    std::vector<int> v;
    for (auto& r : seq_)
      for (size_t i = 1; i + 1 < r.size(); ++i) v.push_back(r[i]);
    return v;
  }

  // Unvisited customers worth trying: all of them (full lists) or those near `around`.
  std::vector<int> unvisited_near(const std::vector<int>& around);

  // Local search around `touched` nodes (all visited nodes when full). Sparse lists: the
  // first round works on `touched`, later rounds only on the nodes whose route edges the
  // previous moves changed (and the insertions), so a round costs what it changed.
  void local_search(std::vector<int> touched, const std::vector<int>& routes);

  void local_search_sparse(std::vector<int> active);

  void sort_by_score(std::vector<int>& v) const {
    std::sort(v.begin(), v.end(), [&](int a, int b) {
      return p_.score(a) != p_.score(b) ? p_.score(a) > p_.score(b) : a < b;
    });
  }

  // ---- destroy operators; return the removed nodes ----
  std::vector<int> destroy(int op, int q);

  // ---- segment re-walk (sparse lists: grids) ----
  // Cuts the customers between positions i and j of one route (nodes a = s[i], b = s[j])
  // and re-plans that stretch as a path from a to b through unvisited customers with a
  // beam search over the neighbour lists, within the stretch's old length plus the route's
  // slack. States are ranked by score - rate x (length + distance to b), with `rate` the
  // solution's score per unit of length, times a little noise; the richest complete path
  // (then the shortest) replaces the stretch. On a grid this re-routes a piece of a walk
  // cell by cell, which insertions one at a time rarely find. Returns the inserted nodes.
  std::vector<int> rewalk(int q, std::vector<int>* removed_out);

  double total_score_rate() const {
    const double l = total_length();
    return l > 0 ? score_ / l : 0;
  }

  // ---- snapshots ----
  struct Snapshot {
    std::vector<std::vector<int>> seq;
    std::vector<double> len;
    std::vector<int> cnt;
    double score = 0;
  };
  Snapshot snapshot() const { return {seq_, len_, cnt_, score_}; }
  void restore(const Snapshot& s) {
    for (auto& r : seq_)
      for (size_t i = 1; i + 1 < r.size(); ++i) route_of_[r[i]] = -1, pos_of_[r[i]] = -1;
    seq_ = s.seq;
    len_ = s.len;
    cnt_ = s.cnt;
    score_ = s.score;
    for (int k = 0; k < int(seq_.size()); ++k) index_route(k, 0);
  }

  // Replaces the given routes by s's; every other route must already equal s's (so the
  // state becomes s, whose score it takes). Copies only what changed.
  void restore_routes(const Snapshot& s, const std::vector<int>& routes) {
    for (int k : routes)
      for (size_t i = 1; i + 1 < seq_[k].size(); ++i) route_of_[seq_[k][i]] = -1, pos_of_[seq_[k][i]] = -1;
    for (int k : routes) {
      seq_[k] = s.seq[k];
      len_[k] = s.len[k];
      cnt_[k] = s.cnt[k];
    }
    score_ = s.score;
    for (int k : routes) index_route(k, 0);
  }

  const std::vector<int>& route_seq(int k) const { return seq_[k]; }
  double route_length(int k) const { return len_[k]; }
  int route_count(int k) const { return cnt_[k]; }
  int route_of(int u) const { return route_of_[u]; }
  bool full() const { return full_; }
  Rng& rng() { return rng_; }

 private:
  void index_route(int k, int from) {
    const auto& s = seq_[k];
    for (size_t i = size_t(std::max(0, from)); i < s.size(); ++i) route_of_[s[i]] = k, pos_of_[s[i]] = int(i);
  }
  // Nodes whose route edges changed since dirty_ was last cleared (sparse local search).
  void mark(int u) {
    if (track_) dirty_.push_back(u);
  }
  // After a reversal only the reversed positions change.
  void index_range(int k, int lo, int hi) {
    const auto& s = seq_[k];
    for (int i = lo; i <= hi; ++i) route_of_[s[i]] = k, pos_of_[s[i]] = i;
  }
  void recompute(int k) {
    const auto& s = seq_[k];
    double l = 0;
    for (size_t i = 1; i < s.size(); ++i) l += p_.dist(s[i - 1], s[i]);
    len_[k] = l;
    cnt_[k] = int(s.size()) - 2;
  }

  const OrienteeringProblem& p_;
  Rng rng_;
  bool full_ = true;
  std::vector<std::vector<int>> seq_;
  std::vector<double> len_;
  std::vector<int> cnt_;
  std::vector<int> route_of_, pos_of_;
  std::vector<uint32_t> stamp_;
  std::vector<uint8_t> reach_;
  std::vector<std::vector<int>> near_;
  std::vector<int> slot_;  // repair(): candidate index of a node (sparse mode), else -1
  static constexpr double kBucket = 4.0;
  double bminx_ = 0, bminy_ = 0;
  int bw_ = 0, bh_ = 0;
  std::vector<std::vector<int>> buckets_;
  uint32_t stamp_id_ = 0;
  std::vector<double> factor_;     // repair_sparse(): noise factor per node
  std::vector<uint32_t> version_;  // repair_sparse(): heap entry version per (node, route)
  bool track_ = false;
  std::vector<int> dirty_;
  double score_ = 0;
  static constexpr size_t kPollWork = 4096;
  std::function<bool()> stop_fn_;
  size_t work_ = 0;
  bool stopped_ = false;
};

}  // namespace heatcover::plan::orienteering
