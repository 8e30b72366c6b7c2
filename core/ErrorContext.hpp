#pragma once
// Which stage and which file an error belongs to, without handing them down every call: a
// ScopedStage (the command, each step of run) and a ScopedPath (the file a reader parses) are
// kept per thread, and fail() / fail_here() (core/Error.hpp) name the innermost ones:
//   ScopedStage scope("classify");  ScopedPath file(path);
//   fail_here(ExitCode::Data, "feature 3: ...");   // Error "classify: path: feature 3: ..."
// DefaultStage names a library entry point called with no stage open; worker threads start
// with none: wrap what they run with carry_stages() (or adopt a StageSnapshot). In full:
// docs/experiments/file-comments.md.
#include <string>
#include <utility>
#include <vector>

namespace heatcover {

// The innermost stage open on this thread, "heatcover" when none is.
std::string current_stage();
// Whether any stage is open on this thread.
bool stage_open();

// The innermost path open on this thread, "" when none is.
std::string current_path();
// Whether any path is open on this thread.
bool path_open();

class ScopedStage {
 public:
  explicit ScopedStage(std::string stage);
  ~ScopedStage();
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;
};

// Opens stage only when no stage is open on this thread.
class DefaultStage {
 public:
  explicit DefaultStage(std::string stage);
  ~DefaultStage();
  DefaultStage(const DefaultStage&) = delete;
  DefaultStage& operator=(const DefaultStage&) = delete;

 private:
  bool pushed_;
};

// The file the errors of the code below it are about (fail_here names it).
class ScopedPath {
 public:
  explicit ScopedPath(std::string path);
  ~ScopedPath();
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;
};

// The stages and paths open on the thread that made it, to be reopened on another thread.
class StageSnapshot {
 public:
  StageSnapshot();
  const std::vector<std::string>& stages() const { return stages_; }
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::vector<std::string> stages_;
  std::vector<std::string> paths_;
};

// While it lives, this thread's stages and paths are those of the snapshot (restored
// afterwards).
class AdoptedStages {
 public:
  explicit AdoptedStages(const StageSnapshot& snapshot);
  ~AdoptedStages();
  AdoptedStages(const AdoptedStages&) = delete;
  AdoptedStages& operator=(const AdoptedStages&) = delete;

 private:
  std::vector<std::string> saved_stages_;
  std::vector<std::string> saved_paths_;
};

// f wrapped to run under the stages and paths open where carry_stages was called, on
// whatever thread runs it: std::thread(carry_stages(work), args...).
template <class F>
auto carry_stages(F f) {
  return [snapshot = StageSnapshot(), f = std::move(f)](auto&&... args) mutable -> decltype(auto) {
    AdoptedStages adopted(snapshot);
    return f(std::forward<decltype(args)>(args)...);
  };
}

}  // namespace heatcover
