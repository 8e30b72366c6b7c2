// Local-search phase of the orienteering search: 2-opt within routes, relocation and
// swaps between routes, tail exchanges (2-opt*), replacement of a visited customer by an
// unvisited one, and the rounds that apply them around what changed.
#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

bool Search::two_opt(int k) {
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

bool Search::two_opt_near(const std::vector<int>& nodes) {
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

bool Search::relocate(const std::vector<int>& nodes) {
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

bool Search::swap_between(const std::vector<int>& nodes) {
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

bool Search::tail_exchange(const std::vector<int>& nodes) {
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
      // An empty tail's edge (a, b) is (a, e1) itself (b is the end), so old_edges holds
      // each route's closing edge exactly once.
      const double old_edges = p_.dist(a, b) + p_.dist(c, d) + (t1 ? p_.dist(x, e1) : 0) + (t2 ? p_.dist(y, e2) : 0);
      const double new1 = t2 ? p_.dist(a, d) + p_.dist(y, e1) : p_.dist(a, e1);
      const double new2 = t1 ? p_.dist(c, b) + p_.dist(x, e2) : p_.dist(c, e2);
      const double delta = new1 + new2 - old_edges;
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

bool Search::replace(const std::vector<int>& unvisited) {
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

void Search::local_search(std::vector<int> touched, const std::vector<int>& routes) {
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

void Search::local_search_sparse(std::vector<int> active) {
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

}  // namespace heatcover::plan::orienteering
