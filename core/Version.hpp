#pragma once
// What build of heatcover this is: the release (the project version) and the commit it was
// built from (git describe at build time; empty when built outside a git checkout).
// version_string() is what `--version` and every output with metadata carry.
#include <string>

namespace heatcover {

const char* release();         // "0.1.0"
const char* commit();          // "ebb4ce0", "v0.1.0-3-gebb4ce0-dirty" or ""
std::string version_string();  // "0.1.0+ebb4ce0", or "0.1.0" (no commit, or at the release's tag)

}  // namespace heatcover
