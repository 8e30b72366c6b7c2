// heatcover bench <subcommand>: dispatches to one function per benchmark (each in its own
// Bench<Name>.cpp).
#include <cstring>
#include <iostream>
#include <string>

#include "core/Error.hpp"
#include "pipeline/BenchCommands.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {
namespace {

struct BenchSub {
  const char* name;
  const char* summary;
  CommandFn run;
};

const BenchSub kSubs[] = {
    {"paper", "the paper's Tables I, II and III (planners on the scene and random maps)", bench_paper_command},
    {"top", "Chao team orienteering instances through the best optimiser (score, BKS, gap)", bench_top_command},
    {"best", "the optimiser (--algorithm best) against SVReC on random and clustered maps", bench_best_command},
    {"sorties", "--sorties K planned together against K single sorties one after another", bench_sorties_command},
    {"speed", "planner speed on large maps (SVReC 100x100 / 6 UAVs, 1000x1000 / 20 UAVs)", bench_speed_command},
};

void list(std::ostream& out) {
  out << "Usage: heatcover bench <benchmark> [options]  (heatcover bench <benchmark> --help)\n\nBenchmarks:\n";
  for (const auto& s : kSubs) out << "  " << s.name << std::string(8 - std::strlen(s.name), ' ') << s.summary << "\n";
}

}  // namespace

int bench_command(int argc, char** argv) {
  if (argc < 2) {
    list(std::cerr);
    return static_cast<int>(ExitCode::Usage);
  }
  const std::string sub = argv[1];
  if (sub == "--help" || sub == "-h") {
    list(std::cout);
    return 0;
  }
  for (const auto& s : kSubs)
    if (sub == s.name) return s.run(argc - 1, argv + 1);
  std::string known;
  for (const auto& s : kSubs) known += (known.empty() ? "" : ", ") + std::string(s.name);
  fail(ExitCode::Usage, "", "unknown benchmark '" + sub + "' (known: " + known + ")");
}

}  // namespace heatcover::cli
