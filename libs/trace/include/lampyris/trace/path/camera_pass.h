#pragma once
// The camera pass: one backward path per pixel sample, each interaction chosen at random
// (BSDF lobes, medium scattering). At every non-specular vertex it adds the primary luminance
// (direct light, one shadow ray) and, for a photon pass to follow, stores a visibility point.
//
// What each estimator counts, so that nothing is counted twice (k = non-delta samples taken
// so far along the camera path, D = backward depth):
// - a die crossed by the path counts while k = 0 (seen directly or through delta lobes only),
//   and in plain backward mode also after a delta lobe that followed a non-delta sample;
// - a visibility point after k = D − 1 non-delta samples is `last`: it gathers every photon that
//   has had an interaction, and the path continues only through a delta lobe;
// - an earlier point gathers only photons whose every interaction was a delta lobe (caustics),
//   the path's own continuation finding the rest.
// Plain backward mode (no photons) stores nothing and never stops at a depth.
// Before its first non-delta vertex a path splits at smooth dielectrics: it follows both the
// reflection and the refraction, each with its Fresnel share per node (splitDielectric), while
// the smaller share is at least 1 % of the sample; so the few-per-cent reflections in a lens
// (ghost images of the dies) reach every sample of a pixel instead of being rare bright ones.
// A receiver camera's path (image_camera.h) starts on the receiver as on a white Lambertian
// surface: direct light there by a shadow ray, then a cosine-distributed direction that counts
// as its first non-delta sample (so dies its rays cross are never counted, the shadow ray has
// them) and not toward the depth (its first stored point has k = 1 and the depth is D + 1).
// Its pixel values are then illuminance, lx, not luminance.
// With `pathVisits` > 0 (trace: path_classes) a path also follows the parts it touches, and
// each stored point carries its camera side (CameraPathClasses) for the photons to join.
#include <vector>

#include "lampyris/core/cie.h"
#include "lampyris/trace/images/image_camera.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/path_class.h"
#include "lampyris/trace/path/path_vertex.h"
#include "lampyris/trace/path/ray_differential.h"
#include "lampyris/trace/path/surface_hit.h"
#include "lampyris/trace/path/visibility_points.h"

namespace lampyris {

struct CameraSettings {
  bool storePoints = true;  // bidirectional; never with `backward`
  bool backward = false;    // plain backward path tracing (dies found by the paths)
  int depth = 1;            // backward depth D ≥ 1
  WalkSettings walk;        // bounce limit and roulette, as the photons'
  double radiusScale = 1;   // integration radius relative to the footprint's (less blur, more noise), > 0
  int pathVisits = 0;       // stray-light path classes: the visits kept (0: none)
  // The first setting out of range, named with its value and bound.
  [[nodiscard]] Status validate() const;
};

// A camera pass's stray-light share (or a row's): its primary light by path class, as the mean
// luminance it adds over the image (Y / pixels, cd/m²) at the pixel's centre (x, y in pixels),
// and the camera side of each visibility point stored, in the points' order.
struct CameraPathClasses {
  PathTally tally;
  std::vector<PathClass> points;
};

class CameraTracer final {
 public:
  // `settings` must be valid (CameraSettings::validate).
  CameraTracer(const Scene& scene, const EmbreeScene& embree, const ImageCamera& camera, const SpectralNodes& nodes,
               const LightSampler& lights, CameraSettings settings);
  // One path through a point of `pixel`: points appended, primary luminance (XYZ, cd/m², in
  // units of the path's `weight`, the share of the pixel this sample stands for) added to
  // *primary. The sampler's first numbers place the point in the pixel, pick the path's
  // wavelength, then its first decisions; camera paths draw every number from it. The points
  // carry `tally` as their pixel when given (a pilot that keeps every sample apart).
  static constexpr uint32_t kTallyIsPixel = UINT32_MAX;
  // With settings().pathVisits > 0, `classes` (if given) gets the path's path classes.
  void tracePath(uint32_t pixel, double weight, PathSampler& sampler, std::vector<VisibilityPoint>& points,
                 XYZ& primary, uint32_t tally = kTallyIsPixel, CameraPathClasses* classes = nullptr) const;
  [[nodiscard]] const CameraSettings& settings() const { return settings_; }

