#include "pipeline/MissionRecording.hpp"

#include <cpl_json.h>

#include <cmath>

#include "pipeline/Cli.hpp"

namespace heatcover::pipeline {

std::string plan_options_json(const PlanOptions& o, const std::string& extra_members) {
  CPLJSONObject j;
  j.Add("algorithm", o.algorithm);
  j.Add("uavs", o.uavs);
  CPLJSONArray budgets;
  for (const auto& b : o.endurance) {
    CPLJSONObject e;
    e.Add(b.kind == Budget::Kind::Length ? "length_m" : "duration_s", b.value);
    budgets.Add(e);
  }
  j.Add("endurance", budgets);
  CPLJSONArray launches;
  for (const auto& l : o.launch_lonlat) {
    CPLJSONArray p;
    p.Add(l.first);
    p.Add(l.second);
    launches.Add(p);
  }
  j.Add("launch_lonlat", launches);
  CPLJSONArray starts;
  for (const auto& s : o.start_cells) {
    CPLJSONArray p;
    p.Add(s.first);
    p.Add(s.second);
    starts.Add(p);
  }
  j.Add("start_cells", starts);
  j.Add("seed", static_cast<GInt64>(o.seed));
  j.Add("altitude_m", o.altitude_m);
  j.Add("speed_mps", o.speed_mps);
  j.Add("hover_s", o.hover_s);
  j.Add("return_to_launch", o.return_to_launch);
  j.Add("reserve", format_reserve(o.reserve));
  j.Add("max_range_m", o.max_range_m);
  j.Add("altitude_step_m", o.altitude_step_m);
  j.Add("stagger_s", o.stagger_s);
  j.Add("min_separation_m", o.min_separation_m);
  if (o.wind.speed_mps > 0) {  // --wind only: records without it stay as they were
    CPLJSONObject w;
    w.Add("speed_mps", o.wind.speed_mps);
    if (o.wind.worst_case) w.Add("worst_case", true);
    else w.Add("from_deg", o.wind.from_deg);
    j.Add("wind", w);
  }
  CPLJSONObject v;
  v.Add("name", o.vehicle.name);
  const auto num = [&](const char* key, double x) {
    if (std::isfinite(x)) v.Add(key, x); else v.AddNull(key);  // null = instant (the paper's model)
  };
  num("accel_mps2", o.vehicle.accel_mps2);
  num("decel_mps2", o.vehicle.decel_mps2);
  num("climb_mps", o.vehicle.climb_mps);
  num("descent_mps", o.vehicle.descent_mps);
  num("takeoff_s", o.vehicle.takeoff_s);
  num("landing_s", o.vehicle.landing_s);
  num("turn_speed_mps", o.vehicle.turn_speed_mps);
  j.Add("vehicle", v);
  j.Add("no_fly", o.no_fly_path);
  j.Add("r_th", o.planner.r_th);
  j.Add("box", o.planner.box);
  j.Add("order", o.planner.order == plan::FleetOrder::Sequential ? "sequential" : "round-robin");
  j.Add("time_limit_s", o.planner.time_limit_s);
  j.Add("max_iterations", static_cast<GInt64>(o.planner.max_iterations));
  if (!o.covered_sources.empty()) {
    CPLJSONArray cov;
    for (const auto& c : o.covered_sources) cov.Add(c);
    j.Add("covered", cov);
    j.Add("footprint_m", o.footprint_m);
  }
  if (!o.resume_path.empty()) j.Add("resume", o.resume_path);
  std::string text = j.Format(CPLJSONObject::PrettyFormat::Plain);
  if (!extra_members.empty() && text.size() >= 2) {
    text.pop_back();  // the closing brace
    text += ", " + extra_members + " }";
  }
  return text;
}

out::MissionRecord make_mission_record(const PlannedMission& m, const PlanOptions& options,
                                       const RecordInputs& inputs, const std::string& options_json) {
  out::MissionRecord r;
  r.command_line = cli::command_line();
  r.options_json = options_json;
  // The plan's minimum separation (what --min-separation checks) beside the options.
  if (r.options_json.size() >= 2 && r.options_json.back() == '}') {
    CPLJSONObject sep;
    sep.Add("min_m", m.routes.min_separation_m);
    sep.Add("uav_a", m.separation.a + 1);
    sep.Add("uav_b", m.separation.b + 1);
    sep.Add("time_s", m.separation.time_s);
    r.options_json.pop_back();
    r.options_json += std::string(r.options_json.find(':') == std::string::npos ? "" : ", ") + "\"separation\": " + sep.Format(CPLJSONObject::PrettyFormat::Plain) + " }";
  }
  for (const auto& [role, path] : inputs.files)
    if (!path.empty()) r.inputs.push_back(out::describe_input(path, role));
  r.grid_crs_wkt = m.heat.grid.crs_wkt;
  r.cell_size_m = m.heat.grid.cell_size_m;
  r.routes = m.routes;
  r.upper_bound = m.metrics.upper_bound;
  r.resumes_mission = m.resumes_mission;
  r.resumes_at_s = m.resumes_at_s;
  if (!m.uav_ids.empty()) {
    // A resumed plan: the launch of each listed UAV of the full fleet.
    for (int id : m.uav_ids) {
      const size_t k = size_t(id - 1);
      if (options.launch_lonlat.size() == 1) r.launch_lonlat.push_back(options.launch_lonlat.front());
      else if (k < options.launch_lonlat.size()) r.launch_lonlat.push_back(options.launch_lonlat[k]);
    }
    if (r.launch_lonlat.size() != m.routes.uavs.size()) r.launch_lonlat.clear();
  } else if (options.launch_lonlat.size() == size_t(m.uav_count) && m.routes.sorties > 1) {
    // One entry per route line (UAV and sortie): the UAV's launch.
    for (const auto& u : m.routes.uavs) r.launch_lonlat.push_back(options.launch_lonlat[size_t(u.uav - 1)]);
  } else if (options.launch_lonlat.size() == m.routes.uavs.size()) {
    r.launch_lonlat = options.launch_lonlat;
  } else if (options.launch_lonlat.size() == 1) {
    r.launch_lonlat.assign(m.routes.uavs.size(), options.launch_lonlat.front());
  }
  r.cells = out::cells_from_heat(m.heat, m.routes, false);
  return r;
}

}  // namespace heatcover::pipeline
