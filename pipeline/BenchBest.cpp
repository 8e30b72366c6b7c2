// heatcover bench best: the optimiser against SVReC on seeded random and clustered maps
// (plan/RandomMaps.hpp) with the paper's budgets, the same start cells for both, and the
// optimiser started from SVReC's plan. Prints mean R of each, the mean and the smallest
// per-map ratio, and wall times (markdown).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "core/Units.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/PlannerOptionsCheck.hpp"
#include "plan/RandomMaps.hpp"

namespace heatcover::cli {

int bench_best_command(int argc, char** argv) {
  CommonOptions common;
  int trials = 3;
  std::string time_limit = "2s", sizes_text = "50,100,300", kinds_text = "random,clustered", fleets_text = "1,6";
  uint64_t seed = 1;
  bool ret = false;
  long iterations = -1;
  std::string threads;
  long exchange_every = 0;
  bool async = false;
  po::options_description desc("Options");
  add_trials_option(desc, trials, "maps per row (new map and start cells each)");
  add_map_options(desc, sizes_text, kinds_text, "map sides, comma-separated",
                  "map kinds: random, clustered, continuous (uniform heat)");
  desc.add_options()
      ("fleets", po::value(&fleets_text)->default_value(fleets_text), "fleet sizes: 1, 6 (the paper's)");
  add_time_limit_option(desc, time_limit, "optimiser time per plan (default 2s)");
  add_iterations_option(desc, iterations, "optimiser iterations per plan instead (reproducible; with --threads N, steps of N perturbations)");
  add_seed_option(desc, seed, "base seed of maps and start cells");
  add_threads_option(desc, threads);
  add_exchange_every_option(desc, exchange_every);
  desc.add_options()("async", po::bool_switch(&async),
                     "with --iterations N and --threads T > 1: the asynchronous proposals a time limit alone runs, "
                     "N x T perturbations in all, not reproducible (tuning)");
  add_return_option(desc, ret, "every UAV returns to its start (both planners)");
  add_common_options(desc, common);
  po::positional_options_description pos;
  ParsedArgs args = parse("bench best", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("bench best", "[--trials N] [--sizes 50,100,300] [--time-limit T] [--threads N] [--return]",
               "Compares --algorithm best with SVReC on random and clustered maps with the paper's budgets.", desc);
    return 0;
  }
  if (trials < 1) fail(ExitCode::Usage, "", "--trials must be at least 1");
  std::vector<int> sizes;
  {
    std::stringstream ss(sizes_text);
    std::string t;
    while (std::getline(ss, t, ',')) {
      const double v = parse_number(t, "sizes");
      if (v < 10 || v > 2000) fail(ExitCode::Usage, "", "--sizes: each side must be in [10, 2000]");
      sizes.push_back(int(v));
    }
  }
  std::vector<plan::MapKind> kinds;
  {
    std::stringstream ss(kinds_text);
    std::string t;
    while (std::getline(ss, t, ',')) {
      if (t == "random") kinds.push_back(plan::MapKind::Independent);
      else if (t == "clustered") kinds.push_back(plan::MapKind::Clustered);
      else if (t == "continuous") kinds.push_back(plan::MapKind::Continuous);
      else fail(ExitCode::Usage, "", "--kinds: unknown map kind '" + t + "' (random, clustered, continuous)");
    }
  }
  std::vector<int> fleets;
  {
    std::stringstream ss(fleets_text);
    std::string t;
    while (std::getline(ss, t, ',')) {
      const double v = parse_number(t, "fleets");
      if (v != 1 && v != 6) fail(ExitCode::Usage, "", "--fleets: the paper's budgets exist for 1 and 6 UAVs");
      fleets.push_back(int(v));
    }
  }
  plan::PlannerOptions o;
  finish_search_options(o, args.vm, time_limit, iterations);
  o.threads = threads_option(args.vm, threads);
  o.exchange_every = exchange_every;
  o.async_proposals = async;
  plan::validate(o, "best");  // bench best runs the optimiser
  // The paper's budgets (Tables I and II): 50 x 50 and 100 x 100 as published; larger
  // maps use the 100 x 100 budgets.
  auto budgets = [](int size, int n) -> std::vector<double> {
    if (size <= 50) return n == 1 ? std::vector<double>{250, 550} : std::vector<double>{450, 1050};
    return n == 1 ? std::vector<double>{1100, 2100} : std::vector<double>{1800, 4200};
  };
  using Clock = std::chrono::steady_clock;
  std::cout << "| map | kind | n | d_m | SVReC R | start R | best R | mean ratio | min ratio | best s | iterations |\n"
               "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  double all_sv = 0, all_best = 0, all_min = 1e300;
  double all_search_s = 0, all_perturbations = 0;  // the searches' own time and perturbations
  int rows = 0;
  for (int size : sizes)
    for (auto kind : kinds)
      for (int n : fleets)
        for (double d_m : budgets(size, n)) {
          double sv_sum = 0, best_sum = 0, ratio_sum = 0, ratio_min = 1e300, secs = 0;
          long iters = 0;
          double start_sum = 0;
          for (int t = 0; t < trials; ++t) {
            if (cancel_requested()) fail(ExitCode::Interrupted, "", "interrupted");
            const uint64_t s = seed * 1000003ULL + uint64_t(size) * 101 + uint64_t(t);
            const plan::HeatGraph g = plan::random_heat_graph(size, size, kind, s);
            plan::Fleet f;
            for (const auto& c : plan::random_start_cells(g, n, s + 7)) {
              plan::Uav u;
              u.start = c;
              u.budget.max_length_cells = d_m / n;
              u.return_to_start = ret;
              f.uavs.push_back(u);
            }
            o.seed = s;
            const plan::Plan sv = plan::make_planner("svrec")->plan(g, f, o, no_progress());
            // As --algorithm best does: the better of SVReC and the look-ahead walk, then
            // the search in what is left of the time limit.
            const auto t0 = Clock::now();
            const plan::Plan start = plan::best_starting_plan(g, f, o);
            plan::PlannerOptions rest = o;
            if (rest.time_limit_s > 0)
              rest.time_limit_s =
                  std::max(0.01, rest.time_limit_s - std::chrono::duration<double>(Clock::now() - t0).count());
            plan::BestStats stats;
            const plan::Plan best = plan::plan_best(g, f, rest, no_progress(), start, &stats);
            start_sum += plan::compute_metrics(g, f, start).total_reward;
            iters += stats.iterations;
            all_perturbations += double(stats.iterations);
            all_search_s += stats.seconds;
            secs += std::chrono::duration<double>(Clock::now() - t0).count();
            if (!plan::check_plan(g, f, best).empty())
              fail(ExitCode::Internal, "", "best made an invalid plan: " + plan::check_plan(g, f, best)[0]);
            const double r_sv = plan::compute_metrics(g, f, sv).total_reward;
            const double r_best = plan::compute_metrics(g, f, best).total_reward;
            sv_sum += r_sv;
            best_sum += r_best;
            const double ratio = r_sv > 0 ? r_best / r_sv : 1.0;
            ratio_sum += ratio;
            ratio_min = std::min(ratio_min, ratio);
          }
          char buf[256];
          std::snprintf(buf, sizeof buf, "| %dx%d | %s | %d | %g | %.1f | %.1f | %.1f | %.3f | %.3f | %.2f | %ld |\n", size, size,
                        kind == plan::MapKind::Independent ? "random" : kind == plan::MapKind::Clustered ? "clustered" : "continuous", n, d_m, sv_sum / trials,
                        start_sum / trials, best_sum / trials, ratio_sum / trials, ratio_min, secs / trials, iters / trials);
          std::cout << buf << std::flush;
          all_sv += sv_sum;
          all_best += best_sum;
          all_min = std::min(all_min, ratio_min);
          ++rows;
        }
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "\nAll %d rows: total R best / SVReC = %.3f, smallest per-map ratio %.3f; mean best R per map %.1f "
                "(%d thread%s, %s)\n",
                rows, all_best / std::max(1.0, all_sv), all_min, all_best / std::max(1, rows * trials), o.threads,
                o.threads == 1 ? "" : "s",
                o.max_iterations >= 0 ? (std::to_string(o.max_iterations) + (o.threads > 1 && o.exchange_every <= 0 ? (async ? " x threads perturbations, asynchronous" : " steps") : " iterations per thread")).c_str()
                                      : (std::to_string(o.time_limit_s) + " s per plan").c_str());
  std::cout << buf;
  std::snprintf(buf, sizeof buf, "Search: %.0f perturbations in %.1f s, %.0f per second per thread\n", all_perturbations,
                all_search_s, all_perturbations / std::max(1e-9, all_search_s) / std::max(1, o.threads));
  std::cout << buf;
  return 0;
}

}  // namespace heatcover::cli
