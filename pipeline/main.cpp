// heatcover: one try block that maps library errors to the exit codes of the README.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "core/AtomicOutput.hpp"
#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/OutputBatch.hpp"
#include "core/Version.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

using namespace heatcover;

namespace {
void usage(std::FILE* out) {
  std::fprintf(out, "Usage: heatcover <command> [options]  (heatcover <command> --help)\n\nCommands:\n");
  for (const auto& c : cli::commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\nCommon options: -q, --progress, --overwrite, -of FORMAT, -co NAME=VALUE,\n"
               "  --config KEY VALUE, --config-file FILE, --help. heatcover --version.\n");
}
}  // namespace

int main(int argc, char** argv) {
  install_cancel_handlers();
  cli::set_command_line(argc, argv);
  if (argc < 2) {
    usage(stderr);
    return static_cast<int>(ExitCode::Usage);
  }
  const std::string cmd = argv[1];
  if (cmd == "--version" || cmd == "version") {
    // The release and the commit; outputs carry both as version_string() ("0.1.0+ebb4ce0").
    const std::string commit = heatcover::commit();
    std::printf("heatcover %s (commit %s)\n", heatcover::release(),
                commit.empty() ? "unknown: built outside a git checkout" : commit.c_str());
    return 0;
  }
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(stdout);
    return 0;
  }
  for (const auto& c : cli::commands()) {
    if (cmd != c.name) continue;
    try {
      const ScopedStage stage(c.name);  // what the command's errors and log lines are named by
      // The command's outputs appear together when it returns, or none of them when it throws.
      OutputBatch batch;
      const int status = c.run(argc - 1, argv + 1);
      batch.commit();
      return status;
    } catch (const Error& e) {
      remove_pending_temporaries();
      std::fprintf(stderr, "ERROR: %s\n", e.what());
      return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
      remove_pending_temporaries();
      std::fprintf(stderr, "ERROR: %s: out of memory\n", c.name);
      return static_cast<int>(ExitCode::Internal);
    } catch (const std::exception& e) {
      remove_pending_temporaries();
      std::string msg = e.what();
      for (auto& ch : msg)
        if (ch == '\n') ch = ' ';
      std::fprintf(stderr, "ERROR: %s: internal error: %s\n", c.name, msg.c_str());
      return static_cast<int>(ExitCode::Internal);
    }
  }
  std::fprintf(stderr, "ERROR: heatcover: unknown command '%s' (heatcover --help lists them)\n", cmd.c_str());
  return static_cast<int>(ExitCode::Usage);
}
