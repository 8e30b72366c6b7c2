// The optimiser behind `--algorithm best` and `bench top`: an iterated local search with
// destroy/repair perturbations (an ALNS without adaptive weights) for the team
// orienteering problem.
//
// One iteration: remove q customers (random, a route segment, a spatial cluster, the
// worst score-per-length, or a whole route) or, on grids, re-walk a stretch of a route
// with a beam search (Search::rewalk); re-insert greedily by score per resource used
// (with noise), then local search on what changed: 2-opt and relocation within and
// between routes (shorter routes free budget), 1-1 swaps and (grids) tail exchanges
// between routes, insertion of unvisited customers and replacement of a visited customer
// by a better unvisited one. On grids the local search rounds after the first revisit only
// the nodes whose route edges changed, and repair keeps its candidates in a lazy max-heap.
// Acceptance: simulated annealing on the score with a linearly falling temperature, and
// a return to the best solution after a run of non-improving iterations.
//
// Candidate positions come from neighbour lists, so on a grid with tens of thousands of
// rewarding cells an evaluation touches only nearby route positions; with complete lists
// (TOP instances) every position is tried.
//
// Every loop that can run long (greedy repair over a huge pool, local search over a whole
// fleet's routes) polls stop() between moves, so the time limit and Ctrl-C hold in every
// phase, the first local search from the starting plan included; a stop leaves a feasible
// state, so the best solution so far is returned.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include "core/Cancel.hpp"
#include "plan/Orienteering.hpp"

namespace heatcover::plan {
namespace {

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
  Search(const OrienteeringProblem& p, uint64_t seed) : p_(p), rng_{seed} {
    const int m = p.vehicle_count();
    seq_.assign(m, {});
    len_.assign(m, 0);
    cnt_.assign(m, 0);
    route_of_.assign(p.node_count(), -1);
    pos_of_.assign(p.node_count(), -1);
    stamp_.assign(p.node_count(), 0);
    full_ = p.neighbours_complete();
    // A customer that no vehicle could visit alone (straight-line lower bound) is never
    // evaluated again: on budget-tight TOP instances most points are out of reach.
    reach_.assign(size_t(p.customer_count()) * m, 0);
    for (int u = 0; u < p.customer_count(); ++u)
      for (int k = 0; k < m; ++k) {
        const double lb = p.straight_dist(p.start_node(k), u) + p.straight_dist(u, p.end_node(k));
        reach_[size_t(u) * m + k] = p.vehicle(k).budget.fits(lb, 1) ? 1 : 0;
      }
    if (!full_) build_buckets();
    // Complete lists: the kNear nearest nodes that matter (reachable customers, depots).
    if (full_ && !p.neighbours(0).empty()) {
      near_.assign(p.node_count(), {});
      for (int u = 0; u < p.node_count(); ++u)
        for (int v : p.neighbours(u)) {
          if (near_[u].size() >= kNear) break;
          if (!p.is_customer(v) || reach_any(v)) near_[u].push_back(v);
        }
    }
    for (int k = 0; k < m; ++k) {
      seq_[k] = {p.start_node(k), p.end_node(k)};
      len_[k] = p.dist(p.start_node(k), p.end_node(k));
      index_route(k, 0);
    }
  }

  void load(const OrienteeringSolution& s) {
    for (int k = 0; k < p_.vehicle_count(); ++k) {
      for (size_t i = 1; i + 1 < seq_[k].size(); ++i) route_of_[seq_[k][i]] = -1;
      seq_[k] = {p_.start_node(k)};
      if (k < int(s.routes.size())) seq_[k].insert(seq_[k].end(), s.routes[k].begin(), s.routes[k].end());
      seq_[k].push_back(p_.end_node(k));
      recompute(k);
      index_route(k, 0);
    }
    score_ = 0;
    for (auto& r : seq_)
      for (size_t i = 1; i + 1 < r.size(); ++i) score_ += p_.score(r[i]);
  }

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
  Insertion best_in_route(int u, int k, bool near_only = false) const {
    Insertion best;
    if (!reach_[size_t(u) * p_.vehicle_count() + k] || !fits(k, len_[k], cnt_[k] + 1)) return best;
    const auto& s = seq_[k];
    auto eval = [&](int pos) {
      const double d = p_.dist(s[pos - 1], u) + p_.dist(u, s[pos]) - p_.dist(s[pos - 1], s[pos]);
      if (d < best.delta - kEps && fits(k, len_[k] + d, cnt_[k] + 1)) best = {k, pos, d, s[pos - 1], s[pos]};
    };
    const auto& nb = near(u);
    if (full_ && !(near_only && !nb.empty())) {
      for (size_t pos = 1; pos < s.size(); ++pos) eval(int(pos));
    } else {
      for (size_t t = 0; t < nb.size(); ++t) {
        const int v = nb[t];
        if (route_of_[v] != k) continue;
        const int i = pos_of_[v];
        if (i > 0) eval(i);
        if (i + 1 < int(s.size())) eval(i + 1);
      }
    }
    return best;
  }

