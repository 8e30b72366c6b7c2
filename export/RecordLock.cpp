#include "export/RecordLock.hpp"

#include <cpl_conv.h>
#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/CheckedFile.hpp"
#include "core/Error.hpp"

namespace heatcover::out {
namespace {

constexpr int kDefaultLockWaitMs = 60000;
// SQLite's lock bytes (os_unix.c): PENDING_BYTE, RESERVED_BYTE and the 510 shared bytes.
constexpr off_t kSqlitePendingByte = 0x40000000;
constexpr off_t kSqliteLockBytes = 512;

// The command line of process pid ("heatcover plan heat.tif ..."), "" when it cannot be read.
std::string command_of(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  for (auto& c : s)
    if (c == '\0') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

// The process holding a lock on the record's SQLite lock bytes, 0 when none or unknown.
pid_t lock_holder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  fl.l_start = kSqlitePendingByte;
  fl.l_len = kSqliteLockBytes;
  const int rc = ::fcntl(fd, F_GETLK, &fl);
  ::close(fd);
  return rc == 0 && fl.l_type != F_UNLCK ? fl.l_pid : 0;
}

}  // namespace

int record_lock_wait_ms() {
  const char* v = CPLGetConfigOption("SQLITE_BUSY_TIMEOUT", nullptr);
  if (!v || !*v) return kDefaultLockWaitMs;
  char* end = nullptr;
  const long ms = std::strtol(v, &end, 10);
  return (end && *end == '\0' && ms >= 0 && ms <= 3600000) ? static_cast<int>(ms) : kDefaultLockWaitMs;
}

std::string record_locked_message(const std::string& path) {
  const int ms = record_lock_wait_ms();
  const std::string waited = ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
  std::string who = "another process";
  if (const pid_t pid = lock_holder(path)) {
    const std::string cmd = command_of(pid);
    who += " (pid " + std::to_string(pid) + (cmd.empty() ? "" : ": " + cmd) + ")";
  }
  return "is locked by " + who + "; waited " + waited +
         " (SQLITE_BUSY_TIMEOUT sets the wait in ms); try again when it is done";
}

void take_record_write_lock(GDALDataset* ds, const std::string& path) {
  auto* db = static_cast<sqlite3*>(ds->GetInternalHandle("SQLITE_HANDLE"));
  if (!db) return;
  sqlite3_busy_timeout(db, record_lock_wait_ms());
  // A statement that writes nothing but opens the write transaction: SQLite takes the
  // RESERVED lock now, waiting through the busy handler, before any read of this transaction.
  char* err = nullptr;
  const int rc = sqlite3_exec(db, "DELETE FROM heatcover_meta WHERE 0", nullptr, nullptr, &err);
  const std::string why = err ? err : sqlite3_errstr(rc);
  sqlite3_free(err);
  if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) fail(ExitCode::Output, path, record_locked_message(path));
  if (rc != SQLITE_OK) fail(ExitCode::Output, path, "cannot lock the record for writing: " + why);
}

bool publish_new_record(const std::string& temp, const std::string& path) {
  sync_file_checked(temp, path);
  if (::link(temp.c_str(), path.c_str()) == 0) return true;
  if (errno == EEXIST) return false;
  // File systems without hard links (FAT and exFAT drives, some network shares).
  if (errno == EPERM || errno == EOPNOTSUPP || errno == ENOSYS) {
    if (::access(path.c_str(), F_OK) == 0) return false;
    if (std::rename(temp.c_str(), path.c_str()) == 0) return true;
  }
  fail(ExitCode::Output, path, "cannot create the mission record: " + write_error_text(errno));
}

RecordLockWait::RecordLockWait() {
  if (CPLGetConfigOption("SQLITE_BUSY_TIMEOUT", nullptr)) return;
  CPLSetThreadLocalConfigOption("SQLITE_BUSY_TIMEOUT", std::to_string(kDefaultLockWaitMs).c_str());
  set_ = true;
}

RecordLockWait::~RecordLockWait() {
  if (set_) CPLSetThreadLocalConfigOption("SQLITE_BUSY_TIMEOUT", nullptr);
}

}  // namespace heatcover::out
