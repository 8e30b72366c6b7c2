// The search state: construction, loading a solution, the spatial buckets (Search.hpp).
#include "plan/orienteering/Search.hpp"

namespace heatcover::plan::orienteering {

Search::Search(const OrienteeringProblem& p, uint64_t seed) : p_(p), rng_{seed} {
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
      double lb = p.straight_dist(p.start_node(k), u) + p.straight_dist(u, p.end_node(k));
      // Complete lists (a distance matrix): the exact single-visit length when shorter,
      // i.e. for distances below the straight line (Chao's truncated ones; bench top).
      if (full_) lb = std::min(lb, p.dist(p.start_node(k), u) + p.dist(u, p.end_node(k)));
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

void Search::load(const OrienteeringSolution& s) {
  // Unindex every route first: a customer may move from a later route to an earlier one.
  for (int k = 0; k < p_.vehicle_count(); ++k)
    for (size_t i = 1; i + 1 < seq_[k].size(); ++i) route_of_[seq_[k][i]] = -1, pos_of_[seq_[k][i]] = -1;
  for (int k = 0; k < p_.vehicle_count(); ++k) {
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

void Search::build_buckets() {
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

}  // namespace heatcover::plan::orienteering
