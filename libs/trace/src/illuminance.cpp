#include "lampyris/trace/illuminance.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace lampyris {

namespace {

// What the receivers need of one photon: its free flights (and, with path classes, the parts
// it hit); part irradiance: its absorption.
struct ReceiverVisitor {
  const ReceiverSet& receivers;
  const PartPatches* parts;
  std::vector<ReceiverDeposit>& out;
  std::vector<std::array<double, 3>>& arrived;  // per receiver, lumens (Y) by Arrival
  std::vector<PatchDeposit>& absorbed;
  long& segments;
  XYZ carried;                       // lumens·cmf(λ) of the photon as emitted
  double carriedWatts;               // its luminous flux carried.Y in W (its source's whole spectrum)
  PathTracker* path;                 // null: no path classes
  std::vector<PathTally>* classes;   // per receiver, with `path`
  uint8_t arrival = kArrivedDirect;  // how the flights so far got here (Arrival)
  void onAbsorbedAt(const SurfaceHit& where, double lost) {
    if (!parts) return;
    const long patch = parts->patchOf(where.part, where.triangle, where.p);
    if (patch >= 0) absorbed.push_back({uint32_t(patch), carriedWatts * lost});
  }
  void onSegment(const Vec3d& o, const Vec3d& dir, double lengthMm, double throughput) {
    ++segments;
    for (size_t r = 0; r < receivers.size(); ++r) {
      if (!receivers.binned(r)) continue;
      const long c = receivers.crossing(r, o, dir, lengthMm);
      if (c < 0) continue;
      const XYZ e = carried * throughput;
      assert(isFinite(e) && "illuminance: a NaN or Inf photon weight reached a receiver");
      out.push_back({uint32_t(c), arrival, e});
      arrived[r][arrival] += e.Y;
      if (path) {
        const Vec2d uv = receivers.cellCentreMm(r, size_t(c) - receivers.firstCell(r));
        (*classes)[r][path->current()].add(e.Y, uv.x, uv.y);
      }
    }
  }
  void onEscape(const Vec3d&, double) {}
  void onSurface(const SurfaceHit& hit, const Vec3d&, double, int) {
    if (path) path->hit(hit.part);
  }
  void onBsdfSample(unsigned lobeFlags) {
    if (path) path->scattered(lobeFlags);
    if (!(lobeFlags & kSpecular)) arrival = kArrivedDiffuse;
    if (arrival == kArrivedDirect) arrival = kArrivedSpecular;
  }
  void onMediumScatter(const Vec3d&, const Vec3d&, double, uint32_t) { arrival = kArrivedDiffuse; }
  void onEnd(PhotonEnd, double) {}
};

}  // namespace

IlluminanceTracer::IlluminanceTracer(const Scene& scene, const EmbreeScene& embree, const ReceiverSet& receivers,
                                     const PartPatches* parts)
    : scene_(scene), embree_(embree), receivers_(receivers), parts_(parts), lights_(scene) {
  walk_.maxBounces = scene.trace.maxBounces;
  if (scene.trace.pathClasses.on) pathVisits_ = scene.trace.pathClasses.maxVisits;
  for (size_t r = 0; r < receivers.size(); ++r) cellOwner_.resize(receivers.firstCell(r + 1), uint32_t(r));
  if (parts)
    for (size_t k = 0; k < parts->partCount(); ++k) patchOwner_.resize(parts->firstPatch(k + 1), uint32_t(k));
}

void IlluminanceTracer::traceChunk(uint64_t seed, uint64_t first, long count, double photonsInPass,
                                   ChunkOut& out) const {
  PathTracker tracker(std::max(1, pathVisits_));
  const bool keepClasses = !out.classes.empty();
  out.arrived.assign(receivers_.size(), {});
  for (long i = 0; i < count; ++i) {
    Rng rng(seed, kIlluminanceStream, first + uint64_t(i));
    const PhotonSample ph = lights_.sampleLe(rng, photonsInPass);
    const XYZ carried = cmf(ph.nm) * ph.lumens;
    tracker.reset();
    ReceiverVisitor v{receivers_,
                      parts_,
                      out.cells,
                      out.arrived,
                      out.patches,
                      out.segments,
                      carried,
                      carried.Y * scene_.sources[ph.light].wattsPerLumen,
                      keepClasses ? &tracker : nullptr,
                      keepClasses ? &out.classes : nullptr};
    walkPhoton(scene_, embree_, rng, ph.origin, ph.direction, ph.nm, walk_, v);
    if ((i + 1) % kBatchPhotons == 0 || i + 1 == count) {
      out.cellEnds.push_back(uint32_t(out.cells.size()));
      out.patchEnds.push_back(uint32_t(out.patches.size()));
    }
  }
}

