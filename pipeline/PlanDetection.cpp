// The plan stage's detection glue (pipeline/PlanDetection.hpp).
#include "pipeline/PlanDetection.hpp"

#include <cmath>

#include "plan/Metrics.hpp"

#include "core/Units.hpp"

namespace heatcover::pipeline {
namespace {

// A cell passed more than once: its reward goes with the first pass in eta order (as the
// record's coverage view counts it), the others carry 0; the UAV totals follow.
void first_pass_rewards(PlannedMission& m) {
  const auto& pod_cum = m.detection.report.pod_cum;
  const auto& pod = m.detection.report.pod;
  for (size_t v = 0; v < m.plan.routes.size() && v < pod.size(); ++v) {
    double sum = 0;
    auto& wps = m.plan.routes[v].waypoints;
    for (size_t i = 0; i < wps.size() && i < pod[v].size(); ++i) {
      if (pod[v][i] < 0) continue;
      // The first pass leaves PODcum = 1 - miss_before x (1 - POD).
      const size_t at = size_t(m.graph.index(wps[i].cell));
      const double before = m.detection.miss_before.empty() ? 1.0 : m.detection.miss_before[at];
      const bool first = std::fabs(pod_cum[v][i] - (1 - before * (1 - pod[v][i]))) < 1e-12;
      wps[i].reward = first ? m.graph.reward(wps[i].cell) : 0.0;
      sum += wps[i].reward;
    }
    if (v < m.metrics.uavs.size()) m.metrics.uavs[v].reward = sum;
  }
}

}  // namespace

void prepare_detection(PlannedMission& m, const PlanOptions& o) {
  MissionDetection& d = m.detection;
  d.active = o.detection.active();
  if (!d.active) return;
  plan::DetectionModel model = o.detection;
  if (model.footprint_width_m <= 0) {
    const double hfov = o.camera_hfov_deg > 0 ? o.camera_hfov_deg : 84.0;
    model.footprint_width_m = 2 * o.altitude_m * std::tan(hfov / 2 * M_PI / 180);
  }
  const size_t cells = m.heat.heat.size();
  d.input.pod = plan::cell_pods(model, cells, m.heat.grid.cell_size_m, m.heat.class_index, m.heat.class_names, o.heat_path);
  d.input.reward = m.graph.rewards();
  d.certain = plan::detection_is_certain(d.input);
  if (model.one_subject) d.poa = plan::subject_poa(m.heat.heat);
}

void apply_passes_before(PlannedMission& m) {
  MissionDetection& d = m.detection;
  if (!d.active || d.passes_before.empty()) return;
  d.miss_before.assign(d.passes_before.size(), 1.0);
  for (size_t i = 0; i < d.passes_before.size(); ++i)
    d.miss_before[i] = std::pow(1 - d.input.pod[i], double(d.passes_before[i]));
  if (!d.certain) d.input.miss_before = d.miss_before;
}

plan::Plan plan_detection(PlannedMission& m, const PlanOptions& o, const ProgressFn& progress) {
  return plan::plan_for_detection(m.graph, m.detection.input, m.fleet, o.sorties, o.algorithm, o.planner, progress,
                                  &m.detection.stats);
}

void evaluate_passes(PlannedMission& m) {
  MissionDetection& d = m.detection;
  if (!d.active) return;
  // The etas as routes.geojson writes them (to the millisecond), so readers order passes alike.
  std::vector<std::vector<double>> eta;
  for (size_t v = 0; v < m.plan.routes.size(); ++v) {
    const plan::Uav& uav = m.fleet.uavs[v];
    eta.emplace_back();
    for (double t : plan::waypoint_eta_s(m.plan.routes[v], uav.budget))
      eta.back().push_back(std::round((uav.start_s + t) * 1000.0) / 1000.0);
  }
  d.report = plan::evaluate_detection(m.graph, d.input.reward, d.input.pod, d.miss_before, d.poa, m.plan, eta);
  if (!d.certain) first_pass_rewards(m);
}

void report_detection(PlannedMission& m, const PlanOptions& o) {
  MissionDetection& d = m.detection;
  if (!d.active) return;
  out::RoutesDocument& doc = m.routes;
  const plan::DetectionModel& model = o.detection;
  doc.detection.model = model.kind == plan::DetectionModel::Kind::Pod ? "pod" : "sweep_width";
  if (model.kind == plan::DetectionModel::Kind::Pod) doc.detection.pod = model.pod;
  if (model.kind == plan::DetectionModel::Kind::SweepWidth && !model.by_class) doc.detection.sweep_width_m = model.sweep_width_m;
  if (model.by_class) {
    // Every class of the raster with the width its cells were planned with.
    for (size_t k = 0; k < m.heat.class_names.size(); ++k) {
      double w = -1;
      for (size_t i = 0; i < m.heat.class_index.size() && w < 0; ++i)
        if (m.heat.class_index[i] == k) w = -std::log(1 - d.input.pod[i]) * m.heat.grid.cell_size_m;
      if (w >= 0) doc.detection.sweep_width_by_class.emplace_back(m.heat.class_names[k], std::round(w * 1000) / 1000);
    }
  }
  doc.detection.subject = model.one_subject ? "one" : "many";
  doc.expected_reward = d.report.expected_reward;
  if (model.one_subject) doc.pos = d.report.pos;
  for (size_t v = 0; v < doc.uavs.size() && v < d.report.pod.size(); ++v) {
    doc.uavs[v].expected_reward = d.report.route_expected_reward[v];
    if (model.one_subject) doc.uavs[v].pos = d.report.route_pos[v];
    for (size_t i = 0; i < doc.uavs[v].points.size() && i < d.report.pod[v].size(); ++i) {
      doc.uavs[v].points[i].pod = d.report.pod[v][i];
      doc.uavs[v].points[i].pod_cum = d.report.pod_cum[v][i];
    }
  }
}

std::vector<std::string> detection_summary_lines(const PlannedMission& m) {
  const MissionDetection& d = m.detection;
  if (!d.active) return {};
  std::vector<std::string> lines;
  const auto& det = m.routes.detection;
  char buf[400];
  std::snprintf(buf, sizeof buf, "POD %g per pass", det.pod);
  const std::string model = det.model == "pod" ? std::string(buf)
                            : det.sweep_width_m > 0 ? "sweep width " + format_length(det.sweep_width_m)
                                                    : "sweep width per class";
  std::snprintf(buf, sizeof buf, "detection (%s, subject %s): E = %.3f expected reward found (R = %.1f if every pass detected)",
                model.c_str(), det.subject.c_str(), d.report.expected_reward, m.metrics.total_reward);
  lines.emplace_back(buf);
  if (det.subject == "one") {
    std::snprintf(buf, sizeof buf, "probability of success POS = %.4f (before this plan %.4f, left %.4f)", d.report.pos,
                  d.report.pos_before, 1 - d.report.pos_before - d.report.pos);
    lines.emplace_back(buf);
  }
  if (!d.certain) {
    std::string alt;
    char e[64];
    if (d.stats.waves_expected_reward >= 0) {
      std::snprintf(e, sizeof e, ", sortie waves %.3f", d.stats.waves_expected_reward);
      alt += e;
    }
    if (d.stats.vehicles_expected_reward >= 0) {
      std::snprintf(e, sizeof e, ", vehicle by vehicle %.3f", d.stats.vehicles_expected_reward);
      alt += e;
    }
    std::snprintf(buf, sizeof buf, "planned for E: %s (E of the coverage plan %.3f%s)", d.stats.chosen.c_str(),
                  d.stats.today_expected_reward, alt.c_str());
    lines.emplace_back(buf);
  }
  for (size_t v = 0; v < m.routes.uavs.size() && v < d.report.route_expected_reward.size(); ++v) {
    std::snprintf(buf, sizeof buf, "%s: E = %.3f", vehicle_label(m, v).c_str(), d.report.route_expected_reward[v]);
    std::string line = buf;
    if (det.subject == "one") {
      std::snprintf(buf, sizeof buf, ", POS = %.4f", d.report.route_pos[v]);
      line += buf;
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace heatcover::pipeline
