#include "plan/PaperBench.hpp"

#include <chrono>
#include <cmath>
#include <map>

#include "core/ErrorContext.hpp"
#include "core/Error.hpp"
#include "plan/Metrics.hpp"
#include "plan/PlannerOptionsCheck.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::plan {
namespace {

using Clock = std::chrono::steady_clock;

HeatGraph map_for(const PaperSetting& s, const PaperBenchOptions& o, int trial) {
  if (s.map == "scene") return o.scene.rows() > 0 ? o.scene : scene_standin();
  // A new random map per trial; the seed mixes the base seed, the size, the kind and the trial.
  const uint64_t seed = o.seed * 1000003ULL + uint64_t(s.rows) * 7919ULL +
                        (s.kind == MapKind::Clustered ? 104729ULL : 0ULL) + uint64_t(trial) * 15485863ULL;
  return random_heat_graph(s.rows, s.cols, s.kind, seed);
}

Fleet fleet_for(const PaperSetting& s, const HeatGraph& g, const PaperBenchOptions& o, int trial) {
  const uint64_t seed = o.seed * 2654435761ULL + uint64_t(trial) * 40503ULL + uint64_t(s.uavs) * 977ULL +
                        uint64_t(s.rows) * 31ULL + uint64_t(s.d_m);
  Fleet f;
  for (const Cell& c : random_start_cells(g, s.uavs, seed)) {
    Uav u;
    u.start = c;
    u.budget.max_length_cells = s.d_m / s.uavs;
    u.budget.cell_size_m = o.cell_size_m;
    u.budget.speed_mps = o.speed_mps;
    u.budget.hover_s = o.hover_s;
    f.uavs.push_back(u);
  }
  return f;
}

bool table3_column(const PaperSetting& s) {
  return s.map == "scene" && ((s.uavs == 1 && s.d_m == 150) || (s.uavs == 6 && s.d_m == 300));
}

struct Samples {
  std::vector<double> sigma, reward, ratio, ms;
  std::vector<std::vector<double>> reach;
};

}  // namespace

Stat make_stat(const std::vector<double>& v) {
  Stat s;
  s.count = int(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / double(v.size() - 1));
  }
  return s;
}

std::vector<PaperSetting> paper_settings() {
  std::vector<PaperSetting> out;
  const struct {
    const char* map;
    int rows, cols;
    double d1[2], d6[2];
  } maps[] = {{"scene", 19, 20, {90, 150}, {180, 300}},
              {"50x50", 50, 50, {250, 550}, {450, 1050}},
              {"100x100", 100, 100, {1100, 2100}, {1800, 4200}}};
  for (int n : {1, 6})
    for (const auto& m : maps)
      for (MapKind k : {MapKind::Independent, MapKind::Clustered}) {
        const bool scene = std::string(m.map) == "scene";
        if (scene && k == MapKind::Clustered) continue;  // one scene, not a random kind
        for (int i = 0; i < 2; ++i) {
          PaperSetting s;
          s.map = m.map;
          s.kind = k;
          s.rows = m.rows;
          s.cols = m.cols;
          s.uavs = n;
          s.d_m = n == 1 ? m.d1[i] : m.d6[i];
          out.push_back(s);
        }
      }
  return out;
}

HeatGraph scene_standin() { return random_heat_graph(19, 20, MapKind::Clustered, 2022); }

void validate(const PaperBenchOptions& o) {
  const DefaultStage stage("bench");
  if (o.trials < 1 || o.trials > 100000) fail(ExitCode::Usage, "", "--trials must be between 1 and 100000");
  for (const auto& a : o.algorithms) {
    planner_entry(a);  // unknown names fail before any work
    validate(o.planner, a);
  }
  validate(o.planner);
}

