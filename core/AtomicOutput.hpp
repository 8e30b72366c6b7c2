#pragma once
// Outputs are written to a temporary file beside the target and renamed into place
// only when complete, so a failure, Ctrl-C or a kill never leaves a half-written file
// and never damages the file the user already had.
//
//   AtomicOutput out(path, overwrite);           // refuses an existing target without overwrite
//   write_everything_to(out.temp_path());
//   out.commit();                                  // rename (or stream to stdout for "-")
//
// The destructor removes the temporary file when commit() was not reached.
#include <string>
#include <vector>

#include "core/ErrorContext.hpp"

namespace heatcover {

class AtomicOutput {
 public:
  // target "-" means stdout: the content goes to a temporary file in $TMPDIR and is
  // copied to stdout by commit().
  AtomicOutput(std::string target, bool overwrite);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  AtomicOutput(AtomicOutput&& other) noexcept;
  AtomicOutput& operator=(AtomicOutput&&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  bool is_stdout() const { return target_ == "-"; }
  // Checks the finished temporary (fsync: what the disk could not take is an error here)
  // and renames it into place, or hands it to the open OutputBatch (core/OutputBatch.hpp).
  void commit();
  // A side file that belongs to this output (GDAL's TARGET.aux.xml beside TARGET): its
  // temporary is this one's temporary plus suffix; it replaces an earlier side file.
  AtomicOutput companion(const std::string& suffix) const;

 private:
  AtomicOutput() = default;
  std::string target_;
  std::string temp_;
  StageSnapshot opened_in_;  // the stages open where it was made: commit()'s errors name them
  bool committed_ = false;
};

// Several files that appear together or not at all (one .plan per UAV, run's folder).
// Every target is checked before anything is written.
class AtomicOutputSet {
 public:
  AtomicOutputSet(const std::vector<std::string>& targets, bool overwrite);
  AtomicOutput& operator[](size_t i) { return outputs_[i]; }
  size_t size() const { return outputs_.size(); }
  void commit();

 private:
  std::vector<AtomicOutput> outputs_;
};

// Throws Error(Output) when target exists and overwrite is false, or when its folder
// does not exist. "-" always passes.
void check_writable_target(const std::string& target, bool overwrite);

// Removes every temporary file still registered (used by the last-chance signal path).
void remove_pending_temporaries() noexcept;

// Lowercase extension without the dot ("gpkg" for "a/b.GPKG"), "" if none.
std::string file_extension(const std::string& path);

}  // namespace heatcover