  Insertion best_insertion(int u, bool near_only = false) const {
    Insertion best;
    for (int k = 0; k < p_.vehicle_count(); ++k) {
      Insertion c = best_in_route(u, k, near_only);
      if (c.delta < best.delta - kEps) best = c;
    }
    return best;
  }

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
  int repair(std::vector<int> pool, double noise, std::vector<int>* inserted = nullptr) {
    if (!full_) return repair_sparse(std::move(pool), noise, inserted);
    const int m = p_.vehicle_count();
    ++stamp_id_;
    std::vector<int> cand;
    for (int u : pool)
      if (route_of_[u] < 0 && stamp_[u] != stamp_id_ && p_.score(u) > 0) {
        stamp_[u] = stamp_id_;
        cand.push_back(u);
      }
    std::vector<Insertion> cache(cand.size() * m);
    std::vector<double> factor(cand.size());
    if (!full_ && slot_.size() != size_t(p_.node_count())) slot_.assign(p_.node_count(), -1);
    auto fill = [&](size_t i) {
      for (int k = 0; k < m; ++k) cache[i * m + k] = best_in_route(cand[i], k);
    };
    for (size_t i = 0; i < cand.size(); ++i) {
      if (!stop(size_t(m))) fill(i);  // unfilled entries are skipped: the loop below stops
      factor[i] = noise > 0 ? 1.0 + noise * (2 * rng_.uniform() - 1) : 1.0;
      if (!full_) slot_[cand[i]] = int(i);
    }
    int count = 0;
    for (;;) {
      if (stop(cand.size() * size_t(m) + 1)) break;
      double best_val = -1;
      size_t bi = 0;
      int bk = -1;
      for (size_t i = 0; i < cand.size(); ++i)
        for (int k = 0; k < m; ++k) {
          Insertion& c = cache[i * m + k];
          if (c.route < 0) continue;
          if (!full_ && !still_valid(c)) {
            c = best_in_route(cand[i], k);
            if (c.route < 0) continue;
          }
          const double v = p_.score(cand[i]) * factor[i] / (resource(k, c.delta) + 1e-6);
          if (v > best_val) best_val = v, bi = i, bk = k;
        }
      if (bk < 0) break;
      const int u = cand[bi];
      insert_at(u, bk, cache[bi * m + bk].pos);
      ++count;
      if (inserted) inserted->push_back(u);
      // Drop u from the pool (swap with the last).
      const size_t last = cand.size() - 1;
      if (!full_) slot_[cand[last]] = int(bi), slot_[u] = -1;
      cand[bi] = cand[last];
      factor[bi] = factor[last];
      for (int k = 0; k < m; ++k) cache[bi * m + k] = cache[last * m + k];
      cand.pop_back();
      factor.pop_back();
      cache.resize(cand.size() * m);
      if (full_) {
        for (size_t i = 0; i < cand.size(); ++i) cache[i * m + bk] = best_in_route(cand[i], bk);
        continue;
      }
      for (int v : p_.neighbours(u)) {
        if (!p_.is_customer(v) || route_of_[v] >= 0 || p_.score(v) <= 0) continue;
        if (stamp_[v] == stamp_id_ && slot_[v] >= 0) {
          cache[size_t(slot_[v]) * m + bk] = best_in_route(v, bk);
        } else if (stamp_[v] != stamp_id_) {
          stamp_[v] = stamp_id_;
          slot_[v] = int(cand.size());
          cand.push_back(v);
          cache.resize(cand.size() * m);
          factor.push_back(noise > 0 ? 1.0 + noise * (2 * rng_.uniform() - 1) : 1.0);
          fill(cand.size() - 1);
        }
      }
    }
    if (!full_)
      for (int u : cand) slot_[u] = -1;
    return count;
  }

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
  int repair_sparse(std::vector<int> pool, double noise, std::vector<int>* inserted) {
    const int m = p_.vehicle_count();
    ++stamp_id_;
    if (factor_.size() != size_t(p_.node_count())) factor_.assign(p_.node_count(), 1.0);
    if (version_.size() != size_t(p_.node_count()) * m) version_.assign(size_t(p_.node_count()) * m, 0);
    std::vector<HeapEntry> heap;
    auto push = [&](int u, int k) {
      const Insertion c = best_in_route(u, k);
      const uint32_t ver = ++version_[size_t(u) * m + k];
      if (c.route < 0) return;
      heap.push_back({p_.score(u) * factor_[u] / (resource(k, c.delta) + 1e-6), u, k, ver});
      std::push_heap(heap.begin(), heap.end());
    };
    std::vector<uint8_t> seen_route(m, 0);
    auto add = [&](int u) {
      if (route_of_[u] >= 0 || stamp_[u] == stamp_id_ || p_.score(u) <= 0 || !p_.is_customer(u)) return;
      stamp_[u] = stamp_id_;
      factor_[u] = noise > 0 ? 1.0 + noise * (2 * rng_.uniform() - 1) : 1.0;
      if (stop(size_t(m))) return;
      // Only routes with a node among u's neighbours can take u (sparse positions).
      for (int v : p_.neighbours(u)) {
        const int k = route_of_[v];
        if (k >= 0 && !seen_route[k]) seen_route[k] = 1, push(u, k);
      }
      for (int v : p_.neighbours(u))
        if (route_of_[v] >= 0) seen_route[route_of_[v]] = 0;
    };
    for (int u : pool) add(u);
    int count = 0;
    while (!heap.empty() && !stop(8)) {
      std::pop_heap(heap.begin(), heap.end());
      const HeapEntry e = heap.back();
      heap.pop_back();
      const int u = e.node, k = e.route;
      if (route_of_[u] >= 0 || e.version != version_[size_t(u) * m + k]) continue;  // taken or stale
      Insertion c = best_in_route(u, k);
      const double value = c.route < 0 ? -1 : p_.score(u) * factor_[u] / (resource(k, c.delta) + 1e-6);
      if (c.route < 0 || value < e.value - 1e-12) {  // changed since pushed: requeue
        ++version_[size_t(u) * m + k];
        if (c.route >= 0) {
          heap.push_back({value, u, k, version_[size_t(u) * m + k]});
          std::push_heap(heap.begin(), heap.end());
        }
        continue;
      }
      insert_at(u, k, c.pos);
      ++count;
      if (inserted) inserted->push_back(u);
      // A route without slack takes nothing more (a collinear cell at most): do not flood
      // the pool with u's neighbours then.
      if (slack(k) < 1e-3) continue;
      for (int v : p_.neighbours(u)) {
        if (!p_.is_customer(v) || route_of_[v] >= 0 || p_.score(v) <= 0) continue;
        if (stamp_[v] == stamp_id_) {
          push(v, k);  // u's new edges may be v's best place now
        } else {
          add(v);
        }
      }
    }
    return count;
  }

