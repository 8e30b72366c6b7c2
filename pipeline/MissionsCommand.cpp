#include "pipeline/Commands.hpp"

#include "core/Error.hpp"

namespace heatcover::cli {

// Not written yet: replaced by the real command.
int missions_command(int, char**) {
  fail(ExitCode::Internal, "missions", "", "command not available in this build");
}

}  // namespace heatcover::cli
