#pragma once
// The fleet driver shared by the paper's planners: each planner is a step policy (given a
// UAV's route so far, where does it fly next?) and this driver grows every UAV's route
// through one RouteBuilder, so the budget, rewards and the shared CLOSE set are handled in
// one place. Order (PlannerOptions::order): round-robin, one step per UAV in turn, or
// sequential, each UAV's whole route before the next UAV starts.
#include <memory>
#include <optional>

#include "plan/Planner.hpp"

namespace heatcover::plan {

class StepPolicy {
 public:
  virtual ~StepPolicy() = default;
  // The next cell for UAV `uav`, or nullopt when it stops. A returned cell must satisfy
  // builder.can_move_to (the driver checks and treats a violation as a bug).
  virtual std::optional<Cell> next(int uav, const RouteBuilder& builder) = 0;
  // Told after every move (newly_covered: the cell entered the shared CLOSE set), so a
  // policy can keep incremental structures in step with the fleet.
  virtual void on_move(int /*uav*/, Cell /*cell*/, bool /*newly_covered*/) {}
};

class StepPlanner : public Planner {
 public:
  Plan plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
            const ProgressFn& progress) const override;

 protected:
  // Called once per plan, after every UAV's launch cell has been covered.
  virtual std::unique_ptr<StepPolicy> make_policy(const HeatGraph& graph, const Fleet& fleet,
                                                  const PlannerOptions& options,
                                                  const CoveredSet& covered) const = 0;
};

}  // namespace heatcover::plan
