// Destroy phase of the orienteering search: the removal operators and the segment
// re-walk (a beam search that re-plans a stretch of a route on grids).
#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

std::vector<int> Search::destroy(int op, int q) {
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

std::vector<int> Search::rewalk(int q, std::vector<int>* removed_out) {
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

}  // namespace heatcover::plan::orienteering
