// heatcover bench top FILE|DIR...: Chao's team orienteering instances through the same
// optimiser as `--algorithm best` (plan/Top.hpp), with per-instance score, best-known
// score and gap, a summary per set, and optionally every route as point indices (--json)
// so that an independent checker can recompute lengths and scores.
#include <cpl_json.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Threads.hpp"
#include "core/Units.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/PlannerOptionsCheck.hpp"
#include "plan/Top.hpp"

namespace heatcover::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> instance_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> here;
      for (const auto& e : fs::directory_iterator(in, ec))
        if (e.is_regular_file() && e.path().extension() == ".txt" && e.path().filename().string()[0] == 'p')
          here.push_back(e.path().string());
      if (here.empty()) fail(ExitCode::Input, in, "no TOP instance files (p*.txt) in this folder");
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    } else if (fs::is_regular_file(in, ec)) {
      files.push_back(in);
    } else {
      fail(ExitCode::Input, in, "no such file or folder");
    }
  }
  return files;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "p4.2.a" -> "p4" (the set).
std::string set_of(const std::string& name) { return name.substr(0, name.find('.')); }

struct Row {
  std::string file;
  plan::TopInstance inst;
  plan::TopResult result;
  bool has_bks = false;
  double bks = 0;
  double gap_pct = 0;
  bool feasible = true;
};

}  // namespace

