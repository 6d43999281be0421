#include "lampyris/trace/images/photon_gather.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>

#include "lampyris/core/cie.h"
#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/photon_engine.h"
#include "lampyris/trace/path/rng_streams.h"

namespace lampyris {

namespace {

constexpr long kChunk = 2048;
constexpr long kChunksPerBatch = 32;
constexpr double kPi = std::numbers::pi;
constexpr double kMm2PerM2 = 1e6;

struct PixelDeposit {
  uint32_t pixel;
  XYZ xyz;
};

struct GatherVisitor {
  const Scene& scene;
  const SpectralNodes& nodes;
  const PhotonGatherInput& in;
  std::vector<PixelDeposit>& out;
  XYZ carried;  // lumens·cmf(λ) as emitted
  double nm;
  bool allDelta = true;
  long flights = 0;
  PathTracker* path = nullptr;  // with path classes: the photon's parts, and where they count
  PathTally* classes = nullptr;

  void countClass(const VisibilityPoint& vp, const XYZ& xyz, VertexEvent at) const {
    const PathClass& cameraSide = (*in.pointClasses)[size_t(&vp - in.points->data())];
    const PathClass key = joinPathClasses(path->current(), cameraSide, at, in.pathVisits);
    addToImageClass(*classes, key, xyz.Y, vp.pixel, uint32_t(in.imageWidth), in.imagePixels);
  }
  void onSurface(const SurfaceHit& hit, const Vec3d& wo, double throughput, int bounce) {
    if (path) path->hit(hit.part);
    if (bounce < 1 || !in.surfaceGrid->holds(hit.material)) return;
    const XYZ flux = carried * throughput;
    in.surfaceGrid->forEachContaining(hit.p, [&](const VisibilityPoint& vp) {
      if (!vp.last && !allDelta) return;
      if (dot(vp.ng.unpack(), hit.ng) < 0.5) return;  // another face (a corner, a plate's back)
      const Frame f = vp.frame();
      const Vec3d wiLocal = f.toLocal(wo);
      const double fr = scene.materials[vp.material]->bsdf->eval(vp.wo.unpack(), wiLocal, nm, TransportMode::Radiance);
      if (!(fr > 0)) return;
      const double r = double(vp.radius);
      const double k = fr * nodes.interpolate(vp.throughput, nm) * kMm2PerM2 / (kPi * r * r);
      out.push_back({vp.pixel, flux * k});
      assert(isFinite(out.back().xyz) && "photon pass: a NaN or Inf reached an image deposit");
      if (path)
        countClass(vp, out.back().xyz,
                   wiLocal.z * vp.wo.unpack().z > 0 ? VertexEvent::Reflected : VertexEvent::Transmitted);
    });
  }
  void onMediumSegment(const Vec3d& from, const Vec3d& dir, double len, double throughput, uint32_t medium,
                       int bounce) {
    if (bounce < 1 || !in.volumeGrid || !in.volumeGrid->holds(medium) || !std::isfinite(len)) return;
    const Medium& m = scene.materials[medium]->medium;
    const double sigmaA = m.absorptionPerMm(nm);
    in.volumeGrid->forEachCrossed(from, dir, len, [&](const VisibilityPoint& vp, double t0, double t1) {
      if (vp.material != medium || (!vp.last && !allDelta)) return;
      const double r = double(vp.radius);
      const double phase = henyeyGreensteinPdf(dot(dir, vp.wo.unpack()), m.g);
      const double att = std::exp(-sigmaA * 0.5 * (t0 + t1));
      const double k = phase * (t1 - t0) * att * throughput * nodes.interpolate(vp.throughput, nm) * kMm2PerM2 /
                       (4.0 / 3.0 * kPi * r * r * r);
      out.push_back({vp.pixel, carried * k});
      assert(isFinite(out.back().xyz) && "photon pass: a NaN or Inf reached a volume deposit");
      if (path) countClass(vp, out.back().xyz, VertexEvent::None);
    });
  }
  void onSegment(const Vec3d& o, const Vec3d& dir, double lengthMm, double throughput) {
    if (flights++ == 0 || !allDelta || !in.receivers) return;  // direct flights are the shadow rays'
    for (size_t r = 0; r < in.receivers->size(); ++r) {
      if (in.receivers->binned(r)) continue;
      const long c = in.receivers->crossing(r, o, dir, lengthMm);
      if (c < 0) continue;
      out.push_back({uint32_t(c), carried * (throughput / in.receivers->cellAreaM2(r))});
      assert(isFinite(out.back().xyz) && "photon pass: a NaN or Inf reached a receiver deposit");
    }
  }
  void onBsdfSample(unsigned flags) {
    allDelta = allDelta && (flags & kSpecular) != 0;
    if (path) path->scattered(flags);
  }
  void onMediumScatter(const Vec3d&, const Vec3d&, double, uint32_t) { allDelta = false; }
  void onEscape(const Vec3d&, double) {}
  void onEnd(PhotonEnd, double) {}
};

struct BinVisitor {
  const ImageCamera& camera;
  double cosCone, scale;  // scale = 1 / (A_pixel·π sin²θc), the cone's projected solid angle
  std::vector<PixelDeposit>& out;
  XYZ carried;
  Vec3d lastPoint;
  PathTracker* path = nullptr;  // with path classes: the photon's parts, and where they count
  PathTally* classes = nullptr;
  void onSurface(const SurfaceHit& hit, const Vec3d&, double, int) {
    lastPoint = hit.p;
    if (path) path->hit(hit.part);
  }
  void onBsdfSample(unsigned flags) {
    if (path) path->scattered(flags);
  }
  void onMediumScatter(const Vec3d& at, const Vec3d&, double, uint32_t) { lastPoint = at; }
  void onEscape(const Vec3d& dir, double throughput) {
    if (dot(dir, camera.toObserver()) < cosCone) return;
    double x = 0, y = 0;
    camera.project(lastPoint, &x, &y);
    if (!(x >= 0 && y >= 0 && x < camera.width() && y < camera.height())) return;
    out.push_back({uint32_t(int(y) * camera.width() + int(x)), carried * (throughput * scale)});
    assert(isFinite(out.back().xyz) && "forward image: a NaN or Inf reached a pixel deposit");
    if (path)
      addToImageClass(*classes, path->current(), out.back().xyz.Y, out.back().pixel, uint32_t(camera.width()),
                      double(camera.width()) * double(camera.height()));
  }
  void onEnd(PhotonEnd, double) {}
};

// A chunk's deposits into the pixels, and into the probe's odd half when the chunk is odd.
void addChunk(long chunk, const std::vector<PixelDeposit>& deposits, std::vector<XYZ>& pixelXyz,
              PhotonPassProbe* probe) {
  for (const auto& d : deposits) pixelXyz[d.pixel] += d.xyz;
  if (!probe || chunk % 2 == 0) return;
  for (const auto& d : deposits) probe->oddY[d.pixel] += float(d.xyz.Y);
}

// A chunk of an image's photons: its deposits and, with path classes, the photon's parts and
// their classes.
struct PixelChunk {
  std::vector<PixelDeposit> deposits;
  PathTally classes;
  PathTracker tracker{1};
};

// With path classes (`classes`), a photon's visitor follows its parts in the chunk's tracker and
// counts its deposits there; without, it has no tracker (nothing per photon).
template <typename Visitor>
Visitor& trackClasses(Visitor& v, PixelChunk& c, const PathTally* classes) {
  if (!classes) return v;
  c.tracker.reset();
  v.path = &c.tracker;
  v.classes = &c.classes;
  return v;
}

// The deposits of a pixel detector's chunks into the pixels, their classes into the tally and
// their rays into the probe, in chunk order.
struct PixelSink {
  std::vector<XYZ>& pixelXyz;
  PathTally* classes;
  PhotonPassProbe* probe;
  int pathVisits;
  [[nodiscard]] PixelChunk newChunk() const { return PixelChunk{.tracker = PathTracker(std::max(1, pathVisits))}; }
  void reduce(PixelChunk& c, const ChunkInfo& info) {
    addChunk(info.index, c.deposits, pixelXyz, probe);
    if (probe) probe->rays += info.rays;
    if (classes)
      for (const auto& [key, flux] : c.classes) (*classes)[key] += flux;
  }
};

// The bidirectional photon pass: deposits at visibility points and bidirectional receivers.
struct GatherDetector : PixelSink {
  using Chunk = PixelChunk;
  const Scene& scene;
  const SpectralNodes& nodes;
  const PhotonGatherInput& in;
  [[nodiscard]] GatherVisitor visitor(Chunk& c, const PhotonSample& ph) const {
    GatherVisitor v{scene, nodes, in, c.deposits, cmf(ph.nm) * ph.lumens, ph.nm};
    return trackClasses(v, c, classes);
  }
};

// A photon pass's deposits by the cell of each photon's direction numbers (the guides' pilot).
struct UsefulnessChunk {
  std::vector<double> sums;                // [light · cells + cell]
  std::vector<PixelDeposit> photon, kept;  // this photon's deposits; all, when they are kept
};
struct UsefulnessDetector {
  using Chunk = UsefulnessChunk;
  const Scene& scene;
  const SpectralNodes& nodes;
  const PhotonGatherInput& in;
  size_t values;
  bool keep;
  std::vector<double> total;
  std::vector<XYZ>* pixelXyz;
  PhotonPassProbe* probe;
  [[nodiscard]] Chunk newChunk() const { return Chunk{std::vector<double>(values, 0.0), {}, {}}; }
  [[nodiscard]] GatherVisitor visitor(Chunk& c, const PhotonSample& ph) const {
    c.photon.clear();
    return GatherVisitor{scene, nodes, in, c.photon, cmf(ph.nm) * ph.lumens, ph.nm};
  }
  void endPhoton(Chunk& c, const GatherVisitor&, const PhotonSample& ph) const {
    if (keep) c.kept.insert(c.kept.end(), c.photon.begin(), c.photon.end());
    if (ph.guideCell < 0) return;
    double y = 0;
    for (const auto& d : c.photon) y += d.xyz.Y;
    c.sums[size_t(ph.light) * size_t(DirectionGuide::kCells) + size_t(ph.guideCell)] += y;
  }
  void reduce(Chunk& c, const ChunkInfo& info) {
    for (size_t k = 0; k < values; ++k) total[k] += c.sums[k];
    if (keep) addChunk(info.index, c.kept, *pixelXyz, probe);
    if (probe) probe->rays += info.rays;
  }
};

// Forward images: photons leaving within the cone, binned where their last vertex projects.
struct BinDetector : PixelSink {
  using Chunk = PixelChunk;
  const ImageCamera& camera;
  double cosCone, scale;
  [[nodiscard]] BinVisitor visitor(Chunk& c, const PhotonSample& ph) const {
    BinVisitor v{camera, cosCone, scale, c.deposits, cmf(ph.nm) * ph.lumens, ph.origin};
    return trackClasses(v, c, classes);
  }
};

// Image photon passes run a batch of chunks at a time: a photon may add to dozens of points, so
// memory stays bounded by one batch.
PhotonPassSpec imagePhotonPass(uint64_t seed, long pass, long photons, const std::vector<DirectionGuide>* guides) {
  return {.seed = seed,
          .stream = kImagePhotonStream,
          .pass = pass,
          .photons = photons,
          .chunkPhotons = kChunk,
          .chunksInFlight = kChunksPerBatch,
          .guides = guides};
}

}  // namespace

void gatherPhotons(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                   const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass, long photons,
                   const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes, PhotonPassProbe* probe) {
  const bool keepClasses = classes && in.pointClasses && in.pathVisits > 0;
  GatherDetector gather{{pixelXyz, keepClasses ? classes : nullptr, probe, in.pathVisits}, scene, nodes, in};
  PhotonEngine(scene, embree, lights, walk).trace(imagePhotonPass(seed, pass, photons, in.guides), gather);
}

std::vector<double> photonUsefulness(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                                     const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass,
                                     long photons, const WalkSettings& walk, std::vector<XYZ>* pixelXyz,
                                     PhotonPassProbe* probe) {
  const size_t values = size_t(DirectionGuide::kCells) * lights.size();
  const std::vector<DirectionGuide> uniform(lights.size());
  PhotonGatherInput unguided = in;
  unguided.guides = &uniform;  // uniform numbers, but each photon names its cell
  UsefulnessDetector useful{scene,    nodes, unguided, values, pixelXyz != nullptr, std::vector<double>(values, 0.0),
                            pixelXyz, probe};
  PhotonPassSpec spec = imagePhotonPass(seed, pass, photons, &uniform);
  spec.chunksInFlight = 0;
  PhotonEngine(scene, embree, lights, walk).trace(spec, useful);
  return std::move(useful.total);
}

void binPhotonsIntoImage(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                         const ImageCamera& camera, double coneDeg, uint64_t seed, long pass, long photons,
                         const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes, int pathVisits) {
  const double cosCone = std::cos(coneDeg * kPi / 180);
  const double scale = 1.0 / (camera.pixelAreaM2() * kPi * (1 - cosCone * cosCone));
  BinDetector bin{{pixelXyz, pathVisits > 0 ? classes : nullptr, nullptr, pathVisits}, camera, cosCone, scale};
  PhotonEngine(scene, embree, lights, walk).trace(imagePhotonPass(seed, pass, photons, nullptr), bin);
}

}  // namespace lampyris