  // ---- local search ----

  // 2-opt within route k, first improvement, from every position (full) or from the
  // given nodes' positions.
  bool two_opt(int k) {
    bool any = false;
    auto& s = seq_[k];
    for (bool improved = true; improved && !stop(s.size());) {
      improved = false;
      for (size_t i = 0; i + 2 < s.size() && !improved; ++i) {
        const int a = s[i], b = s[i + 1];
        const double dab = p_.dist(a, b);
        auto try_j = [&](size_t j) {
          // reverse s[i+1 .. j], new edges (a, s[j]) and (b, s[j+1])
          const int c = s[j], d = s[j + 1];
          const double delta = p_.dist(a, c) + p_.dist(b, d) - dab - p_.dist(c, d);
          if (delta < -1e-7) {
            std::reverse(s.begin() + i + 1, s.begin() + j + 1);
            len_[k] += delta;
            index_range(k, int(i + 1), int(j));
            mark(a), mark(b), mark(c), mark(d);
            return true;
          }
          return false;
        };
        if (full_) {
          for (size_t j = i + 2; j + 1 < s.size(); ++j)
            if (try_j(j)) { improved = true; break; }
        } else {
          for (int c : p_.neighbours(a)) {
            if (route_of_[c] != k || !p_.is_customer(c)) continue;
            const size_t j = size_t(pos_of_[c]);
            if (j >= i + 2 && j + 1 < s.size() && try_j(j)) { improved = true; break; }
          }
        }
      }
      any |= improved;
    }
    return any;
  }

  // Sparse 2-opt from the edges next to the given nodes: for edge (a, b) and c near a in
  // the same route, the reversal that creates edge (a, c). Each improving move is applied
  // at once (first improvement); a node's edges are retried until none improves.
  bool two_opt_near(const std::vector<int>& nodes) {
    bool any = false;
    for (int t : nodes) {
      if (stop(16)) break;
      for (int guard = 0; guard < 8; ++guard) {
        const int k = route_of_[t];
        if (k < 0) break;
        bool improved = false;
        auto& s = seq_[k];
        const int n = int(s.size());
        for (int e = pos_of_[t] - 1; e <= pos_of_[t] && !improved; ++e) {
          if (e < 0 || e + 1 >= n) continue;
          for (int side = 0; side < 2 && !improved; ++side) {
            // side 0: the edge's first node a = s[e] gets the new neighbour; side 1: b = s[e+1].
            const int a = s[e], b = s[e + 1];
            const int anchor = side == 0 ? a : b;
            for (int c : p_.neighbours(anchor)) {
              if (route_of_[c] != k || !p_.is_customer(c)) continue;
              const int j = pos_of_[c];
              int lo, hi;  // reverse s[lo .. hi]
              double delta;
              if (side == 0 && j > e + 1 && j + 1 < n) {  // new edges (a, c), (b, s[j+1])
                delta = p_.dist(a, c) + p_.dist(b, s[j + 1]) - p_.dist(a, b) - p_.dist(c, s[j + 1]);
                lo = e + 1, hi = j;
              } else if (side == 1 && j < e && j >= 1) {  // new edges (s[j-1], a), (c, b)
                delta = p_.dist(s[j - 1], a) + p_.dist(c, b) - p_.dist(s[j - 1], c) - p_.dist(a, b);
                lo = j, hi = e;
              } else {
                continue;
              }
              if (delta < -1e-7) {
                std::reverse(s.begin() + lo, s.begin() + hi + 1);
                len_[k] += delta;
                index_range(k, lo, hi);
                mark(s[lo - 1]), mark(s[lo]), mark(s[hi]), mark(s[hi + 1]);
                improved = true;
                break;
              }
            }
          }
        }
        if (!improved) break;
        any = true;
      }
    }
    return any;
  }

  // Moves one customer to its cheapest position in any route when that shortens the
  // fleet's total length (or keeps it and balances nothing: strict decrease only).
  bool relocate(const std::vector<int>& nodes) {
    bool any = false;
    for (int u : nodes) {
      if (stop(size_t(p_.vehicle_count()))) break;
      if (!p_.is_customer(u) || route_of_[u] < 0) continue;
      const int k = route_of_[u], pos = pos_of_[u];
      const auto& s = seq_[k];
      const double gain = p_.dist(s[pos - 1], u) + p_.dist(u, s[pos + 1]) - p_.dist(s[pos - 1], s[pos + 1]);
      if (gain < 1e-7) continue;
      const size_t marked = dirty_.size();
      remove_node(u);
      Insertion best = best_insertion(u, true);
      if (best.route >= 0 && best.delta < gain - 1e-7) {
        insert_at(u, best.route, best.pos);
        any = true;
      } else {
        insert_at(u, k, pos);
        dirty_.resize(marked);  // put back where it was: nothing changed
      }
    }
    return any;
  }

