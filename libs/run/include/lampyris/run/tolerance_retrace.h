#pragma once
// The tolerances that change light paths (source position and tilt, rigid moves of parts,
// material reflectance and transmittance), drawn per sample, applied to the scene and traced.
//
// Common random numbers: every sample is traced with the nominal run's seed, passes and photons
// per pass, so photon i of pass p takes the same random stream (seed, kForwardStream, p·N + i)
// in every sample; the difference between two samples is the geometry's, not the photons'.
// Each sample keeps its per-source tallies, so the flux and colour draws of the sample still
// recombine exactly. No perturbation shortcut: a reflectance scale is not linear in the far
// field once a path meets the material twice, so materials are re-traced too.
#include <functional>
#include <vector>

#include "lampyris/core/rng.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/far_field/source_far_field.h"

namespace lampyris::app {

struct ToleranceVariable;

// The drawn quantities of the re-traced tolerances, in draw order (after flux and colour).
std::vector<ToleranceVariable> retracedVariables(const Tolerances& tol);

// The trace of one sample: how many passes of how many photons, from which seed.
struct SampleTraceBudget {
  uint64_t seed = 1;
  long passes = 1, photonsPerPass = 1;
  // A stop request (Ctrl-C): a sample then ends after its current pass, and the caller drops
  // the study. Null: never.
  std::function<bool()> interrupted;
};

class SampleRetracer final {
 public:
  // Keeps the nominal positions, frames, meshes and material parameters of what may move.
  SampleRetracer(Scene& scene, SampleTraceBudget budget);
  ~SampleRetracer();  // the scene back at its nominal state
  SampleRetracer(const SampleRetracer&) = delete;
  SampleRetracer& operator=(const SampleRetracer&) = delete;

  // Draws the sample's moves from `rng` (two numbers per value), appends their values to
  // `values`, applies them and traces the sample's far field.
  Result<const SourceFarFieldAccumulator*> trace(Rng& rng, std::vector<double>& values);
  [[nodiscard]] double seconds() const { return seconds_; }
  [[nodiscard]] long samplesTraced() const { return traced_; }

 private:
  Status apply(const std::vector<double>& moves);
  // Each takes its values from `v` and advances it past them.
  void moveSource(const SourceTolerance& t, const double*& v);
  void movePart(const PartTolerance& t, const double*& v);
  Status setMaterial(const MaterialTolerance& t, const double* v);

  Scene& scene_;
  SampleTraceBudget budget_;
  std::vector<Vec3d> sourcePosition_;
  std::vector<Frame> sourceFrame_;
  std::vector<std::vector<Vec3d>> partPositions_, partNormals_;  // per scene part
  std::vector<MaterialParameters> materialParameters_;           // per scene material
  std::optional<SourceFarFieldAccumulator> far_;
  double seconds_ = 0;
  long traced_ = 0;
};

}  // namespace lampyris::app
