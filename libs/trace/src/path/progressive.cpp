#include "lampyris/trace/path/progressive.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <utility>

namespace lampyris {

std::string toString(StopReason r) {
  switch (r) {
    case StopReason::NoiseTarget:
      return "noise_target_reached";
    case StopReason::VerdictsDecided:
      return "verdicts_decided";
    case StopReason::TimeLimit:
      return "time_limit";
    case StopReason::PassLimit:
      return "pass_limit";
    case StopReason::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

double secondsLeftToTarget(double noise, double targetNoise, double elapsed, double maxSeconds) {
  const double limitLeft = std::max(0.0, maxSeconds - elapsed);
  const double ratio = noise / targetNoise;
  const double toTarget = (ratio * ratio - 1) * elapsed;
  if (!(toTarget < limitLeft)) return limitLeft;  // also an infinite or unknown (NaN) noise
  return std::max(0.0, toTarget);
}

Status StageLimits::validate() const {
  if (minPasses < 1) return optionOutOfRange("min_passes", double(minPasses), "≥ 1");
  if (maxPasses < minPasses) return optionOutOfRange("max_passes", double(maxPasses), "≥ min_passes");
  if (!(targetNoise >= 0)) return optionOutOfRange("target_noise", targetNoise, "≥ 0");
  if (!(maxSeconds >= 0)) return optionOutOfRange("max_seconds", maxSeconds, "≥ 0");
  return {};
}

namespace {

using Clock = std::chrono::steady_clock;

// The loop's state and its one stop policy.
class Run {
 public:
  Run(ProgressiveEstimate& e, const DriverOptions& o) : est_(e), opt_(o), lim_(o.limits), t0_(Clock::now()) {
    const int ranks = o.exchange ? o.exchange->ranks() : 1;
    summary_.passesPerRank.assign(size_t(ranks), 0);
    summary_.resumedFromPass = e.passes();
  }
  DriverSummary finish(StopReason why) {
    summary_.reason = why;
    summary_.passes = est_.passes();
    summary_.photons = est_.photons();
    summary_.noise = est_.noise();
    summary_.seconds = seconds();
    const double ratio = std::isfinite(summary_.noise) ? summary_.noise / lim_.targetNoise : 0;
    summary_.secondsToTarget = ratio > 0 ? summary_.seconds * ratio * ratio : 0;
    return summary_;
  }
  // Stops that depend on the tallies alone (every rank decides them alike, after any pass).
  std::optional<StopReason> reached() const {
    if (est_.passes() >= std::max(1L, lim_.minPasses)) {
      if (est_.noise() <= lim_.targetNoise) return StopReason::NoiseTarget;
      if (opt_.stopRule && opt_.stopRule()) return StopReason::VerdictsDecided;
    }
    if (est_.passes() >= lim_.maxPasses) return StopReason::PassLimit;
    return std::nullopt;
  }
  // Before a round: the tallies' stops (a resumed run that had reached them traces nothing
  // more), then an interrupt, then a round that would end past the time limit.
  std::optional<StopReason> beforeRound() {
    if (const auto r = reached()) return r;
    if (!opt_.exchange) {
      interrupted_ = opt_.interrupted && opt_.interrupted();
      elapsed_ = seconds();
    }
    if (interrupted_) return StopReason::Interrupted;
    if (est_.passes() >= lim_.minPasses && elapsed_ + roundSeconds_ > lim_.maxSeconds) return StopReason::TimeLimit;
    return std::nullopt;
  }
  // One round: this rank's pass, everyone's shares, added in pass order until a stop.
  std::optional<StopReason> round() {
    const double start = elapsed_;
    const int rank = opt_.exchange ? opt_.exchange->rank() : 0;
    RoundShare mine;
    const long pass = est_.passes() + rank;
    if (pass < lim_.maxPasses) {
      mine.pass = est_.trace(pass);
      mine.traced = true;
    }
    std::optional<StopReason> stop;
    if (!opt_.exchange) {
      addShare(mine, 0, stop);
      elapsed_ = seconds();
    } else {
      mine.seconds = seconds();
      mine.interrupted = opt_.interrupted && opt_.interrupted();
      const std::vector<RoundShare> all = opt_.exchange->allGather(mine);
      for (size_t r = 0; r < all.size(); ++r) {
        elapsed_ = std::max(elapsed_, all[r].seconds);
        interrupted_ = interrupted_ || all[r].interrupted;
        addShare(all[r], r, stop);
      }
    }
    roundSeconds_ = elapsed_ - start;
    if (opt_.afterRound) opt_.afterRound();
    report();
    return stop;
  }

 private:
  void addShare(const RoundShare& share, size_t rank, std::optional<StopReason>& stop) {
    if (!share.traced || stop) return;  // passes traced past a stop are dropped
    est_.add(share.pass);
    ++summary_.passesPerRank[rank];
    stop = reached();
  }
  void report() const {
    if (!opt_.progress) return;
    DriverProgress p{est_.passes(), est_.photons(), est_.noise(), lim_.targetNoise, elapsed_, 0};
    p.secondsLeft = secondsLeftToTarget(p.noise, p.targetNoise, p.seconds, lim_.maxSeconds);
    opt_.progress(p);
  }
  [[nodiscard]] double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  ProgressiveEstimate& est_;
  const DriverOptions& opt_;
  const StageLimits& lim_;
  Clock::time_point t0_;
  DriverSummary summary_;
  double elapsed_ = 0, roundSeconds_ = 0;  // under MPI, the slowest rank's clock
  bool interrupted_ = false;
};

}  // namespace

DriverSummary runProgressive(ProgressiveEstimate& estimate, const DriverOptions& options) {
  if (Status valid = options.validate(); !valid) {
    DriverSummary refused;
    refused.status = std::move(valid);
    refused.passes = refused.resumedFromPass = estimate.passes();
    refused.photons = estimate.photons();
    refused.noise = estimate.noise();
    return refused;
  }
  Run run(estimate, options);
  while (true) {
    if (const auto stop = run.beforeRound()) return run.finish(*stop);
    if (const auto stop = run.round()) return run.finish(*stop);
  }
}

}  // namespace lampyris