  // Exchanges customers u and w of two routes in place when the total length falls and
  // both routes still fit.
  bool swap_between(const std::vector<int>& nodes) {
    bool any = false;
    auto place_delta = [&](int k, int pos, int old, int neu) {
      const auto& s = seq_[k];
      return p_.dist(s[pos - 1], neu) + p_.dist(neu, s[pos + 1]) - p_.dist(s[pos - 1], old) -
             p_.dist(old, s[pos + 1]);
    };
    auto try_pair = [&](int u, int w) {
      const int ku = route_of_[u], kw = route_of_[w];
      if (ku < 0 || kw < 0 || ku == kw || !p_.is_customer(w)) return false;
      const int pu = pos_of_[u], pw = pos_of_[w];
      const double du = place_delta(ku, pu, u, w), dw = place_delta(kw, pw, w, u);
      if (du + dw < -1e-7 && fits(ku, len_[ku] + du, cnt_[ku]) && fits(kw, len_[kw] + dw, cnt_[kw])) {
        seq_[ku][pu] = w;
        seq_[kw][pw] = u;
        len_[ku] += du;
        len_[kw] += dw;
        route_of_[w] = ku, pos_of_[w] = pu;
        route_of_[u] = kw, pos_of_[u] = pw;
        mark(u), mark(w);
        mark(seq_[ku][pu - 1]), mark(seq_[ku][pu + 1]), mark(seq_[kw][pw - 1]), mark(seq_[kw][pw + 1]);
        return true;
      }
      return false;
    };
    for (int u : nodes) {
      if (stop(near(u).empty() ? size_t(kNear) * p_.vehicle_count() : near(u).size())) break;
      if (!p_.is_customer(u) || route_of_[u] < 0) continue;
      const auto& nb = near(u);
      if (full_ && nb.empty()) {
        for (int k = 0; k < p_.vehicle_count(); ++k)
          for (size_t i = 1; i + 1 < seq_[k].size(); ++i)
            if (route_of_[u] >= 0 && try_pair(u, seq_[k][i])) any = true;
      } else {
        for (size_t t = 0; t < nb.size(); ++t)
          if (try_pair(u, nb[t])) any = true;
      }
    }
    return any;
  }

  // 2-opt* between two routes (sparse lists): for edge (a, b) of route k1 and a node c
  // near a in route k2 with edge (c, d), the routes swap the customers after a and after
  // c, each keeping its own end (its launch with --return, or a free end). Applied when
  // the fleet's length falls and both routes fit; untangles routes that cross.
  bool tail_exchange(const std::vector<int>& nodes) {
    bool any = false;
    for (int a : nodes) {
      if (stop(16)) break;
      const int k1 = route_of_[a];
      if (k1 < 0 || !p_.is_customer(a)) continue;
      for (int c : p_.neighbours(a)) {
        const int k2 = route_of_[c];
        if (k2 < 0 || k2 == k1 || !p_.is_customer(c)) continue;
        const auto& s1 = seq_[k1];
        const auto& s2 = seq_[k2];
        const int i = pos_of_[a], j = pos_of_[c];
        const int n1 = int(s1.size()), n2 = int(s2.size());
        const int e1 = s1[n1 - 1], e2 = s2[n2 - 1];
        // Tails: s1[i+1 .. n1-2] and s2[j+1 .. n2-2] (customers only).
        const int b = s1[i + 1], d = s2[j + 1];          // first of each tail, or the end
        const int x = n1 - 2 > i ? s1[n1 - 2] : a;       // last customer of route 1
        const int y = n2 - 2 > j ? s2[n2 - 2] : c;
        const bool t1 = n1 - 2 > i, t2 = n2 - 2 > j;      // non-empty tails
        if (!t1 && !t2) continue;
        const double old_edges = p_.dist(a, b) + p_.dist(c, d) + (t1 ? p_.dist(x, e1) : 0) + (t2 ? p_.dist(y, e2) : 0);
        const double new1 = t2 ? p_.dist(a, d) + p_.dist(y, e1) : p_.dist(a, e1);
        const double new2 = t1 ? p_.dist(c, b) + p_.dist(x, e2) : p_.dist(c, e2);
        const double old_close = (t1 ? 0 : p_.dist(a, e1)) + (t2 ? 0 : p_.dist(c, e2));
        const double delta = new1 + new2 - old_edges - old_close;
        if (delta > -1e-7) continue;
        // Exact lengths: the tails' inner lengths move with them.
        auto inner = [&](const std::vector<int>& sq, int from, int last) {
          double l = 0;
          for (int t = from; t < last; ++t) l += p_.dist(sq[t], sq[t + 1]);
          return l;
        };
        const double in1 = t1 ? inner(s1, i + 1, n1 - 2) : 0, in2 = t2 ? inner(s2, j + 1, n2 - 2) : 0;
        const double pre1 = len_[k1] - in1 - (t1 ? p_.dist(a, b) + p_.dist(x, e1) : p_.dist(a, e1));
        const double pre2 = len_[k2] - in2 - (t2 ? p_.dist(c, d) + p_.dist(y, e2) : p_.dist(c, e2));
        const double l1 = pre1 + new1 + in2, l2 = pre2 + new2 + in1;
        const int c1 = i + (n2 - 2 - j), c2 = j + (n1 - 2 - i);
        if (!fits(k1, l1, c1) || !fits(k2, l2, c2)) continue;
        std::vector<int> ns1(s1.begin(), s1.begin() + i + 1), ns2(s2.begin(), s2.begin() + j + 1);
        ns1.insert(ns1.end(), s2.begin() + j + 1, s2.end() - 1);
        ns2.insert(ns2.end(), s1.begin() + i + 1, s1.end() - 1);
        ns1.push_back(e1);
        ns2.push_back(e2);
        seq_[k1] = std::move(ns1);
        seq_[k2] = std::move(ns2);
        len_[k1] = l1, len_[k2] = l2;
        cnt_[k1] = c1, cnt_[k2] = c2;
        index_route(k1, i), index_route(k2, j);
        mark(a), mark(b), mark(c), mark(d);
        any = true;
        break;  // a's route changed: go on with the next node
      }
    }
    return any;
  }

