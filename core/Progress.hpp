#pragma once
// Progress is a cancellable callback, the GDAL way: (fraction in [0,1], message) -> keep going?
// Returning false asks the work to stop; the work then throws Error(Interrupted).
// Sub-tasks get a scaled share of the parent's range with scaled().
#include <functional>
#include <string>

namespace heatcover {

using ProgressFn = std::function<bool(double fraction, const std::string& message)>;

// A callback that does nothing and never cancels (but still honours Ctrl-C).
ProgressFn no_progress();

// Maps [0,1] of a sub-task onto [from,to] of the parent.
ProgressFn scaled(const ProgressFn& parent, double from, double to);

// Calls fn (if any) and throws Error(Interrupted) when it returns false or
// when SIGINT/SIGTERM has been received.
void report_progress(const ProgressFn& fn, double fraction, const std::string& message);

}  // namespace heatcover
