#include "core/ErrorContext.hpp"

namespace heatcover {
namespace {
std::vector<std::string>& stack() {
  thread_local std::vector<std::string> stages;
  return stages;
}
}  // namespace

std::string current_stage() { return stack().empty() ? std::string("heatcover") : stack().back(); }

bool stage_open() { return !stack().empty(); }

ScopedStage::ScopedStage(std::string stage) { stack().push_back(std::move(stage)); }
ScopedStage::~ScopedStage() { stack().pop_back(); }

DefaultStage::DefaultStage(std::string stage) : pushed_(stack().empty()) {
  if (pushed_) stack().push_back(std::move(stage));
}
DefaultStage::~DefaultStage() {
  if (pushed_) stack().pop_back();
}

StageSnapshot::StageSnapshot() : stages_(stack()) {}

AdoptedStages::AdoptedStages(const StageSnapshot& snapshot) : saved_(std::move(stack())) {
  stack() = snapshot.stages();
}
AdoptedStages::~AdoptedStages() { stack() = std::move(saved_); }

}  // namespace heatcover
