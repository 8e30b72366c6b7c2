#include "pipeline/Commands.hpp"

#include "core/Error.hpp"

namespace heatcover::cli {

// Not written yet: replaced by the real command.
int classify_command(int, char**) {
  fail(ExitCode::Internal, "classify", "", "command not available in this build");
}

}  // namespace heatcover::cli
