#pragma once
// Many processes may append to one mission record at once (several teams, GNU parallel over
// sectors). The record keeps SQLite's rollback journal, not WAL: WAL needs a shared-memory
// file beside the record, which network drives do not share safely. One writer at a time:
// each takes the write lock first thing in its transaction, so two writers never deadlock
// upgrading their read locks, and waits for it up to record_lock_wait_ms(); readers wait the
// same while a writer commits. A new record appears with link(), which never replaces one
// another process made meanwhile.
#include <gdal_priv.h>

#include <string>

namespace heatcover::out {

// GDAL's SQLITE_BUSY_TIMEOUT configuration option (ms, environment or --config), else 60 s.
int record_lock_wait_ms();

// "is locked by another process (pid 4242: heatcover plan ...; waited 60 s)": who holds the
// record's lock, as the kernel's record lock table tells (F_GETLK), when it can tell.
std::string record_locked_message(const std::string& path);

// Sets the lock wait on the dataset's SQLite connection and takes the write lock inside the
// transaction just started; throws Error(Output) with record_locked_message() when the wait
// runs out.
void take_record_write_lock(GDALDataset* ds, const std::string& path);

// Moves a complete new record from temp to path unless path exists already; returns false
// when another process published its record first (temp is then left to the caller).
bool publish_new_record(const std::string& temp, const std::string& path);

// Sets SQLITE_BUSY_TIMEOUT for GDAL's connections opened on this thread while it lives, when
// the user did not set it.
class RecordLockWait {
 public:
  RecordLockWait();
  ~RecordLockWait();
  RecordLockWait(const RecordLockWait&) = delete;
  RecordLockWait& operator=(const RecordLockWait&) = delete;

 private:
  bool set_ = false;
};

}  // namespace heatcover::out
