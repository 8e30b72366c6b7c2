#pragma once
// Writes whose every byte and close are checked: a full disk, a quota, a file-size limit or
// an I/O error become Error(Output) naming the file ("cannot write: the disk is full"),
// never a silently short file. AtomicOutput uses them before it renames a file into place.
#include <string>
#include <string_view>

namespace heatcover {

// "the disk is full (no space left on device)" for ENOSPC, and so on: the user's words for
// the errno of a failed write, fsync or close.
std::string write_error_text(int errno_value);

// Creates or truncates path and writes bytes to it; fsync and close are checked too.
// display names the file in the error (the user's target rather than a temporary name).
void write_file_checked(const std::string& path, std::string_view bytes, const std::string& display);

// Flushes a file another writer (GDAL, SQLite) has closed to the disk and reports what the
// kernel could not write (fsync: delayed ENOSPC/EIO on file systems that defer allocation).
void sync_file_checked(const std::string& path, const std::string& display);

// Writes bytes to a file descriptor, retrying short writes and EINTR; throws like above.
void write_all(int fd, std::string_view bytes, const std::string& display);

}  // namespace heatcover
