#pragma once
// Illuminance receivers by photon binning or bidirectionally, and in the photon pass the
// absorption on parts (part_irradiance.h). A receiver is a rectangle that blocks
// nothing: every free flight of a forward photon (photon_walk.h's onSegment) that crosses its
// plane inside it, travelling against its normal (arriving on the normal side), adds its flux to
// the cell it crosses. A flight that ends on a surface lying in the receiver's plane (a receiver
// laid on a floor) counts: the crossing may lie past the hit by the hit's float error (1e-5 of
// the distances involved, relative, so no scene-size epsilon). Illuminance E = Φ_cell / A_cell
// (lx) per pass; the passes are summed per receiver in an ImageAccumulator (mean, per-cell
// standard error from the spread of passes, total flux with its error).
//
// Photons are the engine's forward photons (photon_engine.h, stream kForwardStream): the same
// photons as the far field's, so that a scene with both traces them once
// (traceForwardAndReceivers); a pass is bit-identical for any thread count and whichever
// process traces it.
// A bidirectional receiver (receiver_camera_pass.h) is left out of the binning: its cells get
// what its own camera pass and photons find, in the same passes of the same estimate.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "lampyris/core/statistics.h"
#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/images/image_accumulator.h"
#include "lampyris/trace/path/batch_moments.h"
#include "lampyris/trace/path/path_class_report.h"
#include "lampyris/trace/path/progressive.h"
#include "lampyris/trace/receivers/part_irradiance.h"
#include "lampyris/trace/receivers/receiver_set.h"

namespace lampyris {

class ReceiverCameraPasses;

// How the light a photon brings to a receiver got there: straight from its source, through
// specular surfaces only (delta lobes: mirrors, smooth dielectrics), or after at least one
// diffuse event (a non-delta lobe or a scattering in a medium).
enum Arrival : uint8_t { kArrivedDirect, kArrivedSpecular, kArrivedDiffuse };

// One photon flight's flux on one cell (flat index).
struct ReceiverDeposit {
  uint32_t cell;
  uint8_t arrival;  // Arrival
  XYZ lumens;
};

// One photon's absorption on one part patch.
struct PatchDeposit {
  uint32_t patch;
  double watts;
};

struct IlluminancePass {
  std::vector<XYZ> cellLumens;     // flat, per ReceiverSet cell
  std::vector<double> patchWatts;  // per PartPatches patch (empty without part irradiance)
  long photons = 0, segments = 0;
  // With `trace: path_classes`: per receiver, its lumens by path class (u, v: the crossed
  // cell's centre, mm); empty otherwise.
  std::vector<PathTally> classes;
  // Per receiver, its lumens (Y) by Arrival.
  std::vector<std::array<double, 3>> arrivedLm;
  // The pass's batches (batch_moments.h), kBatchPhotons photons each: Σ S_c²/n_c of the cells'
  // lumens (Y) then of each receiver's total (cellCount() + receivers entries, lm²), and of the
  // patches' watts then of each part's total (patchCount() + partCount(), W²).
  long batches = 0;
  std::vector<double> cellSquares, patchSquares;
};

class IlluminanceTracer final {
 public:
  // With `parts`, the same photons' absorption on them is tallied too.
  IlluminanceTracer(const Scene& scene, const EmbreeScene& embree, const ReceiverSet& receivers,
                    const PartPatches* parts = nullptr);
  // No photons (an empty pass) when no receiver is binned and there are no parts.
  [[nodiscard]] IlluminancePass tracePass(uint64_t seed, long pass, long photons) const;
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const EmbreeScene& embree() const { return embree_; }
  [[nodiscard]] const ReceiverSet& receivers() const { return receivers_; }
  [[nodiscard]] const PartPatches* parts() const { return parts_; }
  [[nodiscard]] bool keepsPathClasses() const { return pathVisits_ > 0; }
  [[nodiscard]] int pathVisits() const { return pathVisits_; }
  // Whether a pass traces photons at all: a receiver is binned, or parts absorb.
  [[nodiscard]] bool tracesPhotons() const;
  // The receiver of each flat cell, the part of each patch.
  [[nodiscard]] const std::vector<uint32_t>& cellOwners() const { return cellOwner_; }
  [[nodiscard]] const std::vector<uint32_t>& patchOwners() const { return patchOwner_; }

