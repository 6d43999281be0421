#pragma once
// One image pass (camera paths in groups of rows, each group followed by its photons) and the
// pilot that precedes the passes (image_pilot.cpp): private to image_render.cpp's estimate.
#include <functional>
#include <optional>
#include <vector>

#include "images/camera_blocks.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/images/photon_balance.h"
#include "lampyris/trace/images/pixel_samples.h"
#include "lampyris/trace/lights/direction_guide.h"
#include "lampyris/trace/path/camera_pass.h"
#include "lampyris/trace/path/rng_streams.h"
#include "lampyris/trace/path/spectral_nodes.h"
#include "lampyris/trace/receivers/receiver_set.h"

namespace lampyris::image_pass {

constexpr double kGuideFloor = 0.2;  // the share of photons that stay uniform in direction
constexpr int kSampleBits = 16;      // a pixel's samples of a pass: at most 2^16 (stream index bits)

// The integration radii of the visibility points photons were gathered at: their mean, and
// their distribution in bins 1 % wide in log radius (from 1 nm), for percentiles.
struct RadiusTally {
  double sumMm = 0;
  long count = 0;
  std::vector<long> bins;
  void add(const std::vector<VisibilityPoint>& points);
  [[nodiscard]] double meanMm() const { return count > 0 ? sumMm / double(count) : 0.0; }
  // The radius below which a fraction q of the points lie (to the bins' 1 %), mm.
  [[nodiscard]] double quantileMm(double q) const;
};

struct PassRunner {
  const Scene& scene;
  const EmbreeScene& embree;
  const ImageCamera& camera;
  const ImageOptions& opt;
  const ImagePlan& plan;
  LightSampler lights;
  SpectralNodes nodes;
  WalkSettings walk;
  uint64_t seed;
  long largestGroup = 0;
  RadiusTally radii;
  std::vector<DirectionGuide> guides;  // one per light; empty: unguided photons
  SampleAllocation samples;            // per pixel; empty: plan.samplesPerPixel everywhere
  int pilotSamples = 0;                // per pixel in the pilot; 0: no pilot
  // Bidirectional receivers (their cells the pixels): the first photon group of a pass also
  // bins what reaches them through specular surfaces only (photon_gather.h).
  const ReceiverSet* receivers = nullptr;
  // The pilot's photon usefulness (photonUsefulness: DirectionGuide::kCells per light), kept
  // when it guides the photons.
  std::vector<double> pilotUsefulness;
  // Photons a pass traces beside the camera paths: opt.photonsPerPass unless the caller sets it
  // (an image takes the pilot's `balance`).
  long photonsPerPass;
  bool wantsBalance = false;             // an image: the pilot measures the balance (and runs for it alone)
  std::optional<PhotonBalance> balance;  // with a pilot that traced photons (photon_balance.h)

  PassRunner(const Scene& s, const EmbreeScene& e, const ImageCamera& c, const ImageOptions& o, const ImagePlan& p);
  [[nodiscard]] size_t pixels() const { return size_t(camera.width()) * size_t(camera.height()); }
  [[nodiscard]] CameraSettings cameraSettings(long pass) const;
  // Pass `pass` into `image` (one XYZ per pixel), with `classes` (trace: path_classes) its
  // light by path class (CameraPathClasses' measure); returns the photons it traced.
  long run(long pass, std::vector<XYZ>& image, PathTally* classes = nullptr);
  // The pilot (own streams, not counted; the same on every process and every resume): learns
  // the photon guides (opt.guidePhotons, with a photon pass), the samples per pixel
  // (opt.adaptiveSampling) and, with a photon pass, the photon balance (also alone: wantsBalance).
  void runPilot();
  // The camera pass of `pass` alone: direct light into `image`, every visibility point appended
  // to `points` (no cap: a receiver's, whose points go to a photon pass shared with others).
  void traceCamera(long pass, std::vector<XYZ>& image, std::vector<VisibilityPoint>& points) const;
  // The photons of one group of points (a whole pass's photons); returns how many it traced.
  // With `pointClasses` (one per point) and `classes`, their path classes too.
  long gather(long pass, const std::vector<VisibilityPoint>& points, bool firstGroup, std::vector<XYZ>& image,
              const std::vector<PathClass>* pointClasses = nullptr, PathTally* classes = nullptr);

 private:
  long tracePilotCamera(int n, std::vector<XYZ>& slot, std::vector<VisibilityPoint>& points) const;
  void traceRow(const CameraTracer& tracer, long pass, int row, std::vector<VisibilityPoint>& points,
                std::vector<XYZ>& image, CameraPathClasses* classes) const;
  // The camera pass of `pass` in blocks of rows traced in parallel, each row's points (and with
  // `withClasses` its path classes, else null) handed to `take` in row order.
  void traceRows(long pass, std::vector<XYZ>& image, bool withClasses,
                 const std::function<void(std::vector<VisibilityPoint>&, CameraPathClasses*)>& take) const;
};

// For the run plan, what the pilot found: how `who` ("image 'hv'") guides each light's photons,
// and how the adaptive allocation spread the camera samples.
std::string guideNote(const std::string& who, const Light& light, const DirectionGuide& guide, long pilotPhotons);
std::string allocationNote(const std::string& who, const PassRunner& runner);

}  // namespace lampyris::image_pass
