#pragma once
// The progressive driver: pass after pass of one estimate (the far field, an image, an
// illuminance map) until its noise target, an outside stop rule (the regulation's "every
// verdict decided"), the time limit, the pass limit or an interrupt. It knows nothing of
// regulations, detectors or MPI: an estimate traces and adds passes, a PassExchange shares them
// between processes.
//
// Passes are independent estimates; pass p draws only from random streams of index p, so its
// tallies do not depend on who traced it. Several processes share out the passes: in a round,
// rank r traces pass (passes so far + r), the exchange gives every rank every rank's tallies,
// and every rank adds them in pass order, checking the stop rules after each one. So every rank
// takes the same decisions and, whatever the number of ranks, holds the one-process result bit
// for bit for the pass count reached (passes traced past a stop are dropped). Time limits and
// interrupts, which depend on clocks and signals, are decided on what the ranks report.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/error.h"

namespace lampyris {

enum class StopReason { NoiseTarget, VerdictsDecided, TimeLimit, PassLimit, Interrupted };
std::string toString(StopReason r);

// One pass's tallies in the estimate's own layout (added, never interpreted, by the driver).
struct PassTally {
  std::vector<double> values;
  long photons = 0;
};

// What the driver runs.
class ProgressiveEstimate {
 public:
  virtual ~ProgressiveEstimate() = default;
  // Traces pass `pass` (its random streams are the pass's own).
  [[nodiscard]] virtual PassTally trace(long pass) = 0;
  // Adds a pass traced here or elsewhere; passes arrive in pass order.
  virtual void add(const PassTally& pass) = 0;
  [[nodiscard]] virtual long passes() const = 0;
  [[nodiscard]] virtual long photons() const = 0;
  // The noise measure the target applies to (relative standard error); INFINITY when unknown.
  [[nodiscard]] virtual double noise() const = 0;
};

// One rank's part of a round: its pass (if it traced one), its clock and whether it saw a stop
// signal.
struct RoundShare {
  bool traced = false;
  PassTally pass;
  double seconds = 0;
  bool interrupted = false;
};

// Shares a round between processes (MPI lives in libs/run). allGather is collective: every rank
// calls it once per round and gets every rank's share, in rank order.
class PassExchange {
 public:
  virtual ~PassExchange() = default;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int ranks() const = 0;
  [[nodiscard]] virtual std::vector<RoundShare> allGather(const RoundShare& mine) const = 0;
};

struct DriverProgress {
  long passes = 0, photons = 0;
  double noise = INFINITY, targetNoise = 0, seconds = 0, secondsLeft = 0;
};

// When a stage stops: its pass, noise and time limits (the driver's, an image's, the far
// field's; a scene's trace settings hold the same four, read from the file).
struct StageLimits {
  long minPasses = 4, maxPasses = 1'000'000;
  double targetNoise = 0.01, maxSeconds = 120;
  // The first limit out of range, named with its value and bound.
  [[nodiscard]] Status validate() const;
};

struct DriverOptions {
  StageLimits limits;
  std::function<bool()> stopRule;                       // optional: true = the outside rule is met (after minPasses)
  std::function<bool()> interrupted;                    // optional: SIGINT/SIGTERM (or Ctrl-C in Python) seen
  std::function<void()> afterRound;                     // optional: a checkpoint of the estimate's tallies
  std::function<void(const DriverProgress&)> progress;  // optional: after every round
  const PassExchange* exchange = nullptr;               // null: one process
  // The first option out of range, named with its value and bound (the limits').
  [[nodiscard]] Status validate() const { return limits.validate(); }
};

struct DriverSummary {
  // Not ok: the options were out of range (DriverOptions::validate) and nothing was traced.
  Status status;
  long passes = 0, photons = 0;
  long resumedFromPass = 0;  // passes the estimate held when the driver started
  double noise = INFINITY, seconds = 0;
  StopReason reason = StopReason::PassLimit;
  std::vector<long> passesPerRank;  // passes each rank traced in this run
  // Seconds the run would have needed to reach the noise target (noise ∝ 1/√time).
  double secondsToTarget = 0;
};

// Validates the options first: out of range, it traces nothing and says why in `status`.
DriverSummary runProgressive(ProgressiveEstimate& estimate, const DriverOptions& options);

// For progress lines: seconds until the noise target if the noise falls as 1/√time, at most
// what the time limit leaves.
double secondsLeftToTarget(double noise, double targetNoise, double elapsed, double maxSeconds);

}  // namespace lampyris
