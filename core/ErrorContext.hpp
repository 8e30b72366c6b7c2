#pragma once
// Which stage an error belongs to, without handing a stage name down every call: the
// command (or each step of `run`) opens a ScopedStage, and fail(code, path, message)
// (core/Error.hpp) names the innermost stage open on the calling thread.
//
//   ScopedStage scope("classify");        // pushed here, popped when scope ends (also on a throw)
//   fail(ExitCode::Data, path, "...");    // Error "classify: path: ..."
//
// A library entry point names itself with DefaultStage, which only applies when its
// caller opened no stage (a library user calling it directly). Worker threads start with
// no stage: wrap what they run with carry_stages() (or adopt a StageSnapshot taken on
// the spawning thread) so their errors name the stage that started them.
#include <string>
#include <utility>
#include <vector>

namespace heatcover {

// The innermost stage open on this thread, "heatcover" when none is.
std::string current_stage();
// Whether any stage is open on this thread.
bool stage_open();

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

// The stages open on the thread that made it, to be reopened on another thread.
class StageSnapshot {
 public:
  StageSnapshot();
  const std::vector<std::string>& stages() const { return stages_; }

 private:
  std::vector<std::string> stages_;
};

// While it lives, this thread's stages are those of the snapshot (restored afterwards).
class AdoptedStages {
 public:
  explicit AdoptedStages(const StageSnapshot& snapshot);
  ~AdoptedStages();
  AdoptedStages(const AdoptedStages&) = delete;
  AdoptedStages& operator=(const AdoptedStages&) = delete;

 private:
  std::vector<std::string> saved_;
};

// f wrapped to run under the stages open where carry_stages was called, on whatever
// thread runs it: std::thread(carry_stages(work), args...).
template <class F>
auto carry_stages(F f) {
  return [snapshot = StageSnapshot(), f = std::move(f)](auto&&... args) mutable -> decltype(auto) {
    AdoptedStages adopted(snapshot);
    return f(std::forward<decltype(args)>(args)...);
  };
}

}  // namespace heatcover
