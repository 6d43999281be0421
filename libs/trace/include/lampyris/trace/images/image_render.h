#pragma once
// Lit-appearance images: the entry point the run pipeline calls (docs/architecture.md).
// A pass is a camera pass (in groups of rows, each group holding at most maxVisibilityPoints
// points) followed, per group, by a photon pass; the progressive driver repeats passes until
// the noise target, the time limit or the pass limit. How the method is chosen: image_plan.h;
// how passes are summed and their noise estimated: image_accumulator.h.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/trace/images/image_accumulator.h"
#include "lampyris/trace/images/image_plan.h"
#include "lampyris/trace/images/photon_balance.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/path_class_report.h"
#include "lampyris/trace/path/progressive.h"

namespace lampyris {

struct ImageOptions {
  ImageMethod method = ImageMethod::Auto;
  uint64_t seed = 1;
  uint64_t streamSalt = 0;  // distinct per image of one run (e.g. its index)
  // The photons of the pilot and, for an image with a photon pass, the most a pass traces: the
  // plan balances them against the camera samples from the pilot (photon_balance.h), unless
  // imagePhotonsPerPass ≥ 1 fixes them.
  long photonsPerPass = 1'000'000;
  long imagePhotonsPerPass = 0;
  int samplesPerPixel = 0;  // ≥ 1, or 0 for the plan's choice (choosePixelSamples)
  StageLimits limits;
  int backwardDepth = 1;
  double radiusScale = 1;  // integration spheres relative to the pixel footprint
  // Progressive radius reduction (SPPM's α, Knaus & Zwicker 2011): pass p's spheres have
  // radius² × ∏_{k=1..p} (k + α)/(k + 1), so the blur of the mean over passes vanishes as
  // passes grow; 1 keeps the radius fixed. In (0, 1].
  double radiusAlpha = 1;
  // Photons aimed, after a pilot, where they reach visibility points (direction_guide.h).
  bool guidePhotons = true;
  // Camera samples spread by a pilot where the lit pixels vary most (pixel_samples.h), the
  // same total as samplesPerPixel everywhere.
  bool adaptiveSampling = true;
  long maxVisibilityPoints = 10'000'000;
  int maxBounces = 1000;
  double forwardConeDeg = 2.0;  // ForwardOnly acceptance half-angle
  std::function<bool()> interrupted;
  // Called after every round with the pass count, the seconds so far and the current mean Y.
  std::function<void(long passes, double seconds, const std::vector<double>& meanY)> afterPass;
  std::function<void(const DriverProgress&)> progress;  // after every round (the app prints)
  const PassExchange* exchange = nullptr;               // several processes (MPI); null: one
  // Checkpoints: called after every round with the tallies so far (every rank holds the same);
  // resumeFrom continues a stopped image at its next pass (same scene and settings).
  std::function<void(const ImageTallies&)> checkpoint;
  const ImageTallies* resumeFrom = nullptr;
  // With `trace: path_classes`: where the image's classes are summed (the caller checkpoints
  // and restores it beside the tallies: it must hold as many passes as resumeFrom); null: the
  // image keeps its own.
  PathClassAccumulator* pathClasses = nullptr;
  // The first option out of range, named with its value and bound.
  [[nodiscard]] Status validate() const;
};
// The scene's trace settings as image options (method, noise, time, seed, depth, caps).
ImageOptions imageOptionsFromScene(const Scene& scene);

struct ImageResult {
  std::string name;
  std::string function;  // the lamp function it shows (a `functions:` scene); "": every source at its flux_lm
  int width = 0, height = 0;
  double pixelMm = 0;            // orthographic; 0 for perspective
  std::vector<double> X, Y, Z;   // cd/m², row-major from the top-left pixel
  std::vector<double> relNoise;  // per pixel, of Y (0 where dark)
  // The degrees of freedom of relNoise and of the intensity's sigma: passes − 1 (the visibility
  // points of a pass are shared, so only passes are independent); intervals take the Student t
  // factor of these (core intervalFactor).
  double noiseDof = 0;
  ImagePlan plan;
  ImageStats stats;
  long passes = 0, photons = 0, visibilityPoints = 0;  // visibility points: largest group
  long photonsPerPass = 0;                             // of each group of a pass (0: no photon pass)
  std::optional<PhotonBalance> photonBalance;          // what the pilot measured for that choice
  std::vector<long> passesPerRank;                     // how the passes were shared out (one entry per MPI rank)
  long resumedFromPass = 0;                            // passes taken from a checkpoint
  double noise = INFINITY, seconds = 0;
  // Integration radii relative to the pixel footprint: the mean over the passes (the blur of
  // the result) and the last pass's.
  double radiusScaleMean = 0, radiusScaleLast = 0;
  // The integration radii at the visibility points this process gathered photons at (every
  // pass, every group), mm: their mean and 95th percentile, the blur bound in length (0: none).
  double pointRadiusMeanMm = 0, pointRadiusP95Mm = 0;
  StopReason reason = StopReason::PassLimit;
  ImageIntensity intensity;  // orthographic images only
  // Camera samples of each pixel in every pass (adaptive sampling); empty: plan.samplesPerPixel
  // everywhere. pilotSamples: per pixel in the pilot (0: none).
  std::vector<uint16_t> samplesPerPixel;
  int pilotSamples = 0;
  // With `trace: path_classes`: the image's light by the parts it went through (bidirectional
  // images, backward and forward), as the mean luminance each class adds over the image.
  std::optional<PathClassReport> pathClasses;
};

// Pass p's radius factor for radius reduction α (1 at p = 0 and for α = 1).
double radiusShrink(double alpha, long pass);

Result<ImageResult> renderImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                                const IntensityDetector* frame, const ImageOptions& options);

}  // namespace lampyris
