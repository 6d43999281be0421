#pragma once
// The photon pass of the bidirectional tracer, and the forward-only image estimate.
// Photons are the photon engine's (photon_engine.h) on the image photon stream, from the same LightSampler as the far
// field's. A photon that has had at least one interaction (so the primary luminance is not counted again) adds, at
// every surface visibility point whose sphere holds its hit point (same side, same facing),
//   ΔXYZ_pixel = T_cam(λ)·f(wo_cam, wi_photon, λ)·ΔΦ·cmf(λ) / (πR²)        [cd/m² with R in m]
// and along every free flight inside a scattering medium, at every volume point whose sphere
// the flight crosses (chord ℓ),
//   ΔXYZ_pixel = T_cam(λ)·p(cos θ)·ΔΦ·cmf(λ)·ℓ / (4πR³/3)                   [track-length estimate]
// With bidirectional receivers (the receivers of `receivers` it does not bin, their flat cells
// the pixels), every free flight of a photon that has had interactions, all of them delta lobes,
// and that crosses such a receiver toward its front adds ΔΦ·cmf(λ)/A_cell (lx) to the cell it
// crosses: that light reaches the
// receiver through specular surfaces only, where no camera path from the receiver finds it
// (its shadow ray has the direct light, its visibility points the light after a diffuse event).
// With the camera side of each point (`pointClasses`, CameraPathClasses::points) and a tally, each
// deposit is also counted under its path class: the photon's parts joined with the point's
// camera side (path_class.h), Y / pixels at the pixel's centre, as the camera pass counts.
// Chunks of photons run in parallel; their deposits are merged in chunk order, so a pass is
// bit-identical for any thread count.
#include <vector>

#include "lampyris/core/cie.h"
#include "lampyris/trace/images/image_camera.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/path/path_class.h"
#include "lampyris/trace/path/photon_walk.h"
#include "lampyris/trace/path/visibility_points.h"
#include "lampyris/trace/receivers/receiver_set.h"

namespace lampyris {

struct PhotonGatherInput {
  const std::vector<VisibilityPoint>* points = nullptr;
  const VisibilityGrid* surfaceGrid = nullptr;
  const VisibilityGrid* volumeGrid = nullptr;            // null or empty: no media
  const std::vector<DirectionGuide>* guides = nullptr;   // one per light; null: unguided photons
  const ReceiverSet* receivers = nullptr;                // with bidirectional receivers; null: an image
  const std::vector<PathClass>* pointClasses = nullptr;  // with path classes: one per point
  int pathVisits = 0;                                    // with pointClasses: the visits kept
  int imageWidth = 1;                                    // with pointClasses: pixels per row
  double imagePixels = 1;                                // with pointClasses: pixels in the image
};

// What the image pilot learns of its photon pass beside the deposits (photon_balance.h): the
// rays it cast, and per tally (the pilot's samples kept apart) the Y its odd chunks of photons
// deposited. The odd and even chunks are independent halves of the pass: their difference
// measures the photons' share of the noise.
struct PhotonPassProbe {
  std::vector<float> oddY;  // per tally, sized by the caller
  long rays = 0;
};

// Adds the photon pass of `photons` photons (pass `pass`) to `pixelXyz` (one per pixel), and
// with in.pointClasses its path classes to *classes; with `probe`, fills it in.
void gatherPhotons(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                   const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass, long photons,
                   const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes = nullptr,
                   PhotonPassProbe* probe = nullptr);

// What the photons of a pass brought to the visibility points (their Y deposits, summed) by the
// cell of their direction numbers: DirectionGuide::kCells values per light, light after light
// (the pilot that guides later passes). Sums independent of the threads. With `pixelXyz`, the
// deposits are also added to it, as gatherPhotons does, and with `probe` it is filled in.
std::vector<double> photonUsefulness(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                                     const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass,
                                     long photons, const WalkSettings& walk, std::vector<XYZ>* pixelXyz = nullptr,
                                     PhotonPassProbe* probe = nullptr);

// Forward only (orthographic): photons leaving the lamp within `coneDeg` of the view direction
// are binned at the pixel their last vertex projects to: L = ΣΦ·cmf / (A_pixel·π sin²θc), the
// cone's projected solid angle ∫cos θ dω about the view (the flux a surface of luminance L sends
// through A_pixel into the cone; Ω_cone would read L·(1 + cos θc)/2, 3 % low at 20°). With
// `classes` and pathVisits > 0, each deposit also under the photon's path class (as above).
void binPhotonsIntoImage(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                         const ImageCamera& camera, double coneDeg, uint64_t seed, long pass, long photons,
                         const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes = nullptr,
                         int pathVisits = 0);

}  // namespace lampyris
