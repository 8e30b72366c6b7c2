// plan_for_detection (plan/DetectionPlan.hpp): the candidates a., b., c. and the choice by E.
#include "plan/DetectionPlan.hpp"

#include <algorithm>
#include <functional>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "plan/Detection.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/Sorties.hpp"

namespace heatcover::plan {
namespace {

double max_pod(const std::vector<double>& pod) {
  double m = 0;
  for (double p : pod) m = std::max(m, p);
  return m > 0 ? m : 1;
}

// The value of a pass now: r_i x POD_i x miss_i, scaled by 1 / max POD so the planner's
// reward thresholds (SVeC's r_th) keep their meaning.
HeatGraph value_graph(const HeatGraph& g, const DetectionPlanInput& in, const std::vector<double>& miss) {
  const double scale = 1 / max_pod(in.pod);
  std::vector<double> v(in.reward.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = in.reward[i] * in.pod[i] * scale * (miss.empty() ? 1.0 : miss[i]);
  return with_rewards(g, std::move(v));
}

bool uniform(const std::vector<double>& pod) {
  return std::all_of(pod.begin(), pod.end(), [&](double p) { return p == pod.front(); });
}

double plan_expected_reward(const HeatGraph& g, const DetectionPlanInput& in, const Plan& p) {
  return evaluate_detection(g, in.reward, in.pod, in.miss_before, {}, p, {}).expected_reward;
}

// Applies the passes of `routes` to miss (each cell once per route).
void apply_passes(const HeatGraph& g, const std::vector<double>& pod, const Plan& routes, std::vector<double>& miss) {
  for (const auto& r : routes.routes) {
    std::vector<int> seen;
    for (const auto& w : r.waypoints) {
      if (w.kind == WaypointKind::Transit || !g.inside(w.cell)) continue;
      const int at = g.index(w.cell);
      if (std::find(seen.begin(), seen.end(), at) != seen.end()) continue;
      seen.push_back(at);
      miss[size_t(at)] *= 1 - pod[size_t(at)];
    }
  }
}

// Plans the groups of vehicles one after another, each against the residual value.
Plan residual_plan(const HeatGraph& g, const DetectionPlanInput& in, const std::vector<Fleet>& groups,
                   const std::string& algorithm, const PlannerOptions& options) {
  std::vector<double> miss = in.miss_before.empty() ? std::vector<double>(in.reward.size(), 1.0) : in.miss_before;
  const std::unique_ptr<Planner> planner = make_planner(algorithm);
  Plan out;
  out.algorithm = algorithm;
  for (const Fleet& f : groups) {
    const HeatGraph vg = value_graph(g, in, miss);
    const Plan p = planner->plan(vg, f, options, no_progress());
    apply_passes(g, in.pod, p, miss);
    for (const auto& r : p.routes) out.routes.push_back(r);
  }
  return out;
}

// One round of block coordinate ascent on E: each group of vehicles in turn is re-planned
// against the residual value the other routes leave; kept when E rises.
void replan_groups(const HeatGraph& g, const DetectionPlanInput& in, const Fleet& vehicles,
                   const std::vector<std::vector<size_t>>& groups, const std::string& algorithm,
                   const PlannerOptions& options, Plan& best, double& best_e) {
  const std::unique_ptr<Planner> planner = make_planner(algorithm);
  for (const auto& group : groups) {
    if (cancel_requested()) return;
    std::vector<double> miss = in.miss_before.empty() ? std::vector<double>(in.reward.size(), 1.0) : in.miss_before;
    Plan others;
    for (size_t v = 0; v < best.routes.size(); ++v)
      if (std::find(group.begin(), group.end(), v) == group.end()) others.routes.push_back(best.routes[v]);
    apply_passes(g, in.pod, others, miss);
    Fleet f;
    for (size_t v : group) f.uavs.push_back(vehicles.uavs[v]);
    Plan p;
    try {
      p = planner->plan(value_graph(g, in, miss), f, options, no_progress());
    } catch (const Error& err) {
      if (err.code() != ExitCode::Interrupted) throw;
      return;
    }
    Plan candidate = best;
    for (size_t k = 0; k < group.size() && k < p.routes.size(); ++k) candidate.routes[group[k]] = p.routes[k];
    relabel_passes(g, candidate);
    const double e = plan_expected_reward(g, in, candidate);
    if (e > best_e * (1 + 1e-9)) best_e = e, best = std::move(candidate);
  }
}

}  // namespace

HeatGraph with_rewards(const HeatGraph& g, std::vector<double> reward) {
  std::vector<uint8_t> in_graph(reward.size(), 0), blocked(reward.size(), 0);
  for (int i = 0; i < g.rows() * g.cols(); ++i) {
    in_graph[size_t(i)] = g.in_graph(g.cell(i)) ? 1 : 0;
    blocked[size_t(i)] = g.blocked(g.cell(i)) ? 1 : 0;
  }
  HeatGraph out = HeatGraph::from_rewards(g.rows(), g.cols(), std::move(reward), std::move(in_graph));
  if (g.has_blocked()) out.set_blocked(blocked);
  return out;
}

bool detection_is_certain(const DetectionPlanInput& in) {
  return in.miss_before.empty() && std::all_of(in.pod.begin(), in.pod.end(), [](double p) { return p == 1.0; });
}

void relabel_passes(const HeatGraph& g, Plan& plan) {
  std::vector<uint8_t> passed(size_t(g.rows()) * g.cols(), 0);
  std::vector<Cell> launches;
  for (auto& r : plan.routes) {
    std::vector<int> mine;
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      Waypoint& w = r.waypoints[i];
      const int at = g.index(w.cell);
      bool pass = w.kind != WaypointKind::Transit && std::find(mine.begin(), mine.end(), at) == mine.end();
      if (i == 0) {
        pass = std::find(launches.begin(), launches.end(), w.cell) == launches.end();
        if (pass) launches.push_back(w.cell);
      }
      if (!pass) {
        w.kind = WaypointKind::Transit;
        w.reward = 0;
        continue;
      }
      mine.push_back(at);
      w.kind = i == 0 ? WaypointKind::Launch : WaypointKind::Cover;
      w.reward = passed[size_t(at)] ? 0.0 : g.reward(w.cell);
      passed[size_t(at)] = 1;
    }
  }
}

Plan plan_for_detection(const HeatGraph& g, const DetectionPlanInput& in, const Fleet& uavs, int sorties,
                        const std::string& algorithm, const PlannerOptions& options, const ProgressFn& progress,
                        DetectionPlanStats* stats) {
  DetectionPlanStats st;
  const bool certain = detection_is_certain(in);
  // a. Today's plan on the value of a first pass (the graph itself when that is a scale of it).
  const bool same = certain || (in.miss_before.empty() && uniform(in.pod));
  const HeatGraph vg = same ? HeatGraph() : value_graph(g, in, in.miss_before);
  const HeatGraph& ga = same ? g : vg;
  Plan best = sorties > 1 ? plan_sorties(ga, uavs, sorties, algorithm, options, progress)
                          : make_planner(algorithm)->plan(ga, uavs, options, progress);
  if (certain) {
    if (stats) *stats = st;
    return best;
  }
  relabel_passes(g, best);
  st.today_expected_reward = plan_expected_reward(g, in, best);
  double best_e = st.today_expected_reward;
  const size_t n = uavs.uavs.size();
  Fleet vehicles = sorties > 1 ? sortie_fleet(uavs, sorties) : uavs;
  auto consider = [&](const std::vector<Fleet>& groups, double& e, const char* name) {
    PlannerOptions o = options;
    if (o.time_limit_s > 0) o.time_limit_s = std::max(0.01, o.time_limit_s / double(groups.size()));
    Plan p;
    try {
      p = residual_plan(g, in, groups, algorithm, o);
    } catch (const Error& err) {
      if (err.code() != ExitCode::Interrupted) throw;
      return;  // Ctrl-C: keep what is planned
    }
    relabel_passes(g, p);
    e = plan_expected_reward(g, in, p);
    if (e > best_e * (1 + 1e-9)) best_e = e, best = std::move(p), st.chosen = name;
  };
  if (sorties > 1 && !cancel_requested()) {
    std::vector<Fleet> waves(static_cast<size_t>(sorties));
    for (size_t v = 0; v < vehicles.uavs.size(); ++v) waves[v / n].uavs.push_back(vehicles.uavs[v]);
    consider(waves, st.waves_expected_reward, "sortie waves");
  }
  if (n > 1 && vehicles.uavs.size() <= 16 && !cancel_requested()) {
    std::vector<Fleet> singles;
    for (const auto& v : vehicles.uavs) singles.push_back(Fleet{{v}});
    consider(singles, st.vehicles_expected_reward, "vehicle by vehicle");
  }
  // d. Each sortie (or, with one sortie, each vehicle) re-planned against the others' passes;
  // a second round when the first raised E.
  std::vector<std::vector<size_t>> groups;
  if (sorties > 1) {
    groups.resize(size_t(sorties));
    for (size_t v = 0; v < vehicles.uavs.size(); ++v) groups[v / n].push_back(v);
  } else if (n > 1 && n <= 16) {
    for (size_t v = 0; v < n; ++v) groups.push_back({v});
  }
  if (!groups.empty() && !cancel_requested()) {
    PlannerOptions o = options;
    if (o.time_limit_s > 0) o.time_limit_s = std::max(0.01, o.time_limit_s / double(groups.size()));
    const double before = best_e;
    for (int round = 0; round < 2; ++round) {
      const double start = best_e;
      replan_groups(g, in, vehicles, groups, algorithm, o, best, best_e);
      if (!(best_e > start * (1 + 1e-9))) break;
    }
    if (best_e > before * (1 + 1e-9)) st.chosen += ", re-planned";
  }
  st.final_expected_reward = best_e;
  best.algorithm = algorithm;
  if (stats) *stats = st;
  return best;
}

}  // namespace heatcover::plan