int bench_top_command(int argc, char** argv) {
  CommonOptions common;
  std::vector<std::string> inputs;
  std::string bks_path, json_path, deprecated_json, time_limit = "2s";
  long iterations = -1;
  uint64_t seed = 1;
  std::string threads;
  long exchange_every = 0;
  std::string distances = "euclidean";
  po::options_description desc("Options");
  desc.add_options()
      ("input", po::value(&inputs)->composing(), "Chao TOP instance files or folders of them (p*.txt)")
      ("bks", po::value(&bks_path), "best-known scores: chaoResults.txt (name score) or chao_top_bks.csv")
      ("distances", po::value(&distances),
       "euclidean (the default: exact lengths; the convention of chao_top_bks.csv for all but a few instances) "
       "or truncated (every distance truncated to one decimal, the convention of a few listed scores such as "
       "p5.3.e's 110; most listed scores are then exceeded)")
      ("output,o", po::value(&json_path), "write every instance's routes (point indices) and scores to this JSON file");
  // The old spelling `--json FILE` still parses, with a warning: everywhere else --json is a
  // switch that prints JSON on stdout (missions --json).
  po::options_description hidden;
  hidden.add_options()("json", po::value(&deprecated_json));
  add_time_limit_option(desc, time_limit, "time per instance (default 2s)");
  add_iterations_option(desc, iterations, "iterations per instance (per thread) instead of a time limit (reproducible)");
  add_seed_option(desc, seed, "seed of the search");
  add_threads_option(desc, threads);
  add_exchange_every_option(desc, exchange_every);
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("input", -1);
  po::options_description visible_and_hidden;
  visible_and_hidden.add(desc).add(hidden);
  ParsedArgs args = parse("bench top", argc, argv, visible_and_hidden, pos, common);
  if (args.help) {
    print_help("bench top", "FILE|DIR... [--bks FILE] [--distances euclidean|truncated] [--time-limit T] [--threads N] [-o OUT.json]",
               "Solves Chao team orienteering instances with the optimiser behind --algorithm best and "
               "prints score, best-known score and gap per instance and per set (markdown).",
               desc);
    return 0;
  }
  if (inputs.empty()) fail(ExitCode::Usage, "", "no instance given (heatcover bench top FILE|DIR...)");
  if (!deprecated_json.empty()) {
    if (!json_path.empty()) fail(ExitCode::Usage, "", "give the JSON file once, with -o (--json FILE is its old name)");
    log_warning("--json FILE is deprecated here: write the file with -o FILE (--json is a switch "
                "that prints JSON on stdout elsewhere, as in missions --json)");
    json_path = deprecated_json;
  }
  // plan's rules for the search options (the optimiser behind --algorithm best).
  plan::PlannerOptions search;
  finish_search_options(search, args.vm, time_limit, iterations);
  search.threads = threads_option(args.vm, threads);
  search.exchange_every = exchange_every;
  plan::validate(search, "best");
  plan::OrienteeringOptions o;
  o.seed = seed;
  o.time_limit_s = search.time_limit_s;
  o.max_iterations = search.max_iterations;
  o.keep_going = [](double) { return !cancel_requested(); };
  o.threads = search.threads;
  o.exchange_every = search.exchange_every;
  if (distances != "euclidean" && distances != "truncated")
    fail(ExitCode::Usage, "", "--distances must be euclidean or truncated, not '" + distances + "'");

  const std::vector<std::string> files = instance_files(inputs);
  std::map<std::string, double> bks;
  if (!bks_path.empty()) bks = plan::read_top_bks(bks_path);
  if (!json_path.empty()) check_writable_target(json_path, common.overwrite);

  std::vector<Row> rows;
  std::cout << "| instance | m | tmax | score | BKS | gap % | s | iterations |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& f : files) {
    if (cancel_requested()) fail(ExitCode::Interrupted, "", "interrupted");
    Row r;
    r.file = f;
    r.inst = plan::read_top_instance(f);
    r.inst.truncated_distances = distances == "truncated";
    r.result = plan::solve_top(r.inst, o);
    // Independent feasibility: lengths recomputed from the points, scores counted once.
    std::vector<uint8_t> seen(r.inst.points.size(), 0);
    double score = 0;
    for (size_t k = 0; k < r.result.routes.size(); ++k) {
      const auto& route = r.result.routes[k];
      for (int i : route) {
        if (i <= 0 || i + 1 >= int(r.inst.points.size()) || seen[i]) r.feasible = false;
        else seen[i] = 1, score += r.inst.points[i].score;
      }
      if (!route.empty() && plan::top_route_length(r.inst, route) > r.inst.tmax + 1e-6) r.feasible = false;
    }
    if (std::abs(score - r.result.score) > 1e-6) r.feasible = false;
    auto it = bks.find(r.inst.name);
    if (it != bks.end()) {
      r.has_bks = true;
      r.bks = it->second;
      r.gap_pct = r.bks > 0 ? 100.0 * (r.bks - r.result.score) / r.bks : 0.0;
    }
    std::cout << "| " << r.inst.name << (r.feasible ? "" : " (INFEASIBLE)") << " | " << r.inst.vehicles << " | "
              << fmt("%g", r.inst.tmax) << " | " << fmt("%g", r.result.score) << " | "
              << (r.has_bks ? fmt("%g", r.bks) : "") << " | " << (r.has_bks ? fmt("%.2f", r.gap_pct) : "") << " | "
              << fmt("%.2f", r.result.stats.seconds) << " | " << r.result.stats.iterations << " |\n"
              << std::flush;
    rows.push_back(std::move(r));
  }

  // Summary per set.
  struct Sum {
    int n = 0, with_bks = 0, within1 = 0, within2 = 0, at_bks = 0, infeasible = 0;
    double gap = 0, max_gap = 0, seconds = 0;
  };
  std::map<std::string, Sum> sets;
  Sum all;
  for (const auto& r : rows) {
    for (Sum* s : {&sets[set_of(r.inst.name)], &all}) {
      ++s->n;
      s->seconds += r.result.stats.seconds;
      s->infeasible += r.feasible ? 0 : 1;
      if (!r.has_bks) continue;
      ++s->with_bks;
      s->gap += r.gap_pct;
      s->max_gap = std::max(s->max_gap, r.gap_pct);
      s->within1 += r.gap_pct <= 1.0 + 1e-9;
      s->within2 += r.gap_pct <= 2.0 + 1e-9;
      s->at_bks += r.gap_pct <= 1e-9;
    }
  }
  std::cout << "\n| set | instances | mean gap % | max gap % | at BKS | within 1% | within 2% | mean s | infeasible |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto line = [&](const std::string& name, const Sum& s) {
    const double wb = std::max(1, s.with_bks);
    std::cout << "| " << name << " | " << s.n << " | " << (s.with_bks ? fmt("%.3f", s.gap / wb) : "") << " | "
              << (s.with_bks ? fmt("%.2f", s.max_gap) : "") << " | " << s.at_bks << " | "
              << (s.with_bks ? fmt("%.1f%%", 100.0 * s.within1 / wb) : "") << " | "
              << (s.with_bks ? fmt("%.1f%%", 100.0 * s.within2 / wb) : "") << " | "
              << fmt("%.2f", s.seconds / std::max(1, s.n)) << " | " << s.infeasible << " |\n";
  };
  for (const auto& [name, s] : sets) line(name, s);
  if (sets.size() > 1) line("all", all);
  std::cout << "\nDistances: "
            << (distances == "truncated"
                    ? "truncated to one decimal (most best-known scores of chao_top_bks.csv are Euclidean: "
                      "scores above them show as negative gaps)"
                    : "Euclidean (--distances truncated: to one decimal)")
            << "\n";

  if (!json_path.empty()) {
    CPLJSONObject root;
    root.Add("time_limit_s", o.time_limit_s);
    root.Add("max_iterations", static_cast<GInt64>(o.max_iterations));
    root.Add("seed", static_cast<GInt64>(seed));
    root.Add("threads", o.threads);
    root.Add("distances", distances);
    CPLJSONArray list;
    for (const auto& r : rows) {
      CPLJSONObject x;
      x.Add("name", r.inst.name);
      x.Add("file", r.file);
      x.Add("vehicles", r.inst.vehicles);
      x.Add("tmax", r.inst.tmax);
      x.Add("score", r.result.score);
      if (r.has_bks) {
        x.Add("bks", r.bks);
        x.Add("gap_pct", r.gap_pct);
      }
      x.Add("seconds", r.result.stats.seconds);
      x.Add("iterations", static_cast<GInt64>(r.result.stats.iterations));
      x.Add("feasible", r.feasible);
      CPLJSONArray routes, lengths;
      for (size_t k = 0; k < r.result.routes.size(); ++k) {
        CPLJSONArray route;
        for (int i : r.result.routes[k]) route.Add(i);
        routes.Add(route);
        lengths.Add(r.result.lengths[k]);
      }
      x.Add("routes", routes);  // 0-based point indices in file order, start and end omitted
      x.Add("lengths", lengths);
      list.Add(x);
    }
    root.Add("instances", list);
    AtomicOutput out(json_path, common.overwrite);
    write_file_checked(out.temp_path(), root.Format(CPLJSONObject::PrettyFormat::Pretty) + "\n", json_path);
    out.commit();
  }
  int infeasible = all.infeasible;
  if (infeasible) log_warning(std::to_string(infeasible) + " instance(s) with an infeasible solution");
  return infeasible ? static_cast<int>(ExitCode::Internal) : 0;
}

}  // namespace heatcover::cli
