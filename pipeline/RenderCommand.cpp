#include "pipeline/Commands.hpp"

#include "core/Error.hpp"

namespace heatcover::cli {

// Not written yet: replaced by the real command.
int render_command(int, char**) {
  fail(ExitCode::Internal, "render", "", "command not available in this build");
}

}  // namespace heatcover::cli
