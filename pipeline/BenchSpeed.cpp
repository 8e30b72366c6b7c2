// heatcover bench speed: planner wall time on large maps (the speed targets).
#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/Error.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/Metrics.hpp"
#include "plan/PaperBench.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/RandomMaps.hpp"

namespace heatcover::cli {

int bench_speed_command(int argc, char** argv) {
  CommonOptions common;
  int reps = 20;
  std::vector<std::string> algorithms;
  po::options_description desc("Options");
  desc.add_options()
      ("reps", po::value(&reps)->default_value(20), "repetitions of the 100 x 100 case");
  add_algorithm_option(desc, po::value(&algorithms)->composing(), "planner (repeatable): " + plan::planner_list() + "; default the paper's: " + plan::paper_planner_list());
  add_common_options(desc, common);
  po::positional_options_description pos;
  ParsedArgs args = parse("bench speed", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("bench speed", "[--reps N] [--algorithm A]...",
               "Times planners in-process: 100 x 100 with 6 UAVs of d_m 4200/6, and 1000 x 1000 with 20 UAVs of 2000 cells.",
               desc);
    return 0;
  }
  if (reps < 1) fail(ExitCode::Usage, "", "--reps must be at least 1");
  if (algorithms.empty()) algorithms = plan::paper_planner_names();
  using Clock = std::chrono::steady_clock;
  std::cout << "| algorithm | map | UAVs x d_m | plans | median ms | max ms | mean R |\n|---|---|---|---:|---:|---:|---:|\n";
  struct Case {
    int size, uavs;
    double d_each;
    int reps;
  };
  const Case cases[] = {{100, 6, 4200.0 / 6, reps}, {1000, 20, 2000, std::max(1, reps / 10)}};
  for (const auto& a : algorithms) {
    auto planner = plan::make_planner(a);
    for (const Case& c : cases) {
      std::vector<double> ms;
      double r = 0;
      for (int t = 0; t < c.reps; ++t) {
        const plan::HeatGraph g = plan::random_heat_graph(c.size, c.size, plan::MapKind::Clustered, 100 + t);
        plan::Fleet f;
        for (const auto& s : plan::random_start_cells(g, c.uavs, 7 + t)) {
          plan::Uav u;
          u.start = s;
          u.budget.max_length_cells = c.d_each;
          f.uavs.push_back(u);
        }
        const auto t0 = Clock::now();
        const plan::Plan p = planner->plan(g, f, {}, no_progress());
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        r += plan::compute_metrics(g, f, p).total_reward;
      }
      std::sort(ms.begin(), ms.end());
      char buf[200];
      std::snprintf(buf, sizeof buf, "| %s | %dx%d clustered | %d x %.0f | %zu | %.2f | %.2f | %.0f |\n", a.c_str(),
                    c.size, c.size, c.uavs, c.d_each, ms.size(), ms[ms.size() / 2], ms.back(), r / c.reps);
      std::cout << buf;
    }
  }
  return 0;
}

}  // namespace heatcover::cli
