#pragma once
// The receivers and part irradiance as a photon detector (photon_engine.h): each free flight
// that crosses a binned receiver adds to its cell, each absorption on a part to its patch; the
// chunks become the pass's cells, patches and batches (batch_moments.h).
#include <cassert>
#include <optional>

#include "lampyris/core/cie.h"
#include "lampyris/trace/path/batch_moments.h"
#include "lampyris/trace/path/photon_engine.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris {

// One chunk's tallies; `classes` per receiver, empty when path classes are off.
struct ReceiverChunk {
  std::vector<ReceiverDeposit> cells;
  std::vector<std::array<double, 3>> arrived;  // per receiver, lumens by Arrival
  std::vector<PatchDeposit> patches;
  std::vector<PathTally> classes;
  long segments = 0;
  std::vector<uint32_t> cellEnds, patchEnds;  // sizes of `cells` and `patches` after each batch
  PathTracker tracker{1};
};

// What the receivers need of one photon: its free flights (and, with path classes, the parts
// it hit); part irradiance: its absorption.
struct ReceiverVisitor {
  const ReceiverSet& receivers;
  const PartPatches* parts;
  ReceiverChunk& chunk;
  XYZ carried;                       // lumens·cmf(λ) of the photon as emitted
  double carriedWatts;               // its luminous flux carried.Y in W (its source's whole spectrum)
  PathTracker* path;                 // null: no path classes
  uint8_t arrival = kArrivedDirect;  // how the flights so far got here (Arrival)
  void onAbsorbedAt(const SurfaceHit& where, double lost) {
    if (!parts) return;
    const long patch = parts->patchOf(where.part, where.triangle, where.p);
    if (patch >= 0) chunk.patches.push_back({uint32_t(patch), carriedWatts * lost});
  }
  void onSegment(const Vec3d& o, const Vec3d& dir, double lengthMm, double throughput) {
    ++chunk.segments;
    for (size_t r = 0; r < receivers.size(); ++r) {
      if (!receivers.binned(r)) continue;
      const long c = receivers.crossing(r, o, dir, lengthMm);
      if (c >= 0) deposit(r, c, carried * throughput);
    }
  }
  void deposit(size_t r, long c, const XYZ& e) {
    assert(isFinite(e) && "illuminance: a NaN or Inf photon weight reached a receiver");
    chunk.cells.push_back({uint32_t(c), arrival, e});
    chunk.arrived[r][arrival] += e.Y;
    if (!path) return;
    const Vec2d uv = receivers.cellCentreMm(r, size_t(c) - receivers.firstCell(r));
    chunk.classes[r][path->current()].add(e.Y, uv.x, uv.y);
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

class ReceiverDetector {
 public:
  using Chunk = ReceiverChunk;
  ReceiverDetector(const IlluminanceTracer& tracer, long photons);
  [[nodiscard]] Chunk newChunk() const;
  [[nodiscard]] ReceiverVisitor visitor(Chunk& c, const PhotonSample& ph) const {
    const XYZ carried = cmf(ph.nm) * ph.lumens;
    c.tracker.reset();
    return ReceiverVisitor{
        receivers_, parts_, c, carried, carried.Y * wattsPerLumen_[ph.light], keepClasses_ ? &c.tracker : nullptr};
  }
  void endBatch(Chunk& c) const {
    c.cellEnds.push_back(uint32_t(c.cells.size()));
    c.patchEnds.push_back(uint32_t(c.patches.size()));
  }
  void reduce(Chunk& c, const ChunkInfo& info);
  [[nodiscard]] IlluminancePass finish();

 private:
  void addBatches(const Chunk& c, long photons);
  const ReceiverSet& receivers_;
  const PartPatches* parts_;
  const std::vector<uint32_t>& cellOwner_;
  const std::vector<uint32_t>& patchOwner_;
  std::vector<double> wattsPerLumen_;  // per source
  bool keepClasses_;
  int pathVisits_;
  IlluminancePass out_;
  BatchSquares cellSquares_, patchSquares_;
};

}  // namespace lampyris
