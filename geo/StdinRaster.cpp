#include "geo/StdinRaster.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::geo {

StdinRaster::StdinRaster(const std::string& path) : path_(path) {
  if (path != "-") return;
  const char* tmp = std::getenv("TMPDIR");
  std::string tmpl = (std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / "heatcover-stdin-XXXXXX").string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail(ExitCode::Output, "-", "cannot create a temporary file for stdin");
  path_ = tmpl;
  owned_ = true;
  char buf[1 << 16];
  size_t n = 0, total = 0;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
    if (::write(fd, buf, n) != static_cast<ssize_t>(n)) {
      ::close(fd);
      fail(ExitCode::Output, "-", "cannot spool stdin to " + path_);
    }
    total += n;
  }
  ::close(fd);
  if (total == 0) fail(ExitCode::Input, "-", "stdin is empty");
}

StdinRaster::~StdinRaster() {
  if (owned_) std::remove(path_.c_str());
}

}  // namespace heatcover::geo