 private:
  struct Path;
  struct Branches;
  // A receiver's first vertex (see the header's rules): direct light, then the path's first
  // direction.
  void startOnReceiver(Path& path, PathSampler& rng, XYZ& primary) const;
  // Does a point stored now end the path's depth?
  [[nodiscard]] bool lastPoint(const Path& path) const;
  // One step of a path: false when it ends.
  bool step(Path& path, PathSampler& rng, std::vector<VisibilityPoint>& points, XYZ& primary, Branches& pending) const;
  bool volumeVertex(Path& path, const Vec3d& x, const Material& inside, PathSampler& rng,
                    std::vector<VisibilityPoint>& points, XYZ& primary) const;
  bool surfaceVertex(Path& path, const Material* inside, PathSampler& rng, std::vector<VisibilityPoint>& points,
                     XYZ& primary, Branches& pending) const;
  // Splits the path at a dielectric (both lobes, header rules): true if it did, the reflection
  // then pending.
  bool splitAtDielectric(Path& path, const Material& mat, Branches& pending) const;
  // Multiplies T by the weight at each node of the lobe a surface scatter sampled (lobeWeightAt).
  void scaleByLobeWeights(SpectralValues& T, const SurfaceScatter& s, const ScatterRecord& how, const Material& mat,
                          const SpectralTable& specular) const;
  // Direct light and the visibility point at a non-specular surface vertex; true if the point
  // is the path's last (its continuation only through delta lobes).
  bool nonSpecularVertex(const Path& path, const Material& mat, const Material* inside, PathSampler& rng,
                         std::vector<VisibilityPoint>& points, XYZ& primary) const;
  void directAtSurface(const Path& path, const Frame& f, const Vec3d& woLocal, const Material& mat,
                       double mediumExtinction, PathSampler& rng, XYZ& primary) const;
  // Adds a primary deposit, and with path classes its class (the light met the path at `at`).
  void deposit(const Path& path, XYZ& primary, const XYZ& c, VertexEvent at) const;
  // A visibility point just stored: its camera side, with path classes.
  static void noteCameraSide(const Path& path);
  // The fraction of the disc of `radius` about a surface point that lies on surfaces facing as
  // its own does: 1 inside its triangle or when six probe rays near the rim find surface, else
  // by 16 probe rays over the disc.
  double surfaceFraction(const SurfaceHit& hit, const Frame& f, double radius, Rng& rng) const;
  // The fraction of the ball of `radius` about x (in a medium) that lies inside it, by 16 probe rays.
  double insideFraction(const Vec3d& x, double radius, Rng& rng) const;
  void directInMedium(const Path& path, const Vec3d& x, const Material& inside, PathSampler& rng, XYZ& primary) const;

  const Scene& scene_;
  const EmbreeScene& embree_;
  const ImageCamera& camera_;
  const SpectralNodes& nodes_;
  const LightSampler& lights_;
  CameraSettings settings_;
  // Per material with a specular interface: its spectrum (a mirror's reflectance, a
  // dielectric's index) at the nodes, so a specular vertex does not look it up 16 times.
  std::vector<SpectralTable> specularAtNodes_;
  // Per material: its medium's absorption coefficient at the nodes (1/mm), for the segments inside it.
  std::vector<SpectralTable> absorptionAtNodes_;
};

// Radius (mm) of the integration sphere for a footprint of width w seen at cos θ: the disc has
// the footprint's area, πR² = w²/cos θ (cos θ ≥ 0.1 so that grazing points stay local).
double integrationRadius(double footprintMm, double cosTheta);

}  // namespace lampyris