PaperBenchResult run_paper_bench(const PaperBenchOptions& o, const ProgressFn& progress) {
  const ScopedStage stage("bench");
  validate(o);
  const auto t0 = Clock::now();
  const std::vector<PaperSetting> settings = paper_settings();
  std::vector<std::unique_ptr<Planner>> planners;
  std::vector<std::string> names;
  std::vector<uint8_t> returns;  // per column: the fleet returns to its starts
  for (int ret = 0; ret <= (o.return_variants ? 1 : 0); ++ret)
    for (const auto& a : o.algorithms) {
      planners.push_back(make_planner(a));
      names.push_back(ret ? a + "+return" : a);
      returns.push_back(uint8_t(ret));
    }
  std::vector<std::vector<Samples>> samples(settings.size(), std::vector<Samples>(planners.size()));
  const double total = double(settings.size()) * o.trials;
  double done = 0;
  for (size_t si = 0; si < settings.size(); ++si) {
    const PaperSetting& s = settings[si];
    for (int t = 0; t < o.trials; ++t) {
      const HeatGraph g = map_for(s, o, t);
      const Fleet f_open = fleet_for(s, g, o, t);
      Fleet f_return = f_open;
      for (auto& u : f_return.uavs) u.return_to_start = true;
      for (size_t a = 0; a < planners.size(); ++a) {
        const Fleet& f = returns[a] ? f_return : f_open;
        const auto p0 = Clock::now();
        const Plan plan = planners[a]->plan(g, f, o.planner, no_progress());
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - p0).count();
        const PlanMetrics m = compute_metrics(g, f, plan);
        Samples& x = samples[si][a];
        x.sigma.push_back(m.cover_rate);
        x.reward.push_back(m.total_reward);
        x.ratio.push_back(m.bound_ratio);
        x.ms.push_back(ms);
        if (table3_column(s)) {
          const auto reach = time_to_reward(g, f, plan, table3_targets());
          x.reach.resize(reach.size());
          for (size_t k = 0; k < reach.size(); ++k)
            if (!std::isnan(reach[k])) x.reach[k].push_back(reach[k]);
        }
      }
      report_progress(progress, ++done / total, "bench paper");
    }
  }
  PaperBenchResult r;
  r.trials = o.trials;
  for (size_t si = 0; si < settings.size(); ++si)
    for (size_t a = 0; a < planners.size(); ++a) {
      const Samples& x = samples[si][a];
      PaperCell c;
      c.setting = settings[si];
      c.algorithm = names[a];
      c.sigma = make_stat(x.sigma);
      c.reward = make_stat(x.reward);
      c.bound_ratio = make_stat(x.ratio);
      c.wall_ms = make_stat(x.ms);
      for (const auto& v : x.reach) c.time_to_r.push_back(make_stat(v));
      r.cells.push_back(c);
    }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

std::vector<SweepPoint> run_parameter_sweep(const PaperBenchOptions& o, const ProgressFn& progress) {
  const ScopedStage stage("bench");
  std::vector<SweepPoint> points;
  for (FleetOrder order : {FleetOrder::RoundRobin, FleetOrder::Sequential}) {
    for (const auto& a : o.algorithms) {
      if (a == "svrec") {
        for (double r_th : {0.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0})
          for (int box : {1, 3, 5, 7, 9, 11, 13}) points.push_back({r_th, box, order, a, 0, 0, 0});
      } else {
        points.push_back({o.planner.r_th, o.planner.box, order, a, 0, 0, 0});
      }
    }
  }
  const std::vector<PaperSetting> settings = paper_settings();
  double done = 0;
  for (SweepPoint& p : points) {
    PaperBenchOptions po = o;
    po.planner.r_th = p.r_th;
    po.planner.box = p.box;
    po.planner.order = p.order;
    std::unique_ptr<Planner> planner = make_planner(p.algorithm);
    double ratio = 0, r1 = 0, r6 = 0;
    int nr = 0, n1 = 0, n6 = 0;
    for (const PaperSetting& s : settings)
      for (int t = 0; t < o.trials; ++t) {
        const HeatGraph g = map_for(s, po, t);
        const Fleet f = fleet_for(s, g, po, t);
        const PlanMetrics m = compute_metrics(g, f, planner->plan(g, f, po.planner, no_progress()));
        ratio += m.bound_ratio;
        ++nr;
        (s.uavs == 1 ? r1 : r6) += m.total_reward;
        ++(s.uavs == 1 ? n1 : n6);
      }
    p.mean_bound_ratio = ratio / std::max(1, nr);
    p.mean_reward_n1 = r1 / std::max(1, n1);
    p.mean_reward_n6 = r6 / std::max(1, n6);
    report_progress(progress, ++done / double(points.size()), "bench sweep");
  }
  return points;
}

}  // namespace heatcover::plan
