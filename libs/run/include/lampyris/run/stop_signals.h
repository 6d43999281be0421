#pragma once
// Ctrl-C for every command that traces (run, evaluate, sun-sweep, tolerance): while a
// StopSignalsCaught lives, SIGINT and SIGTERM ask the run to stop after its current pass
// instead of killing the process; the default handlers come back however the run ends.
#include <functional>

namespace lampyris::app {

struct StopSignalsCaught {
  explicit StopSignalsCaught(bool catchThem);
  ~StopSignalsCaught();
  StopSignalsCaught(const StopSignalsCaught&) = delete;
  StopSignalsCaught& operator=(const StopSignalsCaught&) = delete;
  bool active;
};

// Whether a SIGINT or SIGTERM was caught (by any StopSignalsCaught of this process).
bool stopSignalSeen();

// The caller's stop request when it has one (the Python API's), else stopSignalSeen.
std::function<bool()> stopRequestOr(const std::function<bool()>& callers);

}  // namespace lampyris::app
