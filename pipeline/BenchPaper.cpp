// heatcover bench paper: the paper's Tables I, II and III (markdown on stdout; CSV and
// JSON with -o DIR), and with --sweep the parameter study behind SVReC's defaults.
#include <cpl_json.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Units.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "geo/HeatRaster.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/PaperBench.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::cli {
namespace {

using plan::MapKind;
using plan::PaperCell;
using plan::PaperSetting;

const char* kind_name(MapKind k) { return k == MapKind::Clustered ? "clustered" : "independent"; }

std::string label(const PaperSetting& s) {
  return s.map + (s.map == "scene" ? "" : std::string(" ") + kind_name(s.kind)) + " d_m=" +
         std::to_string(int(s.d_m));
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string pretty_algorithm(const std::string& a) {
  const std::string suffix = "+return";
  if (a.size() > suffix.size() && a.compare(a.size() - suffix.size(), suffix.size(), suffix) == 0)
    return pretty_algorithm(a.substr(0, a.size() - suffix.size())) + " (return)";
  const plan::PlannerEntry* e = plan::find_planner(a);
  return e && !e->paper_name.empty() ? e->paper_name : a;
}

// Cells of one table: settings with n UAVs whose map is the scene or a random map of `kind`.
std::vector<PaperSetting> columns(const plan::PaperBenchResult& r, int n, MapKind kind) {
  std::vector<PaperSetting> cols;
  for (const auto& c : r.cells) {
    const auto& s = c.setting;
    if (s.uavs != n || (s.map != "scene" && s.kind != kind)) continue;
    bool seen = false;
    for (const auto& x : cols) seen |= (x.map == s.map && x.d_m == s.d_m);
    if (!seen) cols.push_back(s);
  }
  return cols;
}

const PaperCell* find(const plan::PaperBenchResult& r, const PaperSetting& s, const std::string& a) {
  for (const auto& c : r.cells)
    if (c.algorithm == a && c.setting.map == s.map && c.setting.uavs == s.uavs && c.setting.d_m == s.d_m &&
        (s.map == "scene" || c.setting.kind == s.kind))
      return &c;
  return nullptr;
}

std::vector<std::string> algorithms_of(const plan::PaperBenchResult& r) {
  std::vector<std::string> a;
  for (const auto& c : r.cells)
    if (std::find(a.begin(), a.end(), c.algorithm) == a.end()) a.push_back(c.algorithm);
  return a;
}

void table_sigma_r(std::ostream& out, const plan::PaperBenchResult& r, int n, MapKind kind,
                   const std::string& title) {
  const auto cols = columns(r, n, kind);
  const auto algos = algorithms_of(r);
  out << "### " << title << "\n\n| n=" << n << " |";
  for (const auto& s : cols) out << " " << label(s) << " sigma | R |";
  out << "\n|---|";
  for (size_t i = 0; i < cols.size(); ++i) out << "---:|---:|";
  out << "\n";
  for (const auto& a : algos) {
    out << "| " << pretty_algorithm(a) << " |";
    for (const auto& s : cols) {
      const PaperCell* c = find(r, s, a);
      double best = -1e300;
      for (const auto& b : algos) best = std::max(best, find(r, s, b)->reward.mean);
      const bool top = c->reward.mean >= best - 1e-9;
      out << " " << fmt("%.1f%%", 100 * c->sigma.mean) << " | " << (top ? "**" : "")
          << fmt("%.1f", c->reward.mean) << (top ? "**" : "") << " ± " << fmt("%.1f", c->reward.std) << " |";
    }
    out << "\n";
  }
  out << "\n";
}

void table_bound_time(std::ostream& out, const plan::PaperBenchResult& r, int n, MapKind kind) {
  const auto cols = columns(r, n, kind);
  const auto algos = algorithms_of(r);
  out << "| n=" << n << " R/bound, ms per plan |";
  for (const auto& s : cols) out << " " << label(s) << " |";
  out << "\n|---|";
  for (size_t i = 0; i < cols.size(); ++i) out << "---:|";
  out << "\n";
  for (const auto& a : algos) {
    out << "| " << pretty_algorithm(a) << " |";
    for (const auto& s : cols) {
      const PaperCell* c = find(r, s, a);
      out << " " << fmt("%.3f", c->bound_ratio.mean) << ", " << fmt("%.3f", c->wall_ms.mean) << " ms |";
    }
    out << "\n";
  }
  out << "\n";
}

void table3(std::ostream& out, const plan::PaperBenchResult& r) {
  const auto algos = algorithms_of(r);
  out << "### Table III: time (s) to accumulate R on the scene (15 m/s, 2 s hover; n=1 d_m=150, n=6 d_m=300)\n\n";
  out << "| | n=1 R=200 | 400 | 600 | 800 | n=6 R=200 | 400 | 600 | 800 |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& a : algos) {
    out << "| " << pretty_algorithm(a) << " |";
    for (int n : {1, 6}) {
      PaperSetting s;
      s.map = "scene";
      s.uavs = n;
      s.d_m = n == 1 ? 150 : 300;
      const PaperCell* c = find(r, s, a);
      for (size_t k = 0; k < plan::table3_targets().size(); ++k) {
        const plan::Stat& st = c->time_to_r[k];
        if (st.count == 0)
          out << " / |";
        else if (st.count < r.trials)
          out << " " << fmt("%.1f", st.mean) << " (" << st.count << "/" << r.trials << ") |";
        else
          out << " " << fmt("%.1f", st.mean) << " |";
      }
    }
    out << "\n";
  }
  out << "\n";
}

// The paper's qualitative claims, checked on these numbers.
void claims(std::ostream& out, const plan::PaperBenchResult& r) {
  const auto algos = algorithms_of(r);
  if (std::find(algos.begin(), algos.end(), "svrec") == algos.end() ||
      std::find(algos.begin(), algos.end(), "zigzag") == algos.end() ||
      std::find(algos.begin(), algos.end(), "greedy") == algos.end())
    return;
  int columns_total = 0, svrec_top = 0;
  double min_ratio_100 = 1e300, max_greedy_sigma_share = 0;
  for (const auto& c : r.cells) {
    if (c.algorithm != "svrec") continue;
    ++columns_total;
    bool top = true;
    for (const auto& a : algos)
      if (a != "svrec" && find(r, c.setting, a)->reward.mean > c.reward.mean + 1e-9) top = false;
    svrec_top += top;
    if (c.setting.map == "100x100")
      min_ratio_100 = std::min(min_ratio_100, c.reward.mean / find(r, c.setting, "zigzag")->reward.mean);
    if (c.setting.map != "scene")
      max_greedy_sigma_share = std::max(max_greedy_sigma_share, find(r, c.setting, "greedy")->sigma.mean /
                                                                    find(r, c.setting, "zigzag")->sigma.mean);
  }
  out << "### Claims\n\n"
      << "- SVReC has the highest mean R in " << svrec_top << " of " << columns_total << " columns.\n"
      << "- Na-Greedy collapses on the random maps: its cover rate is at most "
      << fmt("%.0f%%", 100 * max_greedy_sigma_share) << " of Zig-Zag's in every 50x50 and 100x100 column.\n"
      << "- SVReC / Zig-Zag mean R on 100x100: at least " << fmt("%.2f", min_ratio_100) << ".\n\n";
}

void write_text(const std::string& path, const std::string& text, bool overwrite) {
  AtomicOutput out(path, overwrite);
  write_file_checked(out.temp_path(), text, path);
  out.commit();
}

std::string csv(const plan::PaperBenchResult& r) {
  std::ostringstream s;
  s << "map,kind,rows,cols,uavs,d_m,algorithm,trials,sigma_mean,sigma_std,reward_mean,reward_std,"
       "bound_ratio_mean,bound_ratio_std,wall_ms_mean,wall_ms_std,t200_s,t400_s,t600_s,t800_s\n";
  for (const auto& c : r.cells) {
    const auto& st = c.setting;
    s << st.map << "," << (st.map == "scene" ? "scene" : kind_name(st.kind)) << "," << st.rows << "," << st.cols
      << "," << st.uavs << "," << st.d_m << "," << c.algorithm << "," << c.reward.count << ","
      << fmt("%.6f", c.sigma.mean) << "," << fmt("%.6f", c.sigma.std) << "," << fmt("%.3f", c.reward.mean) << ","
      << fmt("%.3f", c.reward.std) << "," << fmt("%.6f", c.bound_ratio.mean) << ","
      << fmt("%.6f", c.bound_ratio.std) << "," << fmt("%.4f", c.wall_ms.mean) << "," << fmt("%.4f", c.wall_ms.std);
    for (size_t k = 0; k < 4; ++k)
      s << "," << (k < c.time_to_r.size() && c.time_to_r[k].count ? fmt("%.2f", c.time_to_r[k].mean) : "");
    s << "\n";
  }
  return s.str();
}

std::string json(const plan::PaperBenchResult& r, const plan::PaperBenchOptions& o) {
  CPLJSONObject root;
  root.Add("trials", r.trials);
  root.Add("seed", static_cast<GInt64>(o.seed));
  root.Add("r_th", o.planner.r_th);
  root.Add("box", o.planner.box);
  root.Add("order", o.planner.order == plan::FleetOrder::RoundRobin ? "round-robin" : "sequential");
  root.Add("seconds", r.seconds);
  CPLJSONArray cells;
  auto stat = [](const plan::Stat& s) {
    CPLJSONObject x;
    x.Add("mean", s.mean);
    x.Add("std", s.std);
    x.Add("count", s.count);
    return x;
  };
  for (const auto& c : r.cells) {
    CPLJSONObject x;
    x.Add("map", c.setting.map);
    x.Add("kind", c.setting.map == "scene" ? "scene" : kind_name(c.setting.kind));
    x.Add("rows", c.setting.rows);
    x.Add("cols", c.setting.cols);
    x.Add("uavs", c.setting.uavs);
    x.Add("d_m", c.setting.d_m);
    x.Add("algorithm", c.algorithm);
    x.Add("sigma", stat(c.sigma));
    x.Add("reward", stat(c.reward));
    x.Add("bound_ratio", stat(c.bound_ratio));
    x.Add("wall_ms", stat(c.wall_ms));
    if (!c.time_to_r.empty()) {
      CPLJSONObject t;
      for (size_t k = 0; k < c.time_to_r.size(); ++k)
        t.Add(std::to_string(int(plan::table3_targets()[k])), stat(c.time_to_r[k]));
      x.Add("time_to_reward_s", t);
    }
    cells.Add(x);
  }
  root.Add("cells", cells);
  return root.Format(CPLJSONObject::PrettyFormat::Pretty) + "\n";
}

plan::HeatGraph scene_from_raster(const std::string& path) {
  geo::HeatReadOptions ro;
  const geo::HeatRaster h = geo::read_heat_raster(path, ro);
  constexpr int kRows = 19, kCols = 20;
  if (h.grid.rows < kRows || h.grid.cols < kCols)
    fail(ExitCode::Data, path, "scene must be at least 19 x 20 cells (it is " +
                                            std::to_string(h.grid.rows) + " x " + std::to_string(h.grid.cols) + ")");
  const int r0 = (h.grid.rows - kRows) / 2, c0 = (h.grid.cols - kCols) / 2;
  std::vector<float> crop;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) crop.push_back(h.heat[size_t(r0 + r) * h.grid.cols + c0 + c]);
  return plan::HeatGraph(kRows, kCols, crop);
}

