#include "lampyris/trace/progressive.h"

#include <chrono>
#include <cstdio>
#include <optional>

namespace lampyris {

std::string toString(StopReason r) {
  switch (r) {
    case StopReason::NoiseTarget: return "noise_target_reached";
    case StopReason::VerdictsDecided: return "verdicts_decided";
    case StopReason::TimeLimit: return "time_limit";
    case StopReason::PassLimit: return "pass_limit";
    case StopReason::Interrupted: return "interrupted";
  }
  return "unknown";
}

namespace {
void printProgress(long pass, long photons, double noise, double target, double elapsed, double left) {
  std::fprintf(stderr, "\r\033[Kpass %ld, %.3g photons, noise %.2f%% (target %.2f%%), %.0f s, ~%.0f s left",
               pass, double(photons), noise * 100, target * 100, elapsed, left);
  std::fflush(stderr);
}
}  // namespace

double secondsLeftToTarget(double noise, double targetNoise, double elapsed, double maxSeconds) {
  const double limitLeft = std::max(0.0, maxSeconds - elapsed);
  const double ratio = noise / targetNoise;
  const double toTarget = (ratio * ratio - 1) * elapsed;
  if (!(toTarget < limitLeft)) return limitLeft;  // also an infinite or unknown (NaN) noise
  return std::max(0.0, toTarget);
}

ProgressiveSummary runForwardProgressive(const ForwardTracer& tracer, FarFieldAccumulator& acc,
                                         const ProgressiveOptions& opt, EnergyBalance startEnergy) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ProgressiveSummary s;
  s.energy = startEnergy;
  s.passes = acc.passes();
  s.photons = s.passes * opt.photonsPerPass;
  s.noise = acc.noiseAtBrightest();  // a resumed run starts from its checkpoint's noise
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  double passSeconds = 0;
  // A decision taken alone, or rank 0's under MPI.
  auto decide = [&](std::optional<StopReason> mine) -> std::optional<StopReason> {
    if (!opt.agree) return mine;
    const int code = opt.agree(mine ? int(*mine) : -1);
    if (code < 0) return std::nullopt;
    return StopReason(code);
  };
  // Done: reached after the last pass, or already in a resumed run's checkpoint (a run killed
  // after its final pass was saved resumes to the same result, not one pass more).
  auto whyStopNow = [&]() -> std::optional<StopReason> {
    if (s.passes >= std::max(1L, opt.minPasses)) {
      if (s.noise <= opt.targetNoise) return StopReason::NoiseTarget;
      if (opt.stopRule && opt.stopRule(acc.result())) return StopReason::VerdictsDecided;
    }
    if (s.passes >= opt.maxPasses) return StopReason::PassLimit;
    if (opt.interrupted && opt.interrupted()) return StopReason::Interrupted;
    // Do not start a pass that would end past the time limit (after the minimum passes).
    if (s.passes >= opt.minPasses && elapsed() + passSeconds > opt.maxSeconds) return StopReason::TimeLimit;
    return std::nullopt;
  };
  while (true) {
    if (const auto stop = decide(whyStopNow())) { s.reason = *stop; break; }
    const double start = elapsed();
    ForwardPass pass = opt.tracePass ? opt.tracePass(opt.seed, s.passes, opt.photonsPerPass)
                                     : tracer.tracePass(opt.seed, s.passes, opt.photonsPerPass);
    acc.addPass(pass.binLumens);
    s.energy += pass.energy;
    ++s.passes;
    s.photons += pass.photons;
    passSeconds = elapsed() - start;
    s.noise = acc.noiseAtBrightest();
    if (opt.afterPass) opt.afterPass(s);
    if (opt.showProgress)
      printProgress(s.passes, s.photons, s.noise, opt.targetNoise, elapsed(),
                    secondsLeftToTarget(s.noise, opt.targetNoise, elapsed(), opt.maxSeconds));
  }
  if (opt.showProgress) std::fprintf(stderr, "\n");
  s.seconds = elapsed();
  const double ratio = std::isfinite(s.noise) ? s.noise / opt.targetNoise : 0;
  s.secondsToTarget = ratio > 0 ? s.seconds * ratio * ratio : 0;
  return s;
}

}  // namespace lampyris
