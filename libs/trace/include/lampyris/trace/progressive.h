#pragma once
// The progressive driver: pass after pass until the noise target, an outside stop rule (the
// regulation's "every verdict decided"), the time limit or the pass limit. It knows nothing of
// regulations: it asks `stopRule`.
#include <functional>
#include <string>

#include "lampyris/trace/forward_tracer.h"

namespace lampyris {

enum class StopReason { NoiseTarget, VerdictsDecided, TimeLimit, PassLimit, Interrupted };
std::string toString(StopReason r);

struct ProgressiveSummary;

struct ProgressiveOptions {
  uint64_t seed = 1;
  long photonsPerPass = 1'000'000;
  long minPasses = 4, maxPasses = 1'000'000;
  double targetNoise = 0.01, maxSeconds = 120;
  std::function<bool(const IntensityGrid&)> stopRule;   // optional: true = stop now
  std::function<bool()> interrupted;                     // optional: SIGINT/SIGTERM seen
  bool showProgress = false;                             // on stderr, one updating line
  std::function<void(const ProgressiveSummary&)> afterPass;  // optional: checkpoint hook
  // Optional, for a run over several processes (MPI): traces a pass in place of
  // tracer.tracePass (this process's share, summed over all), and makes every stop decision
  // collective: given this process's decision (−1 go on, else a StopReason), returns rank 0's,
  // so every process stops after the same pass (time limits and signals are rank 0's).
  std::function<ForwardPass(uint64_t seed, long pass, long photons)> tracePass;
  std::function<int(int)> agree;
};

struct ProgressiveSummary {
  long passes = 0;
  long photons = 0;
  double noise = INFINITY;   // at the brightest 10% of bins
  double seconds = 0;
  StopReason reason = StopReason::PassLimit;
  EnergyBalance energy;
  // Seconds the run would have needed to reach the noise target (noise ∝ 1/√time).
  double secondsToTarget = 0;
};

// For progress lines: seconds until the noise target if the noise falls as 1/√time, at most
// what the time limit leaves.
double secondsLeftToTarget(double noise, double targetNoise, double elapsed, double maxSeconds);

ProgressiveSummary runForwardProgressive(const ForwardTracer& tracer, FarFieldAccumulator& acc,
                                         const ProgressiveOptions& opt, EnergyBalance startEnergy = {});

}  // namespace lampyris