void print_sweep(std::ostream& out, const std::vector<plan::SweepPoint>& pts) {
  out << "### SVReC parameter study: mean R / bound over every column (n=1 and n=6, scene and both random kinds)\n\n";
  for (auto order : {plan::FleetOrder::RoundRobin, plan::FleetOrder::Sequential}) {
    out << "order " << (order == plan::FleetOrder::RoundRobin ? "round-robin" : "sequential") << "\n\n| r_th \\ box |";
    std::vector<int> boxes;
    std::vector<double> rths;
    for (const auto& p : pts)
      if (p.algorithm == "svrec") {
        if (std::find(boxes.begin(), boxes.end(), p.box) == boxes.end()) boxes.push_back(p.box);
        if (std::find(rths.begin(), rths.end(), p.r_th) == rths.end()) rths.push_back(p.r_th);
      }
    for (int b : boxes) out << " " << b << " |";
    out << "\n|---|";
    for (size_t i = 0; i < boxes.size(); ++i) out << "---:|";
    out << "\n";
    for (double t : rths) {
      out << "| " << fmt("%g", t) << " |";
      for (int b : boxes)
        for (const auto& p : pts)
          if (p.algorithm == "svrec" && p.order == order && p.r_th == t && p.box == b)
            out << " " << fmt("%.4f", p.mean_bound_ratio) << " |";
      out << "\n";
    }
    out << "\n";
  }
  out << "### Fleet order per algorithm (mean R, n=6 columns; svrec at its defaults)\n\n| algorithm | round-robin | sequential |\n|---|---:|---:|\n";
  std::map<std::string, std::pair<double, double>> by;
  for (const auto& p : pts) {
    if (p.algorithm == "svrec" && !(p.r_th == plan::PlannerOptions{}.r_th && p.box == plan::PlannerOptions{}.box))
      continue;
    auto& e = by[p.algorithm];
    (p.order == plan::FleetOrder::RoundRobin ? e.first : e.second) = p.mean_reward_n6;
  }
  for (const auto& [a, e] : by) out << "| " << pretty_algorithm(a) << " | " << fmt("%.1f", e.first) << " | " << fmt("%.1f", e.second) << " |\n";
  out << "\n";
}

}  // namespace

