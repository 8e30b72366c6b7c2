#include "core/Cancel.hpp"

#include <atomic>
#include <csignal>

namespace heatcover {
namespace {
std::atomic<int> g_signal{0};
std::atomic<bool> g_cancel{false};

extern "C" void on_signal(int sig) {
  // A second Ctrl-C while we are cleaning up ends the process at once.
  if (g_cancel.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  g_signal.store(sig);
}
}  // namespace

void install_cancel_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool cancel_requested() noexcept { return g_cancel.load(std::memory_order_relaxed); }
void request_cancel() noexcept { g_cancel.store(true); }
void reset_cancel() noexcept {
  g_cancel.store(false);
  g_signal.store(0);
}
int cancel_signal() noexcept { return g_signal.load(); }

}  // namespace heatcover
