// lampyris run SCENE --out DIR [--threads N] [--seed S] [--max-seconds T] [--target-noise E] [--resume] [--snapshots]
#include <cstdio>

#include "command.h"
#include "run_pipeline.h"

namespace lampyris::app {

namespace {

int runCommand(const std::vector<std::string>& args) {
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  auto outcome = runScene(*options);
  if (!outcome) return fail(outcome.error());
  const auto& s = outcome->summary;
  if (outcome->plan.farField || outcome->illuminance.empty())
    std::printf("%ld passes, %.4g photons, noise %.3g%% at the brightest bins, %.1f s (%s)\n", s.passes,
                double(s.photons), s.noise * 100, s.seconds, toString(s.reason).c_str());
  if (!outcome->illuminance.empty()) {
    const auto& i = outcome->illuminanceSummary;
    std::printf("illuminance: %ld passes, %.4g photons, noise %.3g%% over the lit cells, %.1f s (%s)\n", i.passes,
                double(i.photons), i.noise * 100, i.seconds, toString(i.reason).c_str());
    for (const auto& m : outcome->illuminance)
      std::printf("  %s: mean %.4g lx, min %.4g lx, max %.4g lx, uniformity (min/mean) %.3g\n", m.name.c_str(),
                  m.meanLx, m.minLx, m.maxLx, m.uniformity);
  }
  if (outcome->interrupted()) return reportInterrupted(*outcome);
  return kExitOk;
}

const CommandRegistration registration{
    {"run",
     "run SCENE --out DIR [--threads N] [--seed S] [--max-seconds T] [--target-noise E] [--resume] [--snapshots]",
     runCommand}};

}  // namespace

}  // namespace lampyris::app