  // An unvisited customer u replaces a visited v of lower score in v's route when the route
  // still fits: u goes into v's place or onto one of the three cheapest edges for u that do
  // not touch v (net of v's removal). Candidate edges and v's: every edge and every
  // visited node (complete lists) or those next to u's neighbours (sparse).
  bool replace(const std::vector<int>& unvisited) {
    bool any = false;
    const int m = p_.vehicle_count();
    struct Top3 {
      double c[3] = {kInf, kInf, kInf};
      int j[3] = {-1, -1, -1};
      void add(double cost, int pos) {
        if (pos == j[0] || pos == j[1] || pos == j[2]) return;
        int t = 3;
        while (t > 0 && cost < c[t - 1]) --t;
        if (t == 3) return;
        for (int q = 2; q > t; --q) c[q] = c[q - 1], j[q] = j[q - 1];
        c[t] = cost, j[t] = pos;
      }
    };
    std::vector<Top3> top(m);
    std::vector<int> vs;
    for (int u : unvisited) {
      if (stop(32)) break;
      if (route_of_[u] >= 0 || p_.score(u) <= 0) continue;
      const double su = p_.score(u);
      for (auto& t : top) t = Top3{};
      vs.clear();
      auto edge = [&](int k, int pos) {
        const auto& s = seq_[k];
        top[k].add(p_.dist(s[pos - 1], u) + p_.dist(u, s[pos]) - p_.dist(s[pos - 1], s[pos]), pos);
      };
      if (full_) {
        for (int k = 0; k < m; ++k)
          for (int pos = 1; pos < int(seq_[k].size()); ++pos) {
            edge(k, pos);
            if (pos + 1 < int(seq_[k].size())) vs.push_back(seq_[k][pos]);
          }
      } else {
        for (int v : p_.neighbours(u)) {
          const int k = route_of_[v];
          if (k < 0) continue;
          const int i = pos_of_[v];
          if (i > 0) edge(k, i);
          if (i + 1 < int(seq_[k].size())) edge(k, i + 1);
          if (p_.is_customer(v)) vs.push_back(v);
        }
      }
      double best_gain = 0, best_net = kInf;
      int best_v = -1, best_pos = -1;  // best_pos: insertion index after v's removal
      for (int v : vs) {
        const double gain = su - p_.score(v);
        if (gain <= kEps || gain < best_gain - kEps) continue;
        const int k = route_of_[v], i = pos_of_[v];
        const auto& s = seq_[k];
        const int a = s[i - 1], b = s[i + 1];
        const double g = p_.dist(a, v) + p_.dist(v, b) - p_.dist(a, b);
        double net = p_.dist(a, u) + p_.dist(u, b) - p_.dist(a, v) - p_.dist(v, b);
        int pos = i;
        for (int t = 0; t < 3; ++t) {
          const int jt = top[k].j[t];
          if (jt < 0 || jt == i || jt == i + 1) continue;
          if (top[k].c[t] - g < net) net = top[k].c[t] - g, pos = jt > i ? jt - 1 : jt;
          break;
        }
        if (!fits(k, len_[k] + net, cnt_[k])) continue;
        if (gain > best_gain + kEps || net < best_net) best_gain = gain, best_net = net, best_v = v, best_pos = pos;
      }
      if (best_v >= 0) {
        const int k = route_of_[best_v];
        remove_node(best_v);
        insert_at(u, k, best_pos);
        any = true;
      }
    }
    return any;
  }

