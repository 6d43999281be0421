#include "progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "lampyris/run/mpi_world.h"

namespace lampyris::app {

// Progress goes to a terminal only, never into CI logs.
bool showProgress() { return ::isatty(2) && std::getenv("CI") == nullptr; }

// After every round of a stage ("far field", "image 'hv'"): the caller's callback, and one
// updating line on stderr, ended when the stage ends.
std::function<void(const DriverProgress&)> progressLine(const std::string& stage, const RunOptions& o) {
  const bool terminal = showProgress() && MpiWorld::instance().isRoot();
  if (!terminal && !o.progress) return {};
  return [stage, terminal, callback = o.progress](const DriverProgress& p) {
    if (callback) callback({stage, p.passes, p.photons, p.noise, p.seconds});
    if (!terminal) return;
    std::fprintf(stderr, "\r\033[K%s: pass %ld, %.3g photons, noise %.2f%% (target %.2f%%), %.0f s, ~%.0f s left",
                 stage.c_str(), p.passes, double(p.photons), p.noise * 100, p.targetNoise * 100, p.seconds,
                 p.secondsLeft);
    std::fflush(stderr);
  };
}

void endProgressLine() {
  if (showProgress() && MpiWorld::instance().isRoot()) std::fprintf(stderr, "\n");
}

}  // namespace lampyris::app