// A chunk's batches into the pass's squares: each cell's and its receiver's total lumens, each
// patch's and its part's total watts.
void IlluminanceTracer::addBatches(const ChunkOut& c, long photons, BatchSquares& cells, BatchSquares& patches) const {
  const size_t cellCount = receivers_.cellCount(), patchCount = parts_ ? parts_->patchCount() : 0;
  size_t d = 0, e = 0;
  for (size_t b = 0; b < c.cellEnds.size(); ++b) {
    for (; d < c.cellEnds[b]; ++d) {
      const ReceiverDeposit& x = c.cells[d];
      cells.add(x.cell, x.lumens.Y);
      cells.add(cellCount + cellOwner_[x.cell], x.lumens.Y);
    }
    for (; e < c.patchEnds[b]; ++e) {
      const PatchDeposit& x = c.patches[e];
      patches.add(x.patch, x.watts);
      patches.add(patchCount + patchOwner_[x.patch], x.watts);
    }
    const long n = b + 1 < c.cellEnds.size() ? kBatchPhotons : photons - long(b) * kBatchPhotons;
    cells.endChunk(n);
    patches.endChunk(n);
  }
}

IlluminancePass IlluminanceTracer::tracePass(uint64_t seed, long pass, long photons) const {
  if (!receivers_.anyBinned() && !parts_) {
    IlluminancePass none;
    none.cellLumens.assign(receivers_.cellCount(), XYZ{});
    none.arrivedLm.assign(receivers_.size(), {});
    if (keepsPathClasses()) none.classes.assign(receivers_.size(), PathTally{});
    return none;
  }
  const long chunks = (photons + kForwardChunk - 1) / kForwardChunk;
  std::vector<ChunkOut> chunkOut(static_cast<size_t>(chunks));
  if (keepsPathClasses())
    for (ChunkOut& c : chunkOut) c.classes.assign(receivers_.size(), PathTally{});
  tbb::parallel_for(0L, chunks, [&](long c) {
    const long first = c * kForwardChunk, count = std::min(kForwardChunk, photons - first);
    traceChunk(seed, uint64_t(pass) * uint64_t(photons) + uint64_t(first), count, double(photons), chunkOut[size_t(c)]);
  });
  IlluminancePass out;
  out.photons = photons;
  out.cellLumens.assign(receivers_.cellCount(), XYZ{});
  out.patchWatts.assign(parts_ ? parts_->patchCount() : 0, 0.0);
  if (keepsPathClasses()) out.classes.assign(receivers_.size(), PathTally{});
  out.arrivedLm.assign(receivers_.size(), {});
  BatchSquares cellSquares(receivers_.cellCount() + receivers_.size());
  BatchSquares patchSquares(parts_ ? parts_->cellCount() : 0);
  for (size_t k = 0; k < chunkOut.size(); ++k) {  // fixed order: the sums do not depend on the threads
    const ChunkOut& c = chunkOut[k];
    addBatches(c, std::min(kForwardChunk, photons - long(k) * kForwardChunk), cellSquares, patchSquares);
    for (const ReceiverDeposit& d : c.cells) out.cellLumens[d.cell] += d.lumens;
    for (size_t r = 0; r < c.arrived.size(); ++r)
      for (size_t a = 0; a < 3; ++a) out.arrivedLm[r][a] += c.arrived[r][a];
    for (const PatchDeposit& d : c.patches) out.patchWatts[d.patch] += d.watts;
    for (size_t r = 0; r < c.classes.size(); ++r)
      for (const auto& [key, flux] : c.classes[r]) out.classes[r][key] += flux;
    out.segments += c.segments;
  }
  out.batches = cellSquares.batches();
  out.cellSquares = cellSquares.squares();
  out.patchSquares = patchSquares.squares();
  return out;
}

}  // namespace lampyris
