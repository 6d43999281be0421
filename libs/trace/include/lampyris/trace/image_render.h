#pragma once
// Lit-appearance images: the entry point the run pipeline calls (DESIGN.md section 4).
// A pass is a camera pass (in groups of rows, each group holding at most maxVisibilityPoints
// points) followed, per group, by a photon pass; pass after pass until the noise target, the
// time limit or the pass limit. Each pass is an independent estimate of every pixel; the
// result is their mean and the noise the standard error from their spread.
//
//   method  Bidirectional : camera pass with visibility points + photon pass
//           BackwardOnly  : plain backward path tracing (shadow rays, dies hit by the paths)
//           ForwardOnly   : photons binned into pixels (orthographic images only)
//           Auto          : the run plan (planImage) chooses
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/cie.h"
#include "lampyris/trace/embree_scene.h"
#include "lampyris/trace/progressive.h"

namespace lampyris {

enum class ImageMethod { Auto, Bidirectional, BackwardOnly, ForwardOnly };
std::string toString(ImageMethod m);
// "auto" | "bidirectional" | "backward" | "forward" (the trace: method key).
Result<ImageMethod> imageMethodFromString(const std::string& s);

struct ImageStats {
  double meanCdM2 = 0, maxCdM2 = 0;        // over lit pixels / over all
  double meanAllCdM2 = 0;                   // over all pixels
  double uniformityMinMax = 0, uniformityMinMean = 0;   // over lit pixels
  long litPixels = 0;
  double litThresholdCdM2 = 0;              // lit: Y ≥ 5% of the 99.5th percentile
};
ImageStats imageStatistics(const std::vector<double>& Y);

struct ImagePlan {
  ImageMethod method = ImageMethod::Bidirectional;
  bool photonPass = false, media = false;
  std::vector<std::string> notes;   // one line each, for the console and run.json
};

// An image's accumulated tallies after whole passes (what a checkpoint holds): per-pixel sums
// of X, Y, Z (cd/m²) and of Y², the per-pass image totals Σ L·A (cd) and their squares.
struct ImageTallies {
  long passes = 0, photons = 0;
  std::vector<double> sumX, sumY, sumZ, sumYY;
  XYZ sumI, sumII;
};

struct ImageOptions {
  ImageMethod method = ImageMethod::Auto;
  uint64_t seed = 1;
  uint64_t streamSalt = 0;          // distinct per image of one run (e.g. its index)
  long photonsPerPass = 1'000'000;
  int samplesPerPixel = 1;
  long minPasses = 4, maxPasses = 1'000'000;
  double targetNoise = 0.01, maxSeconds = 120;
  int backwardDepth = 1;
  double radiusScale = 1;           // integration spheres relative to the pixel footprint
  long maxVisibilityPoints = 10'000'000;
  int maxBounces = 1000;
  double forwardConeDeg = 2.0;      // ForwardOnly acceptance half-angle
  std::function<bool()> interrupted;
  // Called after every pass with the pass count, the seconds so far and the current mean Y.
  std::function<void(long passes, double seconds, const std::vector<double>& meanY)> afterPass;
  bool showProgress = false;
  // Several processes (MPI): rank r of `ranks` traces passes r, r + ranks, …; after each round
  // allGather (collective) gives every rank all ranks' vectors in rank order, and every rank
  // adds every pass in pass order, so all take the same stop decision and, for a given number
  // of passes, hold the one-process result bit for bit. Null: one process.
  int rank = 0, ranks = 1;
  std::function<std::vector<std::vector<double>>(const std::vector<double>&)> allGather;
  // Checkpoints: called after every round with the tallies so far (every rank holds the same);
  // resumeFrom continues a stopped image at its next pass (same scene and settings).
  std::function<void(const ImageTallies&)> checkpoint;
  const ImageTallies* resumeFrom = nullptr;
};
// The scene's trace settings as image options (method, noise, time, seed, depth, caps).
ImageOptions imageOptionsFromScene(const Scene& scene);

// I(d) = Σ L·A_pixel over an orthographic image (cd), its standard error from the spread of
// the per-pass totals (the pixels of one pass are correlated: they share photons).
struct ImageIntensity {
  double cd = 0, sigma = 0;     // Y
  double X = 0, Z = 0, sigmaX = 0, sigmaZ = 0;   // the same for X and Z (chromaticity)
};

struct ImageResult {
  std::string name;
  int width = 0, height = 0;
  double pixelMm = 0;               // orthographic; 0 for perspective
  std::vector<double> X, Y, Z;      // cd/m², row-major from the top-left pixel
  std::vector<double> relNoise;     // per pixel, of Y (0 where dark)
  ImagePlan plan;
  ImageStats stats;
  long passes = 0, photons = 0, visibilityPoints = 0;   // visibility points: largest group
  std::vector<long> passesPerRank;  // how the passes were shared out (one entry per MPI rank)
  long resumedFromPass = 0;         // passes taken from a checkpoint
  double noise = INFINITY, seconds = 0;
  StopReason reason = StopReason::PassLimit;
  ImageIntensity intensity;         // orthographic images only
};

// What the images of this scene need (the run plan's part for one image): no photon pass when
// the camera sees only specular surfaces or when no light can reach what it sees after an
// interaction (then plain backward tracing finishes alone); no volume estimate without media.
ImagePlan planImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                    const IntensityDetector* frame, ImageMethod requested);

Result<ImageResult> renderImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                                const IntensityDetector* frame, const ImageOptions& options);

// The image noise used by the stop rule: RMS of the per-pixel relative standard error over
// the lit pixels (imageStatistics' threshold).
double imageNoise(const std::vector<double>& Y, const std::vector<double>& relNoise);

}  // namespace lampyris
