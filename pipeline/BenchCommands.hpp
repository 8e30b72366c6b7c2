#pragma once
// The `heatcover bench` subcommands, one function each (argv[0] = the benchmark name).
namespace heatcover::cli {

int bench_paper_command(int argc, char** argv);  // BenchPaper.cpp
int bench_speed_command(int argc, char** argv);  // BenchSpeed.cpp
int bench_top_command(int argc, char** argv);    // BenchTop.cpp
int bench_best_command(int argc, char** argv);   // BenchBest.cpp
int bench_sorties_command(int argc, char** argv);  // BenchSorties.cpp

}  // namespace heatcover::cli
