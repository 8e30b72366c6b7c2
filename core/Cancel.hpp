#pragma once
// Process-wide cancellation: SIGINT/SIGTERM set a flag that long loops poll
// (through report_progress or cancel_requested) so the work stops within a second
// and outputs are cleaned up by the normal unwinding path.
namespace heatcover {

// Installs the SIGINT/SIGTERM handlers (idempotent). Called by main.
void install_cancel_handlers();

// True once a signal arrived (or request_cancel was called).
bool cancel_requested() noexcept;

// For tests and for anytime planners with a deadline.
void request_cancel() noexcept;
void reset_cancel() noexcept;

// The signal number received (0 if none).
int cancel_signal() noexcept;

}  // namespace heatcover