int bench_paper_command(int argc, char** argv) {
  CommonOptions common;
  plan::PaperBenchOptions o;
  std::string out_dir, scene, order = "sequential";
  std::vector<std::string> algorithms;
  std::string time_limit = "2s";
  bool sweep = false;
  po::options_description desc("Options");
  desc.add_options()
      ("output,o", po::value(&out_dir), "folder for paper.csv and paper.json (created if missing)");
  add_trials_option(desc, o.trials, "trials per column (new random map and start cells each)");
  add_seed_option(desc, o.seed, "base seed of maps and start cells");
  desc.add_options()
      ("scene", po::value(&scene), "heat raster whose centre 19 x 20 cells replace the stand-in scene");
  add_algorithm_option(desc, po::value(&algorithms)->composing(), "planner to include (repeatable): " + plan::planner_list() + "; default the paper's: " + plan::paper_planner_list());
  add_svrec_options(desc, o.planner);
  add_order_option(desc, order);
  add_return_option(desc, o.return_variants, "also every algorithm with each UAV returning to its start");
  add_time_limit_option(desc, time_limit, "time per plan of anytime planners such as best (default 2s)");
  desc.add_options()
      ("sweep", po::bool_switch(&sweep), "also run the r_th / box / order study behind the defaults");
  add_common_options(desc, common);
  po::positional_options_description pos;
  ParsedArgs args = parse("bench paper", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("bench paper", "[-o DIR] [--trials N] [--seed S] [--scene HEAT.tif] [--return] [--time-limit T] [--sweep]",
               "Reproduces the paper's Tables I, II and III (markdown on stdout).", desc);
    return 0;
  }
  o.planner.order = order_option(order);
  if (!algorithms.empty()) o.algorithms = algorithms;
  finish_search_options(o.planner, args.vm, time_limit, -1);
  plan::validate(o);  // before the scene is read
  if (!scene.empty()) o.scene = scene_from_raster(scene);
  std::vector<std::string> targets;
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (!std::filesystem::is_directory(out_dir, ec))
      fail(ExitCode::Output, out_dir, "cannot create the output folder");
    for (const char* f : {"/paper.csv", "/paper.json"}) {
      targets.push_back(out_dir + f);
      check_writable_target(targets.back(), common.overwrite);
    }
  }

  const ProgressFn progress = make_progress(common);
  const plan::PaperBenchResult r = plan::run_paper_bench(o, sweep ? scaled(progress, 0, 0.3) : progress);
  std::ostringstream md;
  md << "## heatcover bench paper (" << r.trials << " trials, seed " << o.seed << ", r_th " << o.planner.r_th
     << ", box " << o.planner.box << ", " << (o.planner.order == plan::FleetOrder::RoundRobin ? "round-robin" : "sequential")
     << "; scene: " << (scene.empty() ? "stand-in (clustered, 19x20, seed 2022)" : scene) << ")\n\n"
     << "Cells: mean cover rate sigma and mean R ± sample std over the trials; bold = highest mean R.\n\n";
  table_sigma_r(md, r, 1, MapKind::Independent, "Table I (n = 1), random maps: independent cells");
  table_sigma_r(md, r, 1, MapKind::Clustered, "Table I (n = 1), random maps: clustered");
  table_sigma_r(md, r, 6, MapKind::Independent, "Table II (n = 6, each UAV d_m / 6), random maps: independent cells");
  table_sigma_r(md, r, 6, MapKind::Clustered, "Table II (n = 6, each UAV d_m / 6), random maps: clustered");
  table3(md, r);
  md << "### R / upper bound and wall time per plan\n\n";
  for (int n : {1, 6})
    for (MapKind k : {MapKind::Independent, MapKind::Clustered}) table_bound_time(md, r, n, k);
  claims(md, r);
  if (sweep) {
    const auto pts = plan::run_parameter_sweep(o, scaled(progress, 0.3, 1.0));
    print_sweep(md, pts);
  }
  std::cout << md.str() << std::flush;
  if (!out_dir.empty()) {
    write_text(targets[0], csv(r), common.overwrite);
    write_text(targets[1], json(r, o), common.overwrite);
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "%zu cells, %d trials each, %.1f s", r.cells.size(), r.trials, r.seconds);
  log_info(buf);
  return 0;
}

}  // namespace heatcover::cli