 private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const ReceiverSet& receivers_;
  const PartPatches* parts_;
  LightSampler lights_;
  WalkSettings walk_;
  int pathVisits_ = 0;                            // 0: no path classes
  std::vector<uint32_t> cellOwner_, patchOwner_;  // the receiver of each cell, the part of each patch
};

// The receivers (and part irradiance) as one progressive estimate. A pass is the tracer's photon
// pass and the bidirectional receivers' camera passes with their shared photons
// (ReceiverCameraPasses, made here from the scene's image settings, ImageOptions). A pass's tallies travel as the flat
// cells' XYZ lumens (a bidirectional receiver's lx times the cell's area), the patches' watts, the segments traced,
// then (with path classes) each receiver's PathTally (packPathTally); its photons are all it traced. Its noise is the
// largest of the receivers' (each the RMS relative standard error over its lit cells, the images' measure: imageNoise)
// and part irradiance's (partIrradianceNoise). Path classes are kept for binned receivers only.
class IlluminanceEstimate final : public ProgressiveEstimate {
 public:
  IlluminanceEstimate(const IlluminanceTracer& tracer, uint64_t seed, long photonsPerPass);
  ~IlluminanceEstimate() override;
  PassTally trace(long pass) override;
  // Pass `pass` from its photon pass traced elsewhere (shared with the far field): the
  // bidirectional receivers' camera passes are traced here.
  [[nodiscard]] PassTally pack(IlluminancePass photons, long pass);
  void add(const PassTally& pass) override;
  [[nodiscard]] const IlluminanceTracer& tracer() const { return tracer_; }
  [[nodiscard]] uint64_t seed() const { return seed_; }
  [[nodiscard]] long photonsPerPass() const { return photonsPerPass_; }
  [[nodiscard]] long passes() const override { return acc_.front().passes(); }
  [[nodiscard]] long photons() const override { return acc_.front().photons(); }
  [[nodiscard]] double noise() const override { return noise_; }
  // One per receiver, in the scene's order, then part irradiance's when the tracer has parts
  // (checkpoints restore them; then call refresh()).
  [[nodiscard]] std::vector<ImageAccumulator>& accumulators() { return acc_; }
  [[nodiscard]] const std::vector<ImageAccumulator>& accumulators() const { return acc_; }
  [[nodiscard]] const ImageAccumulator* partAccumulator() const { return tracer_.parts() ? &acc_.back() : nullptr; }
  // Per receiver, its path classes (empty when the tracer keeps none).
  [[nodiscard]] std::vector<PathClassAccumulator>& pathClasses() { return paths_; }
  [[nodiscard]] const std::vector<PathClassAccumulator>& pathClasses() const { return paths_; }
  // Accumulator i from a checkpoint: refused when its cells or (bidirectional) its paths per
  // cell differ from this run's. Then call refresh().
  [[nodiscard]] Status restore(size_t i, const ImageTallies& tallies);
  void refresh();
  [[nodiscard]] long ownSegments() const { return ownSegments_; }
  // The bidirectional receivers' camera passes; null when every receiver is binned.
  [[nodiscard]] const ReceiverCameraPasses* cameraPasses() const { return cameras_.get(); }

 private:
  const IlluminanceTracer& tracer_;
  uint64_t seed_;
  long photonsPerPass_;
  std::unique_ptr<ReceiverCameraPasses> cameras_;
  std::vector<ImageAccumulator> acc_;
  std::vector<PathClassAccumulator> paths_;
  long ownSegments_ = 0;
  double noise_ = INFINITY;
};

// One receiver's map and its figures. Uniformity is min/mean over all cells (U₀ of lighting
// practice).
struct IlluminanceMap {
  std::string name;
  int cellsU = 0, cellsV = 0;
  double widthMm = 0, heightMm = 0;
  std::vector<Vec2d> cellCentreMm;        // along right, up from the centre
  std::vector<double> X, Y, Z, relNoise;  // lx (Y: illuminance), row-major from the top-left cell
  double meanLx = 0, minLx = 0, maxLx = 0, uniformity = 0;
  double fluxLm = 0, fluxSigmaLm = 0;  // on the receiver
  double noise = INFINITY;
  long passes = 0, photons = 0;
  ReceiverMethod method = ReceiverMethod::Photons;  // how it was computed
  // How relNoise and fluxSigmaLm were estimated (binned: the photon batches; bidirectional: the
  // spread of the passes) and with how many degrees of freedom.
  NoiseMethod noiseMethod = NoiseMethod::PassSpread;
  double noiseDof = 0;
  // Cell i's interval at `confidence`: the photon-tally interval when binned, value ± t·σ when
  // bidirectional (its cells are camera estimates); [0, ∞] while the noise is unknown.
  [[nodiscard]] Interval interval(size_t i, double confidence = 0.95) const;
  std::optional<PathClassReport> pathClasses;  // with `trace: path_classes`, binned receivers
};
IlluminanceMap illuminanceMap(const ReceiverSet& receivers, size_t r, const ImageAccumulator& acc);

// Each receiver's method, its `auto` resolved: photons when path classes are kept (only binning
// keeps them), else by a pilot of `pilotPhotons` binned photons (own streams, the same on every
// process and resume): bidirectional when at least kBidirectionalShare of the receiver's pilot
// flux arrived directly or after a diffuse event, the light its shadow rays and visibility
// points find (shadow rays give direct light almost without noise; a visibility point gathers
// every photon that lands on the wall it sees, where binning waits for photons to cross the
// cell); photon binning when the light comes mostly through specular surfaces alone (a lens, a
// reflector), which bidirectional receivers bin too, so that its camera paths would cost without
// helping, or when no pilot photon reached the receiver.
constexpr double kBidirectionalShare = 0.5;
struct ReceiverChoice {
  ReceiverMethod method = ReceiverMethod::Photons;  // never Auto
  bool piloted = false;
  std::array<double, 3> share{};  // of the pilot's flux on the receiver, by Arrival (piloted only)
  std::string note;               // one line for the run plan: the method and why
};
std::vector<ReceiverChoice> chooseReceiverMethods(const Scene& scene, const EmbreeScene& embree, uint64_t seed,
                                                  long pilotPhotons);

}  // namespace lampyris