  // Sparse mode: unvisited customers nearest to node a (ring search over a bucket grid),
  // for routes whose neighbourhood is used up but whose budget is not.
  void build_buckets() {
    bminx_ = 1e300, bminy_ = 1e300;
    double maxx = -1e300, maxy = -1e300;
    for (int u = 0; u < p_.node_count(); ++u) {
      if (p_.is_free_end(u)) continue;
      bminx_ = std::min(bminx_, p_.node(u).x), bminy_ = std::min(bminy_, p_.node(u).y);
      maxx = std::max(maxx, p_.node(u).x), maxy = std::max(maxy, p_.node(u).y);
    }
    bw_ = std::max(1, int((maxx - bminx_) / kBucket) + 1);
    bh_ = std::max(1, int((maxy - bminy_) / kBucket) + 1);
    buckets_.assign(size_t(bw_) * bh_, {});
    for (int u = 0; u < p_.customer_count(); ++u)
      if (p_.score(u) > 0) buckets_[bucket_of(p_.node(u).x, p_.node(u).y)].push_back(u);
  }
  size_t bucket_of(double x, double y) const {
    const int bx = std::min(bw_ - 1, std::max(0, int((x - bminx_) / kBucket)));
    const int by = std::min(bh_ - 1, std::max(0, int((y - bminy_) / kBucket)));
    return size_t(by) * bw_ + bx;
  }
  std::vector<int> far_candidates(int a, int k, int want) const {
    std::vector<int> out;
    const double x = p_.node(a).x, y = p_.node(a).y;
    const int cx = std::min(bw_ - 1, std::max(0, int((x - bminx_) / kBucket)));
    const int cy = std::min(bh_ - 1, std::max(0, int((y - bminy_) / kBucket)));
    const int rmax = std::max(bw_, bh_);
    for (int r = 0; r <= rmax && int(out.size()) < want; ++r)
      for (int by = cy - r; by <= cy + r; ++by) {
        if (by < 0 || by >= bh_) continue;
        const bool edge = by == cy - r || by == cy + r;
        for (int bx = cx - r; bx <= cx + r; bx += edge ? 1 : 2 * r) {
          if (bx >= 0 && bx < bw_)
            for (int u : buckets_[size_t(by) * bw_ + bx])
              if (route_of_[u] < 0 && reach_[size_t(u) * p_.vehicle_count() + k]) out.push_back(u);
          if (r == 0) break;
        }
      }
    return out;
  }
  // Inserts the best far candidate next to an anchor of route k (its last customer, or a
  // random one) and grows from there with repair(). Returns true if anything was added.
  bool extend(int k, std::vector<int>* inserted = nullptr) {
    const auto& s = seq_[k];
    if (!fits(k, len_[k], cnt_[k] + 1)) return false;
    std::vector<int> anchors{s[s.size() - 2]};
    if (s.size() > 3) anchors.push_back(s[1 + rng_.below(int(s.size()) - 2)]);
    double best_val = -1;
    int best_u = -1, best_pos = -1;
    for (int a : anchors) {
      for (int u : far_candidates(a, k, 6)) {
        const int i = pos_of_[a];
        for (int pos : {i, i + 1}) {
          if (pos < 1 || pos >= int(s.size())) continue;
          const double d = p_.dist(s[pos - 1], u) + p_.dist(u, s[pos]) - p_.dist(s[pos - 1], s[pos]);
          if (!fits(k, len_[k] + d, cnt_[k] + 1)) continue;
          const double v = p_.score(u) / (resource(k, d) + 1e-6);
          if (v > best_val) best_val = v, best_u = u, best_pos = pos;
        }
      }
    }
    if (best_u < 0) return false;
    insert_at(best_u, k, best_pos);
    if (inserted) inserted->push_back(best_u);
    std::vector<int> pool;
    for (int v : p_.neighbours(best_u))
      if (p_.is_customer(v) && route_of_[v] < 0) pool.push_back(v);
    repair(pool, 0.0, inserted);
    return true;
  }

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
  std::vector<int> unvisited_near(const std::vector<int>& around) {
    std::vector<int> out;
    if (full_) {
      for (int u = 0; u < p_.customer_count(); ++u)
        if (route_of_[u] < 0 && p_.score(u) > 0 && reach_any(u)) out.push_back(u);
      return out;
    }
    ++stamp_id_;
    for (int a : around)
      for (int v : p_.neighbours(a))
        if (p_.is_customer(v) && route_of_[v] < 0 && stamp_[v] != stamp_id_) {
          stamp_[v] = stamp_id_;
          out.push_back(v);
        }
    return out;
  }

  // Local search around `touched` nodes (all visited nodes when full). Sparse lists: the
  // first round works on `touched`, later rounds only on the nodes whose route edges the
  // previous moves changed (and the insertions), so a round costs what it changed.
  void local_search(std::vector<int> touched, const std::vector<int>& routes) {
    if (!full_) return local_search_sparse(std::move(touched));
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (int round = 0; round < 4 && !stop(); ++round) {
      bool changed = false;
      for (int k : routes) changed |= two_opt(k);
      std::vector<int> nodes = visited_nodes();
      changed |= relocate(nodes);
      if (p_.vehicle_count() > 1) changed |= swap_between(nodes);
      for (int k : routes) changed |= two_opt(k);
      std::vector<int> near = unvisited_near(nodes);
      changed |= repair(near, 0.0) > 0;
      sort_by_score(near);
      changed |= replace(near);
      if (!changed) break;
    }
  }

  void local_search_sparse(std::vector<int> active) {
    track_ = true;
    for (int round = 0; round < 6 && !active.empty() && !stop(); ++round) {
      std::sort(active.begin(), active.end());
      active.erase(std::unique(active.begin(), active.end()), active.end());
      dirty_.clear();
      bool changed = two_opt_near(active);
      changed |= relocate(active);
      if (p_.vehicle_count() > 1) changed |= swap_between(active);
      if (p_.vehicle_count() > 1) changed |= tail_exchange(active);
      if (changed) {
        std::vector<int> again = dirty_;
        two_opt_near(again);
      }
      std::vector<int> around = active;
      around.insert(around.end(), dirty_.begin(), dirty_.end());
      std::vector<int> near = unvisited_near(around);
      std::vector<int> ins;
      changed |= repair(near, 0.0, &ins) > 0;
      sort_by_score(near);
      changed |= replace(near);
      if (!changed) break;
      active = dirty_;
      active.insert(active.end(), ins.begin(), ins.end());
    }
    track_ = false;
    dirty_.clear();
  }

  void sort_by_score(std::vector<int>& v) const {
    std::sort(v.begin(), v.end(), [&](int a, int b) {
      return p_.score(a) != p_.score(b) ? p_.score(a) > p_.score(b) : a < b;
    });
  }

