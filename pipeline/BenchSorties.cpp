// heatcover bench sorties: --sorties K (plan/Sorties.hpp, the sorties planned together)
// against the naive loop a user would script (K single-sortie plans one after another, each
// later one with the earlier sorties' cells at zero reward), on a heat raster with the plan
// options (the Haiti scene) and on seeded random and clustered maps (plan/RandomMaps.hpp).
// Prints total R, the first sorties' R, R at 25/50/75% of the day (one clock for both: the
// longer of the two days, from the first take-off), the upper bound for K sorties (the
// largest n x K x max_cells rewards, plan::reward_upper_bound of the n x K vehicles) and
// the CPU seconds of each (markdown).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/HeatRaster.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/PlanMission.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/Metrics.hpp"
#include "plan/PlannerOptionsCheck.hpp"
#include "plan/RandomMaps.hpp"
#include "plan/Sorties.hpp"

namespace heatcover::cli {
namespace {

struct Outcome {
  double total = 0, first = 0;
  std::vector<double> eta, reward;
  double t0 = 0, t1 = 0;
  double cpu_s = 0;
};

Outcome evaluate(const plan::HeatGraph& g, const plan::Fleet& uavs, int sorties, double turnaround_s,
                 const plan::Plan& p, double cpu_s) {
  plan::Fleet vehicles = plan::sortie_fleet(uavs, sorties);
  const auto problems = plan::check_plan(g, vehicles, p);
  if (!problems.empty()) fail(ExitCode::Internal, "", "invalid sortie plan: " + problems.front());
  const plan::PlanMetrics m = plan::compute_metrics(g, vehicles, p);
  std::vector<double> durations;
  for (const auto& u : m.uavs) durations.push_back(u.duration_s);
  plan::schedule_sorties(vehicles, int(uavs.uavs.size()), durations, turnaround_s);
  Outcome o;
  o.total = m.total_reward;
  o.cpu_s = cpu_s;
  o.t0 = INFINITY;
  for (size_t v = 0; v < p.routes.size(); ++v) {
    const auto& veh = vehicles.uavs[v];
    if (veh.sortie == 1) o.first += m.uavs[v].reward;
    const std::vector<double> eta = plan::waypoint_eta_s(p.routes[v], veh.budget);
    for (size_t i = 0; i < eta.size(); ++i) {
      o.eta.push_back(veh.start_s + eta[i]);
      o.reward.push_back(p.routes[v].waypoints[i].reward);
    }
    o.t0 = std::min(o.t0, veh.start_s);
    o.t1 = std::max(o.t1, veh.start_s + m.uavs[v].duration_s);
  }
  if (!std::isfinite(o.t0)) o.t0 = 0;
  return o;
}

double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

struct Row {
  std::string map;
  int n = 0, k = 0;
  double d_m = 0, bound = 0, reach_bound = 0;
  Outcome naive, joint;
};

void print_header() {
  std::cout << "| map | n | K | d_m | naive R | joint R | naive R1 | joint R1 | naive R@25/50/75% | joint R@25/50/75% | "
               "bound | reach bound | joint/reach bound | naive CPU s | joint CPU s |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|\n";
}

void print_row(const Row& r) {
  const double t0 = std::min(r.naive.t0, r.joint.t0), t1 = std::max(r.naive.t1, r.joint.t1);
  auto curve = [&](const Outcome& o) {
    const auto c = plan::reward_by_time(o.eta, o.reward, t0, t1, {0.25, 0.5, 0.75});
    char b[96];
    std::snprintf(b, sizeof b, "%.0f / %.0f / %.0f", c[0], c[1], c[2]);
    return std::string(b);
  };
  char buf[512];
  std::snprintf(buf, sizeof buf, "| %s | %d | %d | %.0f | %.1f | %.1f | %.1f | %.1f | %s | %s | %.1f | %.1f | %.3f | %.2f | %.2f |\n",
                r.map.c_str(), r.n, r.k, r.d_m, r.naive.total, r.joint.total, r.naive.first, r.joint.first,
                curve(r.naive).c_str(), curve(r.joint).c_str(), r.bound, r.reach_bound,
                r.reach_bound > 0 ? r.joint.total / r.reach_bound : 1.0,
                r.naive.cpu_s, r.joint.cpu_s);
  std::cout << buf << std::flush;
}

Row compare(const std::string& name, const plan::HeatGraph& g, const plan::Fleet& uavs, int sorties,
            double turnaround_s, const plan::PlannerOptions& o, double d_m) {
  Row r;
  r.map = name;
  r.n = int(uavs.uavs.size());
  r.k = sorties;
  r.d_m = d_m;
  r.bound = plan::reward_upper_bound(g, plan::sortie_fleet(uavs, sorties));
  r.reach_bound = plan::closed_route_reward_bound(g, plan::sortie_fleet(uavs, sorties));
  double c0 = cpu_now();
  const plan::Plan naive = plan::plan_sorties_naive(g, uavs, sorties, "best", o);
  r.naive = evaluate(g, uavs, sorties, turnaround_s, naive, cpu_now() - c0);
  c0 = cpu_now();
  const plan::Plan joint = plan::plan_sorties(g, uavs, sorties, "best", o, no_progress());
  r.joint = evaluate(g, uavs, sorties, turnaround_s, joint, cpu_now() - c0);
  return r;
}

}  // namespace

int bench_sorties_command(int argc, char** argv) {
  CommonOptions common;
  PlanCli p;
  int trials = 2;
  double d_m = 60;
  std::string sizes_text = "50", kinds_text = "random,clustered";
  int fleet = 6;
  po::options_description desc("Options");
  add_plan_options(desc, p, StageScope::Command);
  add_trials_option(desc, trials, "random maps per row (a new map and start cells each)");
  add_map_options(desc, sizes_text, kinds_text, "random map sides, comma-separated (none: \"\")",
                  "random map kinds: random, clustered");
  desc.add_options()
      ("fleet", po::value(&fleet)->default_value(fleet), "UAVs on the random maps")
      ("d-m", po::value(&d_m)->default_value(d_m), "length budget per UAV and sortie on the random maps (cells)");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("input", 1);
  ParsedArgs args = parse("bench sorties", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("bench sorties", "[HEAT.tif plan options] --sorties 3 [--turnaround 5min] [--iterations N] [--sizes 50]",
               "Compares --sorties K (planned together) with K single sorties planned one after another.", desc);
    return 0;
  }
  finish_plan_options(p, args.vm);
  pipeline::PlanOptions& opt = p.options;
  if (opt.sorties < 2) fail(ExitCode::Usage, "", "give --sorties 2 or more");
  if (trials < 1) fail(ExitCode::Usage, "", "--trials must be at least 1");
  if (fleet < 1) fail(ExitCode::Usage, "", "--fleet must be at least 1");
  if (!(d_m >= 2)) fail(ExitCode::Usage, "", "--d-m must be at least 2 cells");
  if (!opt.heat_path.empty() && opt.endurance.empty())
    fail(ExitCode::Usage, opt.heat_path, "--endurance is required with a heat raster");
  // plan's checks of the plan options (the random maps take their budget from --d-m).
  if (!opt.heat_path.empty()) pipeline::validate(opt);
  else plan::validate(opt.planner, opt.algorithm);
  if (!(opt.turnaround_s >= 0) || !std::isfinite(opt.turnaround_s))
    fail(ExitCode::Usage, "", "--turnaround must not be negative");
  print_header();
  if (!opt.heat_path.empty()) {
    // The scene: the raster and the fleet exactly as plan makes them (no-fly zones and
    // --max-range are not applied here).
    geo::HeatReadOptions ro;
    const geo::HeatRaster heat = geo::read_heat_raster(opt.heat_path, ro);
    const plan::HeatGraph g(heat.grid.rows, heat.grid.cols, heat.heat);
    const plan::Fleet uavs = pipeline::make_fleet(g, heat.grid, opt);
    std::string name = opt.heat_path;
    if (name.size() > 30) name = "..." + name.substr(name.size() - 27);
    print_row(compare(name, g, uavs, opt.sorties, opt.turnaround_s, opt.planner,
                      uavs.uavs.front().budget.max_length_cells));
  }
  std::vector<int> sizes;
  {
    std::stringstream ss(sizes_text);
    std::string t;
    while (std::getline(ss, t, ','))
      if (!t.empty()) sizes.push_back(int(parse_number(t, "sizes")));
  }
  std::vector<std::pair<std::string, plan::MapKind>> kinds;
  {
    std::stringstream ss(kinds_text);
    std::string t;
    while (std::getline(ss, t, ',')) {
      if (t == "random") kinds.emplace_back(t, plan::MapKind::Independent);
      else if (t == "clustered") kinds.emplace_back(t, plan::MapKind::Clustered);
      else fail(ExitCode::Usage, "", "--kinds: unknown map kind '" + t + "' (random, clustered)");
    }
  }
  for (int size : sizes) {
    if (size < 10 || size > 1000) fail(ExitCode::Usage, "", "--sizes: each side must be in [10, 1000]");
    for (const auto& [kind_name, kind] : kinds)
      for (int t = 0; t < trials; ++t) {
        if (cancel_requested()) fail(ExitCode::Interrupted, "", "interrupted");
        const uint64_t s = opt.seed * 1000003ULL + uint64_t(size) * 101 + uint64_t(t);
        const plan::HeatGraph g = plan::random_heat_graph(size, size, kind, s);
        plan::Fleet uavs;
        for (const auto& c : plan::random_start_cells(g, fleet, s + 7)) {
          plan::Uav u;
          u.start = c;
          u.budget.max_length_cells = d_m;
          u.return_to_start = true;
          uavs.uavs.push_back(u);
        }
        plan::PlannerOptions o = opt.planner;
        o.seed = s;
        print_row(compare(std::to_string(size) + "x" + std::to_string(size) + " " + kind_name + " #" +
                              std::to_string(t + 1),
                          g, uavs, opt.sorties, opt.turnaround_s, o, d_m));
      }
  }
  return 0;
}

}  // namespace heatcover::cli
