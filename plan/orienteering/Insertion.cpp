// Insertion phase of the orienteering search: best insertion positions, greedy repair
// by score per resource (complete and sparse neighbour lists), and route extension.
#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

Insertion Search::best_in_route(int u, int k, bool near_only) const {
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

Insertion Search::best_insertion(int u, bool near_only) const {
  Insertion best;
  for (int k = 0; k < p_.vehicle_count(); ++k) {
    Insertion c = best_in_route(u, k, near_only);
    if (c.delta < best.delta - kEps) best = c;
  }
  return best;
}

int Search::repair(std::vector<int> pool, double noise, std::vector<int>* inserted) {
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

int Search::repair_sparse(std::vector<int> pool, double noise, std::vector<int>* inserted) {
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

std::vector<int> Search::far_candidates(int a, int k, int want) const {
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

bool Search::extend(int k, std::vector<int>* inserted) {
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

std::vector<int> Search::unvisited_near(const std::vector<int>& around) {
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

}  // namespace heatcover::plan::orienteering