  // ---- destroy operators; return the removed nodes ----
  std::vector<int> destroy(int op, int q) {
    std::vector<int> removed;
    std::vector<int> vis = visited_nodes();
    if (vis.empty()) return removed;
    q = std::min<int>(q, int(vis.size()));
    switch (op) {
      case 0: {  // random
        for (int i = 0; i < q; ++i) {
          const int j = i + rng_.below(int(vis.size()) - i);
          std::swap(vis[i], vis[j]);
          removed.push_back(vis[i]);
        }
        break;
      }
      case 1: {  // a segment of one route
        const int u = vis[rng_.below(int(vis.size()))];
        const int k = route_of_[u];
        int pos = pos_of_[u];
        const int n = int(seq_[k].size()) - 2;
        const int len = std::min(q, n);
        pos = std::max(1, std::min(pos, n - len + 1));
        for (int i = 0; i < len; ++i) removed.push_back(seq_[k][pos + i]);
        break;
      }
      case 2: {  // related: the visited nodes nearest a random seed node
        const int seed = vis[rng_.below(int(vis.size()))];
        if (full_) {
          std::vector<std::pair<double, int>> d;
          for (int v : vis) d.push_back({p_.dist(seed, v), v});
          std::partial_sort(d.begin(), d.begin() + q, d.end());
          for (int i = 0; i < q; ++i) removed.push_back(d[i].second);
        } else {
          ++stamp_id_;
          std::vector<int> frontier{seed};
          stamp_[seed] = stamp_id_;
          for (size_t h = 0; h < frontier.size() && int(removed.size()) < q; ++h) {
            const int a = frontier[h];
            if (p_.is_customer(a) && route_of_[a] >= 0) removed.push_back(a);
            for (int v : p_.neighbours(a))
              if (stamp_[v] != stamp_id_) {
                stamp_[v] = stamp_id_;
                frontier.push_back(v);
              }
            if (frontier.size() > 20000) break;
          }
        }
        break;
      }
      case 3: {  // worst score per length saved, randomised
        std::vector<std::pair<double, int>> w;
        for (int v : vis) {
          const int k = route_of_[v], pos = pos_of_[v];
          const auto& s = seq_[k];
          const double gain = p_.dist(s[pos - 1], v) + p_.dist(v, s[pos + 1]) - p_.dist(s[pos - 1], s[pos + 1]);
          w.push_back({p_.score(v) / (gain + 1e-6) * (0.5 + rng_.uniform()), v});
        }
        std::partial_sort(w.begin(), w.begin() + q, w.end());
        for (int i = 0; i < q; ++i) removed.push_back(w[i].second);
        break;
      }
      default: {  // a whole route
        const int k = route_of_[vis[rng_.below(int(vis.size()))]];
        for (size_t i = 1; i + 1 < seq_[k].size(); ++i) removed.push_back(seq_[k][i]);
        break;
      }
    }
    for (int v : removed) remove_node(v);
    return removed;
  }

  // ---- segment re-walk (sparse lists: grids) ----
  // Cuts the customers between positions i and j of one route (nodes a = s[i], b = s[j])
  // and re-plans that stretch as a path from a to b through unvisited customers with a
  // beam search over the neighbour lists, within the stretch's old length plus the route's
  // slack. States are ranked by score - rate x (length + distance to b), with `rate` the
  // solution's score per unit of length, times a little noise; the richest complete path
  // (then the shortest) replaces the stretch. On a grid this re-routes a piece of a walk
  // cell by cell, which insertions one at a time rarely find. Returns the inserted nodes.
  std::vector<int> rewalk(int q, std::vector<int>* removed_out) {
    std::vector<int> out;
    const std::vector<int> vis = visited_nodes();
    if (vis.empty()) return out;
    const int u0 = vis[rng_.below(int(vis.size()))];
    const int k = route_of_[u0];
    const int n = int(seq_[k].size());
    const int len = std::max(1, std::min(q, n - 2));
    const int i = std::max(0, std::min(pos_of_[u0] - 1, n - 2 - len));
    const int j = i + len + 1;
    const int a = seq_[k][i], b = seq_[k][j];
    for (int t = j - 1; t > i; --t) {
      const int v = seq_[k][t];
      removed_out->push_back(v);
      remove_node(v);
    }
    // The route now flies a -> b directly; a new stretch of length L with c customers
    // makes it base_len + L long with base_cnt + c visits, which must fit.
    const double base_len = len_[k] - p_.dist(a, b);
    const int base_cnt = cnt_[k];
    const double budget = p_.dist(a, b) + std::max(0.0, slack(k));  // a bound for pruning
    const double rate = score_ > 0 ? std::max(0.1, total_score_rate()) : 1.0;
    struct State {
      std::vector<int> path;
      double len = 0, score = 0, key = 0;
    };
    std::vector<State> beam(1);
    State best;
    bool have_best = false;
    if (p_.dist(a, b) <= budget) have_best = true, best.len = p_.dist(a, b);
    const int max_depth = 2 * len + 6;
    constexpr size_t kWidth = 10;
    std::vector<State> next;
    for (int depth = 0; depth < max_depth && !beam.empty(); ++depth) {
      if (stop(beam.size() * 16)) break;
      next.clear();
      for (const State& st : beam) {
        const int last = st.path.empty() ? a : st.path.back();
        for (int v : p_.neighbours(last)) {
          if (!p_.is_customer(v) || route_of_[v] >= 0 || p_.score(v) <= 0) continue;
          if (std::find(st.path.begin(), st.path.end(), v) != st.path.end()) continue;
          const double nl = st.len + p_.dist(last, v);
          const double to_b = p_.dist(v, b);
          if (nl + to_b > budget || !fits(k, base_len + nl + to_b, base_cnt + int(st.path.size()) + 1)) continue;
          State ns;
          ns.path = st.path;
          ns.path.push_back(v);
          ns.len = nl;
          ns.score = st.score + p_.score(v);
          ns.key = (ns.score - rate * (nl + to_b)) * (1.0 + 0.05 * (2 * rng_.uniform() - 1));
          next.push_back(std::move(ns));
        }
      }
      if (next.empty()) break;
      const size_t keep = std::min(kWidth, next.size());
      std::partial_sort(next.begin(), next.begin() + keep, next.end(),
                        [](const State& x, const State& y) { return x.key > y.key; });
      next.resize(keep);
      // The same last node reached twice: keep the better-ranked state only.
      beam.clear();
      for (auto& st : next) {
        bool dup = false;
        for (const auto& o : beam) dup |= o.path.back() == st.path.back();
        if (dup) continue;
        const double total = st.len + p_.dist(st.path.back(), b);
        if (!have_best || st.score > best.score + 1e-9 || (st.score > best.score - 1e-9 && total < best.len - 1e-9)) {
          best = st;
          best.len = total;
          have_best = true;
        }
        beam.push_back(std::move(st));
      }
    }
    if (!have_best) {  // cannot happen (the direct edge a-b was part of the old stretch)
      for (auto it = removed_out->rbegin(); it != removed_out->rend(); ++it) insert_at(*it, k, pos_of_[b]);
      removed_out->clear();
      return out;
    }
    for (int v : best.path) {
      insert_at(v, k, pos_of_[b]);
      out.push_back(v);
    }
    return out;
  }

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

