// The detection model of plan/Detection.hpp: PODs per cell, cumulative POD, E, POS and the
// posterior heat.
#include "plan/Detection.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/Error.hpp"

namespace heatcover::plan {

double class_detectability(const std::string& name) {
  static const std::vector<std::pair<std::string, double>> kFactors = {
      {"road", 0.8},      {"bare", 0.8},      {"grass", 0.8},  {"crop", 0.8},     {"snow", 0.8},
      {"moss", 0.8},      {"water", 0.6},     {"shrub", 0.5},  {"wetland", 0.4},  {"building", 0.4},
      {"built-up", 0.4},  {"rubble", 0.3},    {"tree", 0.15},  {"mangrove", 0.15}, {"forest", 0.15}};
  for (const auto& [n, f] : kFactors)
    if (n == name) return f;
  return 0.5;
}

double pod_from_sweep_width(double w, double s) { return 1.0 - std::exp(-w / s); }

double cumulative_pod(const std::vector<double>& pods) {
  double miss = 1;
  for (double p : pods) miss *= 1 - p;
  return 1 - miss;
}

std::vector<double> cell_pods(const DetectionModel& m, size_t cells, double cell_m, const std::vector<uint8_t>& cls,
                              const std::vector<std::string>& names, const std::string& path) {
  if (m.kind == DetectionModel::Kind::None) return std::vector<double>(cells, 1.0);
  if (m.kind == DetectionModel::Kind::Pod) return std::vector<double>(cells, m.pod);
  if (!m.by_class) return std::vector<double>(cells, pod_from_sweep_width(m.sweep_width_m, cell_m));
  if (names.empty() || cls.size() != cells) {
    if (!m.width_by_class.empty())
      fail(ExitCode::Usage, path, "--sweep-width by class: the heat raster has no class band (give one width, like 30m)");
  }
  const double footprint = m.footprint_width_m > 0 ? m.footprint_width_m : 80.0 * std::tan(42.0 * M_PI / 180.0);
  std::vector<double> by_index(names.size());
  for (size_t k = 0; k < names.size(); ++k) by_index[k] = footprint * class_detectability(names[k]);
  for (const auto& [name, w] : m.width_by_class) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      fail(ExitCode::Usage, path, "--sweep-width: the heat raster has no class '" + name + "' (its classes: " + known + ")");
    }
    by_index[size_t(it - names.begin())] = w;
  }
  const double unknown = pod_from_sweep_width(footprint * class_detectability(""), cell_m);
  std::vector<double> out(cells, unknown);
  for (size_t i = 0; i < cells && i < cls.size(); ++i)
    if (cls[i] < by_index.size()) out[i] = pod_from_sweep_width(by_index[cls[i]], cell_m);
  return out;
}

std::vector<double> subject_poa(const std::vector<float>& heat) {
  std::vector<double> poa(heat.size(), 0.0);
  double sum = 0;
  for (size_t i = 0; i < heat.size(); ++i)
    if (std::isfinite(heat[i]) && heat[i] > 0) poa[i] = heat[i], sum += heat[i];
  if (sum > 0)
    for (double& p : poa) p /= sum;
  return poa;
}

DetectionReport evaluate_detection(const HeatGraph& g, const std::vector<double>& reward, const std::vector<double>& pod,
                                   const std::vector<double>& miss_before, const std::vector<double>& poa,
                                   const Plan& plan, const std::vector<std::vector<double>>& eta_s) {
  const size_t cells = size_t(g.rows()) * size_t(g.cols());
  DetectionReport d;
  std::vector<double> miss = miss_before.empty() ? std::vector<double>(cells, 1.0) : miss_before;
  for (size_t i = 0; i < cells && !poa.empty(); ++i) d.pos_before += poa[i] * (1 - miss[i]);
  d.route_expected_reward.assign(plan.routes.size(), 0.0);
  d.route_pos.assign(plan.routes.size(), 0.0);
  d.cell_passes.assign(cells, 0);
  // The passes (eta, vehicle, seq): within a route a cell counts once.
  std::vector<std::tuple<double, size_t, size_t>> passes;
  for (size_t v = 0; v < plan.routes.size(); ++v) {
    const auto& wps = plan.routes[v].waypoints;
    d.pod.emplace_back(wps.size(), -1.0);
    d.pod_cum.emplace_back(wps.size(), -1.0);
    std::vector<size_t> seen;
    for (size_t i = 0; i < wps.size(); ++i) {
      if (wps[i].kind == WaypointKind::Transit || !g.inside(wps[i].cell)) continue;
      const size_t at = size_t(g.index(wps[i].cell));
      if (std::find(seen.begin(), seen.end(), at) != seen.end()) continue;
      seen.push_back(at);
      const double t = v < eta_s.size() && i < eta_s[v].size() ? eta_s[v][i] : 0.0;
      passes.emplace_back(t, v, i);
    }
  }
  std::stable_sort(passes.begin(), passes.end());
  for (const auto& [t, v, i] : passes) {
    const size_t at = size_t(g.index(plan.routes[v].waypoints[i].cell));
    const double p = pod[at];
    const double found = miss[at] * p;
    d.route_expected_reward[v] += reward[at] * found;
    if (!poa.empty()) d.route_pos[v] += poa[at] * found;
    miss[at] *= 1 - p;
    ++d.cell_passes[at];
    d.pod[v][i] = p;
    d.pod_cum[v][i] = 1 - miss[at];
  }
  for (size_t v = 0; v < plan.routes.size(); ++v) d.expected_reward += d.route_expected_reward[v], d.pos += d.route_pos[v];
  d.cell_pod_cum.resize(cells);
  for (size_t i = 0; i < cells; ++i) d.cell_pod_cum[i] = 1 - miss[i];
  return d;
}

std::vector<float> posterior_heat(const std::vector<float>& heat, const std::vector<double>& pod_cum, bool one) {
  double scale = 1;
  if (one) {
    const std::vector<double> poa = subject_poa(heat);
    double pos = 0;
    for (size_t i = 0; i < poa.size() && i < pod_cum.size(); ++i) pos += poa[i] * pod_cum[i];
    scale = pos < 1 ? 1 / (1 - pos) : 1;
  }
  std::vector<float> out = heat;
  for (size_t i = 0; i < out.size() && i < pod_cum.size(); ++i)
    if (std::isfinite(heat[i]) && heat[i] >= 0)
      out[i] = float(std::min(1.0, double(heat[i]) * (1 - pod_cum[i]) * scale));
  return out;
}

std::vector<double> posterior_poa(const std::vector<double>& poa, const std::vector<double>& pod_cum) {
  double pos = 0;
  for (size_t i = 0; i < poa.size(); ++i) pos += poa[i] * pod_cum[i];
  std::vector<double> out(poa.size(), 0.0);
  if (pos >= 1) return out;
  for (size_t i = 0; i < poa.size(); ++i) out[i] = poa[i] * (1 - pod_cum[i]) / (1 - pos);
  return out;
}

}  // namespace heatcover::plan
