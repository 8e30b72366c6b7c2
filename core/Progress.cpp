#include "core/Progress.hpp"

#include <algorithm>

#include "core/Cancel.hpp"
#include "core/Error.hpp"

namespace heatcover {

ProgressFn no_progress() {
  return [](double, const std::string&) { return true; };
}

ProgressFn scaled(const ProgressFn& parent, double from, double to) {
  return [parent, from, to](double f, const std::string& msg) {
    const double g = from + (to - from) * std::clamp(f, 0.0, 1.0);
    return parent ? parent(g, msg) : true;
  };
}

void report_progress(const ProgressFn& fn, double fraction, const std::string& message) {
  if (cancel_requested()) fail(ExitCode::Interrupted, "", "interrupted");
  if (fn && !fn(std::clamp(fraction, 0.0, 1.0), message))
    fail(ExitCode::Interrupted, "", "interrupted");
}

}  // namespace heatcover
