#include "lampyris/run/stop_signals.h"

#include <atomic>
#include <csignal>

namespace lampyris::app {

namespace {
std::atomic<bool> gStopRequested{false};
extern "C" void onStopSignal(int) { gStopRequested = true; }
}  // namespace

StopSignalsCaught::StopSignalsCaught(bool catchThem) : active(catchThem) {
  if (!active) return;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

StopSignalsCaught::~StopSignalsCaught() {
  if (!active) return;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool stopSignalSeen() { return gStopRequested.load(); }

std::function<bool()> stopRequestOr(const std::function<bool()>& callers) {
  if (callers) return callers;
  return [] { return stopSignalSeen(); };
}

}  // namespace lampyris::app
