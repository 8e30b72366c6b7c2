#include "core/CheckedFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/Error.hpp"

namespace heatcover {

std::string write_error_text(int e) {
  switch (e) {
    case ENOSPC: return "the disk is full (no space left on device)";
#ifdef EDQUOT
    case EDQUOT: return "the disk quota is exceeded";
#endif
    case EFBIG: return "the file is larger than this file system or the file-size limit allows";
    case EIO: return "input/output error on the disk";
    case EROFS: return "the file system is read-only";
    case EACCES:
    case EPERM: return "permission denied";
    default: return std::strerror(e);
  }
}

namespace {
[[noreturn]] void fail_write(const std::string& display, int e) {
  fail(ExitCode::Output, display, "cannot write: " + write_error_text(e));
}
}  // namespace

void write_all(int fd, std::string_view bytes, const std::string& display) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_write(display, errno);
    if (n == 0) fail_write(display, ENOSPC);  // no progress: treat as a full disk
    p += n;
    left -= size_t(n);
  }
}

void write_file_checked(const std::string& path, std::string_view bytes, const std::string& display) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(ExitCode::Output, display, "cannot create: " + write_error_text(errno));
  try {
    write_all(fd, bytes, display);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int e = errno;
    ::close(fd);
    fail_write(display, e);
  }
  if (::close(fd) != 0 && errno != EINTR) fail_write(display, errno);
}

void sync_file_checked(const std::string& path, const std::string& display) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(ExitCode::Output, display, "cannot reopen the written file: " + write_error_text(errno));
  // EINVAL: a file that cannot be synced (a pipe, some special file systems): nothing to flush.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int e = errno;
    ::close(fd);
    fail_write(display, e);
  }
  if (::close(fd) != 0 && errno != EINTR) fail_write(display, errno);
}

}  // namespace heatcover
