#include "core/OutputBatch.hpp"

#include <mutex>
#include <utility>
#include <vector>

namespace heatcover {
namespace {

struct BatchState {
  std::mutex mutex;
  int depth = 0;
  int immediate = 0;
  std::vector<std::pair<std::string, std::string>> held;  // target, temp; in commit order
};

BatchState& state() {
  static BatchState s;
  return s;
}

void discard_held() noexcept {
  BatchState& s = state();
  std::vector<std::pair<std::string, std::string>> held;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    held.swap(s.held);
  }
  for (const auto& [target, temp] : held) {
    detail::remove_temporary(temp);
    detail::unregister_temporary(temp);
  }
}

}  // namespace

OutputBatch::OutputBatch() {
  BatchState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  outermost_ = s.depth++ == 0;
}

OutputBatch::~OutputBatch() {
  BatchState& s = state();
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    --s.depth;
  }
  if (outermost_ && !committed_) discard_held();
}

void OutputBatch::commit() {
  if (!outermost_ || committed_) return;
  BatchState& s = state();
  std::vector<std::pair<std::string, std::string>> held;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    held.swap(s.held);
  }
  committed_ = true;
  size_t done = 0;
  try {
    for (; done < held.size(); ++done) {
      detail::move_into_place(held[done].first, held[done].second);
      detail::unregister_temporary(held[done].second);
    }
  } catch (...) {
    for (size_t i = done; i < held.size(); ++i) {
      detail::remove_temporary(held[i].second);
      detail::unregister_temporary(held[i].second);
    }
    throw;
  }
}

ImmediateOutputs::ImmediateOutputs() {
  std::lock_guard<std::mutex> lock(state().mutex);
  ++state().immediate;
}

ImmediateOutputs::~ImmediateOutputs() {
  std::lock_guard<std::mutex> lock(state().mutex);
  --state().immediate;
}

std::string pending_path(const std::string& target) {
  BatchState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  for (auto it = s.held.rbegin(); it != s.held.rend(); ++it)
    if (it->first == target) return it->second;
  return target;
}

namespace detail {
bool hand_to_batch(const std::string& target, const std::string& temp) {
  BatchState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.depth == 0 || s.immediate > 0) return false;
  s.held.emplace_back(target, temp);
  return true;
}
}  // namespace detail

}  // namespace heatcover
