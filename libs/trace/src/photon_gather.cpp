#include "lampyris/trace/photon_gather.h"

#include <tbb/parallel_for.h>

#include <cassert>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>

#include "lampyris/core/cie.h"
#include "lampyris/core/sampling.h"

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
      if (path) countClass(vp, out.back().xyz, wiLocal.z * vp.wo.unpack().z > 0 ? VertexEvent::Reflected : VertexEvent::Transmitted);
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

// With path classes (`tally`), a photon's visitor follows its parts in `tracker` and counts its
// deposits there; without, it has no tracker (nothing per photon).
template <typename Visitor>
void trackClasses(Visitor& v, std::optional<PathTracker>& tracker, PathTally* tally, int visits) {
  if (!tally) return;
  v.path = &tracker.emplace(visits);
  v.classes = tally;
}

// Chunks of photons in parallel, a batch at a time; each batch's deposits are merged in chunk
// order before the next batch starts, so memory stays bounded by one batch (a photon may add to
// dozens of points) and the sums do not depend on the threads.
// With `classes`, each chunk's path classes are merged the same way; with `probe`, it is filled in.
template <typename MakeAndWalk>
void runChunks(long photons, std::vector<XYZ>& pixelXyz, PathTally* classes, PhotonPassProbe* probe,
               MakeAndWalk&& traceOne) {
  const long chunks = (photons + kChunk - 1) / kChunk;
  const size_t slots = static_cast<size_t>(std::min(chunks, kChunksPerBatch));
  std::vector<std::vector<PixelDeposit>> deposits(slots);
  std::vector<PathTally> chunkClasses(classes ? slots : 0);
  std::vector<long> rays(slots, 0);
  for (long firstChunk = 0; firstChunk < chunks; firstChunk += kChunksPerBatch) {
    const long batch = std::min(kChunksPerBatch, chunks - firstChunk);
    tbb::parallel_for(0L, batch, [&](long b) {
      const long raysBefore = EmbreeScene::raysCastOnThisThread();
      auto& out = deposits[size_t(b)];
      out.clear();
      PathTally* tally = classes ? &chunkClasses[size_t(b)] : nullptr;
      if (tally) tally->clear();
      const long first = (firstChunk + b) * kChunk, count = std::min(kChunk, photons - first);
      for (long i = 0; i < count; ++i) traceOne(uint64_t(first + i), out, tally);
      rays[size_t(b)] = EmbreeScene::raysCastOnThisThread() - raysBefore;
    });
    for (long b = 0; b < batch; ++b) {  // fixed order: sums independent of the threads
      addChunk(firstChunk + b, deposits[size_t(b)], pixelXyz, probe);
      if (probe) probe->rays += rays[size_t(b)];
      if (classes)
        for (const auto& [key, flux] : chunkClasses[size_t(b)]) (*classes)[key] += flux;
    }
  }
}

}  // namespace

void gatherPhotons(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                   const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass, long photons,
                   const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes,
                   PhotonPassProbe* probe) {
  const bool keepClasses = classes && in.pointClasses && in.pathVisits > 0;
  runChunks(photons, pixelXyz, keepClasses ? classes : nullptr, probe,
            [&](uint64_t i, std::vector<PixelDeposit>& out, PathTally* tally) {
              Rng rng(seed, kImagePhotonStream, uint64_t(pass) * uint64_t(photons) + i);
              const PhotonSample ph = lights.sampleLe(rng, double(photons), in.guides);
              GatherVisitor v{scene, nodes, in, out, cmf(ph.nm) * ph.lumens, ph.nm};
              std::optional<PathTracker> tracker;
              trackClasses(v, tracker, tally, in.pathVisits);
              walkPhoton(scene, embree, rng, ph.origin, ph.direction, ph.nm, walk, v);
            });
}

std::vector<double> photonUsefulness(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                                     const SpectralNodes& nodes, const PhotonGatherInput& in, uint64_t seed, long pass,
                                     long photons, const WalkSettings& walk, std::vector<XYZ>* pixelXyz,
                                     PhotonPassProbe* probe) {
  const size_t cells = size_t(DirectionGuide::kCells), values = cells * lights.size();
  const long chunks = (photons + kChunk - 1) / kChunk;
  std::vector<std::vector<double>> perChunk(static_cast<size_t>(chunks));
  std::vector<std::vector<PixelDeposit>> kept(pixelXyz ? size_t(chunks) : 0);
  const std::vector<DirectionGuide> uniform(lights.size());
  PhotonGatherInput unguided = in;
  unguided.guides = &uniform;  // uniform numbers, but each photon names its cell
  std::vector<long> rays(static_cast<size_t>(chunks), 0);
  tbb::parallel_for(0L, chunks, [&](long c) {
    const long raysBefore = EmbreeScene::raysCastOnThisThread();
    std::vector<double>& sums = perChunk[size_t(c)];
    sums.assign(values, 0);
    std::vector<PixelDeposit> out;
    const long first = c * kChunk, count = std::min(kChunk, photons - first);
    for (long i = 0; i < count; ++i) {
      Rng rng(seed, kImagePhotonStream, uint64_t(pass) * uint64_t(photons) + uint64_t(first + i));
      const PhotonSample ph = lights.sampleLe(rng, double(photons), unguided.guides);
      out.clear();
      GatherVisitor v{scene, nodes, unguided, out, cmf(ph.nm) * ph.lumens, ph.nm};
      walkPhoton(scene, embree, rng, ph.origin, ph.direction, ph.nm, walk, v);
      if (pixelXyz) kept[size_t(c)].insert(kept[size_t(c)].end(), out.begin(), out.end());
      if (ph.guideCell < 0) continue;
      double y = 0;
      for (const auto& d : out) y += d.xyz.Y;
      sums[size_t(ph.light) * cells + size_t(ph.guideCell)] += y;
    }
    rays[size_t(c)] = EmbreeScene::raysCastOnThisThread() - raysBefore;
  });
  std::vector<double> total(values, 0);
  for (const auto& sums : perChunk)  // chunk order: independent of the threads
    for (size_t k = 0; k < values; ++k) total[k] += sums[k];
  for (size_t c = 0; c < kept.size(); ++c) addChunk(long(c), kept[c], *pixelXyz, probe);
  if (probe) probe->rays += std::accumulate(rays.begin(), rays.end(), 0L);
  return total;
}

void binPhotonsIntoImage(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                         const ImageCamera& camera, double coneDeg, uint64_t seed, long pass, long photons,
                         const WalkSettings& walk, std::vector<XYZ>& pixelXyz, PathTally* classes,
                         int pathVisits) {
  const double cosCone = std::cos(coneDeg * kPi / 180);
  const double scale = 1.0 / (camera.pixelAreaM2() * kPi * (1 - cosCone * cosCone));
  runChunks(photons, pixelXyz, pathVisits > 0 ? classes : nullptr, nullptr,
            [&](uint64_t i, std::vector<PixelDeposit>& out, PathTally* tally) {
              Rng rng(seed, kImagePhotonStream, uint64_t(pass) * uint64_t(photons) + i);
              const PhotonSample ph = lights.sampleLe(rng, double(photons));
              BinVisitor v{camera, cosCone, scale, out, cmf(ph.nm) * ph.lumens, ph.origin};
              std::optional<PathTracker> tracker;
              trackClasses(v, tracker, tally, pathVisits);
              walkPhoton(scene, embree, rng, ph.origin, ph.direction, ph.nm, walk, v);
            });
}

}  // namespace lampyris
