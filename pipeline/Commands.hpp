#pragma once
// The subcommands. Each lives in its own <Name>Command.cpp, parses its options into the
// library's typed options struct and calls one library function. Returns the exit status.
#include <string>
#include <vector>

namespace heatcover::cli {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

int info_command(int argc, char** argv);
int tile_command(int argc, char** argv);
int classify_command(int argc, char** argv);
int plan_command(int argc, char** argv);
int export_command(int argc, char** argv);
int render_command(int argc, char** argv);
int run_command(int argc, char** argv);
int missions_command(int argc, char** argv);
int bench_command(int argc, char** argv);

const std::vector<Command>& commands();

}  // namespace heatcover::cli
