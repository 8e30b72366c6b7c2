#include "pipeline/Commands.hpp"

#include "core/Error.hpp"

namespace heatcover::cli {

// Not written yet: replaced by the real command.
int tile_command(int, char**) {
  fail(ExitCode::Internal, "tile", "", "command not available in this build");
}

}  // namespace heatcover::cli