  const std::vector<int>& route_seq(int k) const { return seq_[k]; }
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

bool better(double s1, double l1, double s2, double l2) {
  return s1 > s2 + 1e-9 || (s1 > s2 - 1e-9 && l1 < l2 - 1e-7);
}

}  // namespace

OrienteeringSolution solve_orienteering(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                        const OrienteeringOptions& options, OrienteeringStats* stats) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  OrienteeringSolution init = initial;
  init.routes.resize(p.vehicle_count());
  init.score = orienteering_score(p, init);
  const bool init_ok = orienteering_feasible(p, init);
  if (!init_ok) init = OrienteeringSolution{std::vector<std::vector<int>>(p.vehicle_count()), 0};

  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  long it = 0, since_best = 0;
  auto last_report = t0;
  const bool timed = options.time_limit_s > 0;
  // Polled from inside every phase (see Search::stop): the limit, Ctrl-C, the callback.
  auto should_stop = [&] {
    if (cancel_requested()) return true;
    double frac = options.max_iterations > 0 ? double(it) / double(options.max_iterations) : 0.0;
    if (timed) {
      const double e = elapsed();
      if (e >= options.time_limit_s) return true;
      frac = std::max(frac, e / options.time_limit_s);
    }
    if (options.keep_going && Clock::now() - last_report > std::chrono::milliseconds(50)) {
      last_report = Clock::now();
      if (!options.keep_going(frac)) return true;
    }
    return false;
  };

  Search s(p, options.seed);
  s.set_stop(should_stop);
  s.load(init);
  std::vector<int> all_routes(p.vehicle_count());
  for (int k = 0; k < p.vehicle_count(); ++k) all_routes[k] = k;
  {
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
    if (options.max_iterations > 0) frac = double(it) / double(options.max_iterations);
    if (timed) {
      const double e = elapsed();
      if (e >= options.time_limit_s) break;
      frac = std::max(frac, e / options.time_limit_s);
    }
    if (options.keep_going && Clock::now() - last_report > std::chrono::milliseconds(50)) {
      last_report = Clock::now();
      if (!options.keep_going(frac)) break;
    }
    const int visited = s.visited_count();
    if (visited == 0 && it > 0) {
      // Nothing fits at all; keep trying insertions only.
      std::vector<int> pool = s.unvisited_near(std::vector<int>{});
      if (s.repair(pool, 0.0) == 0 && s.full()) break;
    }
    const int qmax = std::max(2, std::min(40, int(0.25 * visited) + 1));
    const int q = 1 + s.rng().below(qmax);
    // Grids (sparse lists) re-walk a stretch of a route (Search::rewalk) in half of the
    // iterations (1/3 and 1/2 measured alike, 1/2 slightly ahead on bench best); otherwise
    // destroy q customers and repair greedily.
    const bool rewalk = !s.full() && s.rng().below(2) == 0;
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
    // Noise level drawn per iteration: mostly near-greedy, sometimes nearly random order
    // (needed when the optimum packs customers in an order no ratio rule prefers).
    const double noises[3] = {0.1, 0.3, 0.9};
    s.repair(pool, noises[s.rng().below(3)], &ins);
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

    const double sc = s.score(), ln = s.total_length();
    if (better(sc, ln, best.score, best_len)) {
      best = s.snapshot();
      best_len = ln;
      since_best = 0;
    } else {
      ++since_best;
    }
    // Simulated annealing on the score; ties broken by length.
    // Temperature: a fraction of the average customer score (tuned on Chao sets 4-7 and
    // on random grids), falling linearly to zero.
    const double avg = best.score / std::max(1, visited);
    const double temp = std::max(1e-9, (s.full() ? 2.0 : 0.5) * avg * (1.0 - frac));
    bool accept = better(sc, ln, cur_score, cur_len) || (sc >= cur_score - 1e-9 && s.rng().uniform() < 0.1);
    if (!accept && sc < cur_score) accept = s.rng().uniform() < std::exp((sc - cur_score) / temp);
    if (since_best > 2000 + 20 * visited) {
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
    stats->seconds = elapsed();
    stats->initial_score = init.score;
  }
  return out;
}

}  // namespace heatcover::plan
