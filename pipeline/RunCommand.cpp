#include "pipeline/Commands.hpp"

#include "core/Error.hpp"

namespace heatcover::cli {

// Not written yet: replaced by the real command.
int run_command(int, char**) {
  fail(ExitCode::Internal, "run", "", "command not available in this build");
}

}  // namespace heatcover::cli
