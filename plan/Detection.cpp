// The detection model of plan/Detection.hpp: PODs per cell, cumulative POD, E, POS and the
// posterior heat.
#include "plan/Detection.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/Error.hpp"
#include "core/Text.hpp"
#include "core/Units.hpp"

namespace heatcover::plan {

namespace {

void add_class_width(DetectionModel& m, const std::string& name_in, const std::string& width, const std::string& path,
                     const std::string& where) {
  const std::string name = trim(name_in);
  const std::string at = where.empty() ? "" : where + ": ";
  if (name.empty()) fail(ExitCode::Usage, path, "--sweep-width: " + at + "a class name is empty (expected class=width)");
  for (const auto& [n, w] : m.width_by_class)
    if (n == name) fail(ExitCode::Usage, path, "--sweep-width: " + at + "class '" + name + "' given twice");
  double w = 0;
  try {
    w = parse_length_m(trim(width), "sweep-width");
  } catch (const Error&) {
    fail(ExitCode::Usage, path, "--sweep-width: " + at + "'" + trim(width) + "' for class '" + name + "' is not a length (like 20m)");
  }
  if (!(w > 0) || !std::isfinite(w))
    fail(ExitCode::Usage, path, "--sweep-width: " + at + "the width of class '" + name + "' must be positive");
  m.width_by_class.emplace_back(name, w);
}

}  // namespace

void parse_sweep_width(const std::string& text, DetectionModel& m) {
  m.kind = DetectionModel::Kind::SweepWidth;
  const std::string t = trim(text);
  if (t == "auto") {
    m.by_class = true;
    return;
  }
  if (t.find('=') == std::string::npos) {
    double w = 0;
    try {
      w = parse_length_m(t, "sweep-width");
    } catch (const Error&) {
      fail(ExitCode::Usage, "", "--sweep-width '" + text + "': expected a width (30m), auto, class=width,... or a CSV file");
    }
    if (!(w > 0) || !std::isfinite(w)) fail(ExitCode::Usage, "", "--sweep-width must be positive");
    m.sweep_width_m = w;
    return;
  }
  m.by_class = true;
  size_t from = 0;
  while (from <= t.size()) {
    const size_t comma = std::min(t.find(',', from), t.size());
    const std::string item = t.substr(from, comma - from);
    const size_t eq = item.find('=');
    if (eq == std::string::npos)
      fail(ExitCode::Usage, "", "--sweep-width: '" + item + "' is not class=width (like tree=6m)");
    add_class_width(m, item.substr(0, eq), item.substr(eq + 1), "", "");
    from = comma + 1;
  }
}

void parse_sweep_width_csv(const std::string& csv, const std::string& path, DetectionModel& m) {
  m.kind = DetectionModel::Kind::SweepWidth;
  m.by_class = true;
  size_t from = 0;
  int line_no = 0;
  while (from < csv.size()) {
    const size_t nl = std::min(csv.find('\n', from), csv.size());
    std::string line = csv.substr(from, nl - from);
    from = nl + 1;
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const size_t comma = line.find(',');
    const std::string where = "line " + std::to_string(line_no);
    if (comma == std::string::npos) fail(ExitCode::Usage, path, "--sweep-width: " + where + ": expected class,width");
    if (m.width_by_class.empty() && trim(line.substr(0, comma)) == "class" && trim(line.substr(comma + 1)) == "width")
      continue;
    add_class_width(m, line.substr(0, comma), line.substr(comma + 1), path, where);
  }
  if (m.width_by_class.empty()) fail(ExitCode::Usage, path, "--sweep-width: no class,width line");
}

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
