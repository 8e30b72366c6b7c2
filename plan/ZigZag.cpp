#include "plan/ZigZag.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace heatcover::plan {
namespace {

long serpentine_key(const HeatGraph& g, Cell c) {
  const long col = (c.row % 2 == 0) ? c.col : g.cols() - 1 - c.col;
  return long(c.row) * g.cols() + col;
}

class ZigZagPolicy : public StepPolicy {
 public:
  ZigZagPolicy(const HeatGraph& g, const Fleet& fleet) : g_(g) {
    for (int r = 0; r < g.rows(); ++r)
      for (int k = 0; k < g.cols(); ++k) {
        const Cell c{r, r % 2 == 0 ? k : g.cols() - 1 - k};
        if (g.usable(c)) order_.push_back(g.index(c));
      }
    const int n = int(fleet.uavs.size());
    std::vector<int> rank(n);
    std::iota(rank.begin(), rank.end(), 0);
    std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) {
      return serpentine_key(g, fleet.uavs[a].start) < serpentine_key(g, fleet.uavs[b].start);
    });
    state_.resize(n);
    const long m = long(order_.size());
    for (int k = 0; k < n; ++k) {
      State& s = state_[rank[k]];
      s.lo = long(k) * m / n;
      s.hi = long(k + 1) * m / n;
      if (s.lo >= s.hi) {
        s.done = true;
        continue;
      }
      const Cell start = fleet.uavs[rank[k]].start;
      long best = s.lo;
      long best_d2 = -1;
      for (long i = s.lo; i < s.hi; ++i) {
        const Cell c = g.cell(order_[i]);
        const long dr = c.row - start.row, dc = c.col - start.col;
        const long d2 = dr * dr + dc * dc;
        if (best_d2 < 0 || d2 < best_d2) {
          best_d2 = d2;
          best = i;
          if (d2 == 0) break;
        }
      }
      s.entry = best;
      s.dir = (s.hi - 1 - best) >= (best - s.lo) ? +1 : -1;
      s.pos = best;  // the entry is the first target
      s.phase = 0;
    }
  }

  std::optional<Cell> next(int uav, const RouteBuilder& b) override {
    State& s = state_[uav];
    while (!s.done) {
      const Cell target = g_.cell(order_[s.pos]);
      const Cell here = b.position();
      if (target == here) {
        advance(s);
        continue;
      }
      const int dr = target.row - here.row, dc = target.col - here.col;
      Cell step = target;
      if (std::abs(dr) > 1 || std::abs(dc) > 1) {
        const Cell toward{here.row + (dr > 0) - (dr < 0), here.col + (dc > 0) - (dc < 0)};
        if (g_.usable(toward) && g_.segment_clear(here, toward)) step = toward;
      }
      if (b.can_move_to(step)) return step;
      if (g_.usable(step) && g_.segment_clear(here, step)) {
        s.done = true;  // reachable but over budget: the sweep ends here
        return std::nullopt;
      }
      advance(s);  // the target cannot be reached in a straight line: skip it
    }
    return std::nullopt;
  }

 private:
  struct State {
    long lo = 0, hi = 0, entry = 0, pos = 0;
    int dir = 1, phase = 0;
    bool done = false;
  };

  void advance(State& s) {
    long nxt = s.pos + s.dir;
    if (nxt >= s.lo && nxt < s.hi) {
      s.pos = nxt;
      return;
    }
    if (s.phase == 1) {
      s.done = true;
      return;
    }
    // Phase 2: the rest of the band, [a, b] on the other side of the entry, swept from
    // whichever end is nearer to where phase 1 ended.
    s.phase = 1;
    long a, b;
    if (s.dir > 0) {
      a = s.lo;
      b = s.entry - 1;
    } else {
      a = s.entry + 1;
      b = s.hi - 1;
    }
    if (a > b) {
      s.done = true;
      return;
    }
    const Cell here = g_.cell(order_[s.pos]);
    const Cell ca = g_.cell(order_[a]), cb = g_.cell(order_[b]);
    if (step_length(here, ca) < step_length(here, cb)) {
      s.pos = a;
      s.dir = +1;
    } else {
      s.pos = b;
      s.dir = -1;
    }
    // The sweep of phase 2 stays inside [a, b].
    if (s.dir > 0)
      s.hi = b + 1;
    else
      s.lo = a;
  }

  const HeatGraph& g_;
  std::vector<int> order_;
  std::vector<State> state_;
};

}  // namespace

std::unique_ptr<StepPolicy> ZigZag::make_policy(const HeatGraph& graph, const Fleet& fleet,
                                                const PlannerOptions&, const CoveredSet&) const {
  return std::make_unique<ZigZagPolicy>(graph, fleet);
}

}  // namespace heatcover::plan
