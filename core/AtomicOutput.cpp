#include "core/AtomicOutput.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>

#include "core/Cancel.hpp"
#include "core/CheckedFile.hpp"
#include "core/Error.hpp"
#include "core/OutputBatch.hpp"

namespace fs = std::filesystem;

namespace heatcover {
namespace {

std::mutex g_mutex;
std::set<std::string>& pending() {
  static std::set<std::string> p;
  return p;
}
std::atomic<unsigned> g_counter{0};

void register_temp(const std::string& p) {
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().insert(p);
}
void unregister_temp(const std::string& p) {
  std::lock_guard<std::mutex> lock(g_mutex);
  pending().erase(p);
}

// GDAL drivers sniff the extension, so the temporary name keeps it.
std::string temp_name_for(const std::string& target) {
  fs::path t(target);
  fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  const std::string stem = t.filename().string();
  const std::string ext = t.extension().string();
  const std::string name = "." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(g_counter++) + ext;
  return (dir / name).string();
}

std::string stdout_temp_name(const std::string& stage) {
  const char* tmp = std::getenv("TMPDIR");
  fs::path dir = tmp && *tmp ? fs::path(tmp) : fs::temp_directory_path();
  return (dir / ("heatcover-" + stage + "-" + std::to_string(::getpid()) + "-" +
                 std::to_string(g_counter++) + ".out"))
      .string();
}

void remove_quietly(const std::string& p) {
  std::error_code ec;
  fs::remove(p, ec);
  // GDAL may leave companions next to a temporary (journal, aux.xml).
  fs::remove(p + "-journal", ec);
  fs::remove(p + "-wal", ec);
  fs::remove(p + "-shm", ec);
  fs::remove(p + ".aux.xml", ec);
}

}  // namespace

std::string file_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void check_writable_target(const std::string& target, bool overwrite) {
  if (target == "-") return;
  if (target.empty()) fail(ExitCode::Usage, "", "no output given (-o)");
  std::error_code ec;
  const fs::path t(target);
  if (fs::is_directory(t, ec))
    fail(ExitCode::Output, target, "is a directory, expected a file name");
  // The rename of an atomic write would replace a device node or a pipe (-o /dev/stdout,
  // /dev/null) by a plain file, for every user of the system when run as root.
  if (fs::exists(t, ec) && !fs::is_regular_file(t, ec))
    fail(ExitCode::Output, target,
         "is not a regular file (a device, pipe or socket); write to a file, or use -o - for stdout");
  if (fs::exists(t, ec) && !overwrite)
    fail(ExitCode::Output, target, "already exists (use --overwrite to replace it)");
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    fail(ExitCode::Output, target, "folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    fail(ExitCode::Output, target, "folder '" + dir.string() + "' is not writable");
}

AtomicOutput::AtomicOutput(std::string target, bool overwrite) : target_(std::move(target)) {
  check_writable_target(target_, overwrite);
  temp_ = is_stdout() ? stdout_temp_name(current_stage()) : temp_name_for(target_);
  remove_quietly(temp_);
  register_temp(temp_);
}

AtomicOutput::AtomicOutput(AtomicOutput&& o) noexcept
    : target_(std::move(o.target_)),
      temp_(std::move(o.temp_)),
      opened_in_(std::move(o.opened_in_)),
      committed_(o.committed_) {
  o.committed_ = true;  // the moved-from object owns nothing
  o.temp_.clear();
}

AtomicOutput::~AtomicOutput() {
  if (!committed_ && !temp_.empty()) {
    remove_quietly(temp_);
    unregister_temp(temp_);
  }
}

AtomicOutput AtomicOutput::companion(const std::string& suffix) const {
  AtomicOutput c;
  c.target_ = target_ + suffix;
  c.temp_ = temp_ + suffix;
  c.opened_in_ = opened_in_;
  register_temp(c.temp_);
  return c;
}

void AtomicOutput::commit() {
  if (committed_) return;
  const AdoptedStages stages(opened_in_);
  // Ctrl-C during writing: the user asked to stop, so the previous file stays in place.
  if (cancel_requested()) fail(ExitCode::Interrupted, target_, "interrupted");
  std::error_code ec;
  if (!fs::exists(temp_, ec))
    fail(ExitCode::Internal, target_, "nothing was written to the temporary file");
  // What the writer could not get onto the disk is reported here, before the rename.
  if (!is_stdout()) sync_file_checked(temp_, target_);
  committed_ = true;
  if (detail::hand_to_batch(target_, temp_)) return;  // the batch renames it (OutputBatch)
  try {
    detail::move_into_place(target_, temp_);
  } catch (...) {
    remove_quietly(temp_);
    unregister_temp(temp_);
    throw;
  }
  unregister_temp(temp_);
}

namespace detail {

void move_into_place(const std::string& target, const std::string& temp) {
  if (target == "-") {
    std::ifstream in(temp, std::ios::binary);
    std::cout.flush();
    std::cout << in.rdbuf();
    std::cout.flush();
    in.close();
    remove_quietly(temp);
    if (!std::cout) fail(ExitCode::Output, "-", "cannot write to stdout");
    return;
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    remove_quietly(temp);
    fail(ExitCode::Output, target, "cannot move the finished file into place: " + why);
  }
}

void remove_temporary(const std::string& temp) noexcept { remove_quietly(temp); }
void unregister_temporary(const std::string& temp) noexcept { unregister_temp(temp); }

}  // namespace detail

AtomicOutputSet::AtomicOutputSet(const std::vector<std::string>& targets, bool overwrite) {
  for (const auto& t : targets) check_writable_target(t, overwrite);
  outputs_.reserve(targets.size());
  for (const auto& t : targets) outputs_.emplace_back(t, overwrite);
}

void AtomicOutputSet::commit() {
  for (auto& o : outputs_) o.commit();
}

void remove_pending_temporaries() noexcept {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const auto& p : pending()) remove_quietly(p);
  pending().clear();
}

}  // namespace heatcover
