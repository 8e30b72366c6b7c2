#pragma once
// Routes are sequences of waypoints at cell centres. This is what every planner returns
// and what routes.geojson serialises (see docs/routes-geojson.md).
#include <memory>
#include <string>
#include <vector>

#include "plan/Fleet.hpp"
#include "plan/HeatGraph.hpp"

namespace heatcover::plan {

class GridTransit;
class HomeField;

enum class WaypointKind {
  Launch,   // the start cell, counts as covered (reward gained once, by the first UAV there)
  Cover,    // newly covered: the UAV hovers, reward gained
  Transit   // flown over or revisited: no reward, no hover
};
const char* waypoint_kind_name(WaypointKind k);

struct Waypoint {
  Cell cell;
  WaypointKind kind = WaypointKind::Cover;
  double reward = 0;  // reward gained at this waypoint (0 for transit)
};

struct Route {
  std::vector<Waypoint> waypoints;  // waypoints[0] is at the UAV's start cell
};

struct Plan {
  std::string algorithm;
  std::vector<Route> routes;  // one per UAV, same order as Fleet::uavs
};

// Length of a route in cell units: sum of straight segments between consecutive waypoints.
double route_length_cells(const Route& r);
// Cells that count as covered on this route (Launch and Cover waypoints).
int route_covered_cells(const Route& r);
// Sum of waypoint rewards.
double route_reward(const Route& r);

// Cells searched before this plan (HeatGraph::precovered) earn nothing: their Launch and
// Cover waypoints become Transit with reward 0 (planners that build routes without
// RouteBuilder may cover them). Returns the number of waypoints changed.
int precovered_as_transit(const HeatGraph& g, Plan& plan);

// The shared CLOSE set (paper): cells already covered by any UAV of the fleet.
class CoveredSet {
 public:
  // Starts with the cells searched before this plan (HeatGraph::set_precovered).
  explicit CoveredSet(const HeatGraph& g)
      : cols_(g.cols()),
        covered_(g.precovered_mask().empty() ? std::vector<uint8_t>(size_t(g.rows()) * g.cols(), 0)
                                              : g.precovered_mask()) {}
  bool covered(Cell c) const { return covered_[size_t(c.row) * cols_ + c.col] != 0; }
  void cover(Cell c) { covered_[size_t(c.row) * cols_ + c.col] = 1; }
  size_t count() const;
  // Row-major flags (1 = covered), for tight loops over many cells.
  const uint8_t* data() const { return covered_.data(); }

 private:
  int cols_;
  std::vector<uint8_t> covered_;
};

// Grows one UAV's route, keeping its length, covered count and the shared CLOSE set in
// step. Planners use it so cost, reward and the budget are computed the same everywhere.
class RouteBuilder {
 public:
  RouteBuilder(const HeatGraph& g, const Uav& uav, CoveredSet& covered);

  const Route& route() const { return route_; }
  Route take() { return std::move(route_); }
  Cell position() const { return route_.waypoints.back().cell; }
  double length_cells() const { return length_; }
  int covered_cells() const { return covered_count_; }
  double reward() const { return reward_; }

  // Would flying straight to c (and covering it if uncovered) keep the route within its
  // budget, including the way back to the start when the UAV must return?
  bool can_move_to(Cell c) const;
  // Appends c: Cover (with its reward) if uncovered, Transit otherwise. Requires can_move_to.
  void move_to(Cell c);
  // For --return: appends the leg home if the route is not already there (straight, or
  // around no-fly cells through transit waypoints).
  void close_loop();
  // Length of the way home from c: straight when clear, else the exact grid distance
  // (plan/Transit.hpp), which the flown detour never exceeds.
  double way_home(Cell c) const;

 private:
  const HeatGraph& g_;
  const Uav& uav_;
  CoveredSet& covered_;
  Route route_;
  double length_ = 0;
  int covered_count_ = 0;
  double reward_ = 0;
  // Only with --return on a graph with no-fly cells.
  std::shared_ptr<const HomeField> home_;
  std::shared_ptr<const GridTransit> transit_;
};

}  // namespace heatcover::plan
