// A planner from outside the library, as a new planner would be added: its own source file
// and one registration line. Test-only: the product never sees it.
#include "plan/PlannerRegistry.hpp"

namespace heatcover::plan::test {
namespace {

// Greedy's routes under another name: enough to tell that make_planner() reached it.
class ToyPlanner : public Planner {
 public:
  std::string name() const override { return "toy"; }
  Plan plan(const HeatGraph& g, const Fleet& f, const PlannerOptions& o, const ProgressFn& p) const override {
    Plan out = make_planner("greedy")->plan(g, f, o, p);
    out.algorithm = name();
    return out;
  }
};

// The registration line.
[[maybe_unused]] const bool registered = (register_planner({"toy", "test-only greedy under another name", [] { return std::make_unique<ToyPlanner>(); }, {PlannerCapability::Anytime}, "", nullptr}), true);

}  // namespace
}  // namespace heatcover::plan::test
