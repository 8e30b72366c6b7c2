#include "core/ErrorContext.hpp"

namespace heatcover {
namespace {
std::vector<std::string>& stage_stack() {
  thread_local std::vector<std::string> stages;
  return stages;
}
std::vector<std::string>& path_stack() {
  thread_local std::vector<std::string> open_paths;
  return open_paths;
}
}  // namespace

std::string current_stage() { return stage_stack().empty() ? std::string("heatcover") : stage_stack().back(); }

bool stage_open() { return !stage_stack().empty(); }

std::string current_path() { return path_stack().empty() ? std::string() : path_stack().back(); }

bool path_open() { return !path_stack().empty(); }

ScopedStage::ScopedStage(std::string stage) { stage_stack().push_back(std::move(stage)); }
ScopedStage::~ScopedStage() { stage_stack().pop_back(); }

DefaultStage::DefaultStage(std::string stage) : pushed_(stage_stack().empty()) {
  if (pushed_) stage_stack().push_back(std::move(stage));
}
DefaultStage::~DefaultStage() {
  if (pushed_) stage_stack().pop_back();
}

ScopedPath::ScopedPath(std::string path) { path_stack().push_back(std::move(path)); }
ScopedPath::~ScopedPath() { path_stack().pop_back(); }

StageSnapshot::StageSnapshot() : stages_(stage_stack()), paths_(path_stack()) {}

AdoptedStages::AdoptedStages(const StageSnapshot& snapshot)
    : saved_stages_(std::move(stage_stack())), saved_paths_(std::move(path_stack())) {
  stage_stack() = snapshot.stages();
  path_stack() = snapshot.paths();
}
AdoptedStages::~AdoptedStages() {
  stage_stack() = std::move(saved_stages_);
  path_stack() = std::move(saved_paths_);
}

}  // namespace heatcover
