// lampyris run SCENE --out DIR [--threads N] [--seed S] [--max-seconds T] [--target-noise E] [--resume] [--snapshots]
#include <cstdio>

#include "command.h"
#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

namespace {

int runCommand(const std::vector<std::string>& args) {
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  auto outcome = runScene(*options);
  if (!outcome) return fail(outcome.error());
  const auto& s = outcome->summary;
  const bool photonStage = !outcome->illuminance.empty() || outcome->partIrradiance;
  if (outcome->plan.farField)  // a scene without a far field has no far-field line
    std::printf("%ld passes, %.4g photons, noise %.3g%% at the brightest bins, %.1f s (%s)\n", s.passes,
                double(s.photons), s.noise * 100, s.seconds, toString(s.reason).c_str());
  for (const auto& img : outcome->images)
    std::printf("image '%s': %ld passes, noise %.3g%%, %.1f s (%s)\n", img.name.c_str(), img.passes, img.noise * 100,
                img.seconds, toString(img.reason).c_str());
  if (photonStage) {
    const auto& i = outcome->illuminanceSummary;
    std::printf("%s: %ld passes, %.4g photons, noise %.3g%%, %.1f s (%s)\n",
                outcome->illuminance.empty() ? "part irradiance" : "illuminance", i.passes, double(i.photons),
                i.noise * 100, i.seconds, toString(i.reason).c_str());
    for (const auto& m : outcome->illuminance)
      std::printf("  %s: mean %.4g lx, min %.4g lx, max %.4g lx, uniformity (min/mean) %.3g (%s)\n", m.name.c_str(),
                  m.meanLx, m.minLx, m.maxLx, m.uniformity, toString(m.method).c_str());
    if (outcome->partIrradiance)
      for (const auto& q : outcome->partIrradiance->parts)
        std::printf(
            "  %s: absorbed %.4g W, peak %.4g W/m² at (%.4g, %.4g, %.4g) mm in %.3g mm patches (noise %.3g%%)\n",
            q.part.c_str(), q.absorbedW, q.peakWm2, q.peakAtMm.x, q.peakAtMm.y, q.peakAtMm.z,
            outcome->partIrradiance->patchMm, q.relNoise() * 100);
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
