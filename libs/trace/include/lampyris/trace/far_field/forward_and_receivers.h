#pragma once
// The far field and the receivers (with part irradiance) from one photon pass: each forward
// photon walks once and both detectors see it. Each result is bit-identical to its tracer's
// own tracePass for the same seed and pass (they share the forward stream), at the cost of one.
#include <utility>

#include "lampyris/trace/far_field/far_field_estimate.h"
#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris {

// Both tracers must be on the same scene and Embree scene.
std::pair<ForwardPass, IlluminancePass> traceForwardAndReceivers(const ForwardTracer& far,
                                                                 const IlluminanceTracer& receivers, uint64_t seed,
                                                                 long pass, long photons);

// The far field and the receivers as one progressive estimate: each pass is one photon pass for
// both (and the bidirectional receivers' camera passes). A pass's tallies travel as the far
// field's value count and values, then the receivers' photon count and values; its photons are
// the far field's. Its noise is the larger of the two; each keeps its own accumulators and checkpoints.
// The two must have the same seed and photons per pass, their tracers the same scene.
class ForwardAndReceiversEstimate final : public ProgressiveEstimate {
 public:
  ForwardAndReceiversEstimate(FarFieldEstimate& far, IlluminanceEstimate& receivers);
  PassTally trace(long pass) override;
  void add(const PassTally& pass) override;
  [[nodiscard]] long passes() const override { return far_.passes(); }
  [[nodiscard]] long photons() const override { return far_.photons(); }
  [[nodiscard]] double noise() const override;

 private:
  FarFieldEstimate& far_;
  IlluminanceEstimate& receivers_;
};

}  // namespace lampyris
