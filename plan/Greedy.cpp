// Naive Greedy and Heuristic Greedy: one-neighbour look-ahead policies.
#include <limits>

#include "plan/HeuristicGreedy.hpp"
#include "plan/NaiveGreedy.hpp"

namespace heatcover::plan {
namespace {

class GreedyPolicy : public StepPolicy {
 public:
  GreedyPolicy(const HeatGraph& g, const CoveredSet& covered, bool penalise_covered)
      : g_(g), covered_(covered), penalise_(penalise_covered) {}

  std::optional<Cell> next(int, const RouteBuilder& b) override {
    const Cell here = b.position();
    std::optional<Cell> best;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k) {
      const Cell c{here.row + kNeighbourDr[k], here.col + kNeighbourDc[k]};
      if (!g_.usable(c)) continue;
      const bool cov = covered_.covered(c);
      if (cov && !penalise_) continue;
      const double score = g_.reward(c) - (cov ? kCoveredPenalty : 0.0);
      if (score > best_score && b.can_move_to(c)) {
        best_score = score;
        best = c;
      }
    }
    return best;
  }

 private:
  const HeatGraph& g_;
  const CoveredSet& covered_;
  bool penalise_;
};

}  // namespace

std::unique_ptr<StepPolicy> NaiveGreedy::make_policy(const HeatGraph& graph, const Fleet&,
                                                     const PlannerOptions&,
                                                     const CoveredSet& covered) const {
  return std::make_unique<GreedyPolicy>(graph, covered, false);
}

std::unique_ptr<StepPolicy> HeuristicGreedy::make_policy(const HeatGraph& graph, const Fleet&,
                                                         const PlannerOptions&,
                                                         const CoveredSet& covered) const {
  return std::make_unique<GreedyPolicy>(graph, covered, true);
}

}  // namespace heatcover::plan
