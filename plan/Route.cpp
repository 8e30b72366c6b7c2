#include "plan/Route.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "plan/Transit.hpp"

namespace heatcover::plan {

const char* waypoint_kind_name(WaypointKind k) {
  switch (k) {
    case WaypointKind::Launch: return "launch";
    case WaypointKind::Cover: return "cover";
    case WaypointKind::Transit: return "transit";
  }
  return "transit";
}

double route_length_cells(const Route& r) {
  double len = 0;
  for (size_t i = 1; i < r.waypoints.size(); ++i)
    len += step_length(r.waypoints[i - 1].cell, r.waypoints[i].cell);
  return len;
}

int route_covered_cells(const Route& r) {
  return int(std::count_if(r.waypoints.begin(), r.waypoints.end(), [](const Waypoint& w) {
    return w.kind != WaypointKind::Transit;
  }));
}

double route_reward(const Route& r) {
  double s = 0;
  for (const auto& w : r.waypoints) s += w.reward;
  return s;
}

int precovered_as_transit(const HeatGraph& g, Plan& plan) {
  int changed = 0;
  for (auto& r : plan.routes)
    for (auto& w : r.waypoints)
      if (w.kind != WaypointKind::Transit && g.precovered(w.cell)) {
        w.kind = WaypointKind::Transit;
        w.reward = 0;
        ++changed;
      }
  return changed;
}

size_t CoveredSet::count() const {
  return size_t(std::count(covered_.begin(), covered_.end(), uint8_t(1)));
}

RouteBuilder::RouteBuilder(const HeatGraph& g, const Uav& uav, CoveredSet& covered)
    : g_(g), uav_(uav), covered_(covered) {
  if (!g.inside(uav.start) || !g.in_graph(uav.start))
    fail(ExitCode::Infeasible, "", "start cell is outside the graph");
  Waypoint w{uav.start, WaypointKind::Launch, 0};
  if (covered_.covered(uav.start)) {
    // Another UAV already launched here: this one gains nothing at its start.
    w.kind = WaypointKind::Transit;
  } else {
    covered_.cover(uav.start);
    w.reward = g.reward(uav.start);
    covered_count_ = 1;
  }
  reward_ = w.reward;
  route_.waypoints.push_back(w);
  if (uav.return_to_start && g.has_blocked()) {
    home_ = std::make_shared<HomeField>(g, uav.end_cell());
    transit_ = std::make_shared<GridTransit>(g);
  }
}

double RouteBuilder::way_home(Cell c) const {
  if (!home_ || g_.segment_clear(c, uav_.end_cell())) return step_length(c, uav_.end_cell());
  return home_->distance(c);
}

bool RouteBuilder::can_move_to(Cell c) const {
  if (!g_.usable(c)) return false;
  if (!g_.segment_clear(position(), c)) return false;
  const double len = length_ + step_length(position(), c);
  const int cov = covered_count_ + (covered_.covered(c) ? 0 : 1);
  const double back = uav_.return_to_start ? way_home(c) : 0.0;
  return uav_.budget.fits(len + back, cov);
}

void RouteBuilder::move_to(Cell c) {
  Waypoint w{c, WaypointKind::Transit, 0};
  length_ += step_length(position(), c);
  if (!covered_.covered(c)) {
    covered_.cover(c);
    w.kind = WaypointKind::Cover;
    w.reward = g_.reward(c);
    ++covered_count_;
    reward_ += w.reward;
  }
  route_.waypoints.push_back(w);
}

void RouteBuilder::close_loop() {
  const Cell home = uav_.end_cell();
  if (position() == home) return;
  if (transit_ && !g_.segment_clear(position(), home)) {
    const std::vector<Cell> p = transit_->path(position(), home);
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      length_ += step_length(position(), p[i]);
      route_.waypoints.push_back({p[i], WaypointKind::Transit, 0});
    }
  }
  length_ += step_length(position(), home);
  route_.waypoints.push_back({home, WaypointKind::Transit, 0});
}

}  // namespace heatcover::plan
