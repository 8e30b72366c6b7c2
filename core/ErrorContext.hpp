#pragma once
// Which stage and which file an error belongs to, without handing them down every call.
//
// Stage: the command (or each step of `run`) opens a ScopedStage, and fail(code, path,
// message) (core/Error.hpp) names the innermost stage open on the calling thread.
//
//   ScopedStage scope("classify");        // pushed here, popped when scope ends (also on a throw)
//   fail(ExitCode::Data, path, "...");    // Error "classify: path: ..."
//
// A library entry point names itself with DefaultStage, which only applies when its
// caller opened no stage (a library user calling it directly). A message that belongs to
// another stage than the open one opens a nested ScopedStage around the call (run opens
// "plan", "export", "record" around those steps); fail(code, stage, path, message) names
// a stage explicitly for the rare message that cannot.
//
// Path: a reader opens a ScopedPath with the file it parses, and the parsing helpers below
// it call fail_here(code, message) (core/Error.hpp), which names the innermost stage and
// the innermost open path, instead of taking the path only to build their messages.
//
//   ScopedPath file(path);                            // the routes file being read
//   fail_here(ExitCode::Data, "feature 3: ...");      // Error "export: routes.geojson: feature 3: ..."
//
// Worker threads start with no stage and no path: wrap what they run with carry_stages()
// (or adopt a StageSnapshot taken on the spawning thread) so their errors name the stage
// and the path open where they were started.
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
