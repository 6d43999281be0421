#include "lampyris/trace/receivers/illuminance.h"

#include "receivers/receiver_detector.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace lampyris {

IlluminanceTracer::IlluminanceTracer(const Scene& scene, const EmbreeScene& embree, const ReceiverSet& receivers,
                                     const PartPatches* parts)
    : scene_(scene), embree_(embree), receivers_(receivers), parts_(parts), lights_(scene) {
  walk_.maxBounces = scene.trace.maxBounces;
  if (scene.trace.pathClasses.on) pathVisits_ = scene.trace.pathClasses.maxVisits;
  for (size_t r = 0; r < receivers.size(); ++r) cellOwner_.resize(receivers.firstCell(r + 1), uint32_t(r));
  if (parts)
    for (size_t k = 0; k < parts->partCount(); ++k) patchOwner_.resize(parts->firstPatch(k + 1), uint32_t(k));
}

ReceiverDetector::ReceiverDetector(const IlluminanceTracer& t, long photons)
    : receivers_(t.receivers()),
      parts_(t.parts()),
      cellOwner_(t.cellOwners()),
      patchOwner_(t.patchOwners()),
      keepClasses_(t.keepsPathClasses()),
      pathVisits_(t.pathVisits()),
      cellSquares_(t.receivers().cellCount() + t.receivers().size()),
      patchSquares_(t.parts() ? t.parts()->cellCount() : 0) {
  for (const Source& s : t.scene().sources) wattsPerLumen_.push_back(s.wattsPerLumen);
  out_.photons = photons;
  out_.cellLumens.assign(receivers_.cellCount(), XYZ{});
  out_.patchWatts.assign(parts_ ? parts_->patchCount() : 0, 0.0);
  if (keepClasses_) out_.classes.assign(receivers_.size(), PathTally{});
  out_.arrivedLm.assign(receivers_.size(), {});
}

ReceiverChunk ReceiverDetector::newChunk() const {
  ReceiverChunk c{.tracker = PathTracker(std::max(1, pathVisits_))};
  c.arrived.assign(receivers_.size(), {});
  if (keepClasses_) c.classes.assign(receivers_.size(), PathTally{});
  return c;
}

// A chunk's batches into the pass's squares: each cell's and its receiver's total lumens, each
// patch's and its part's total watts.
void ReceiverDetector::addBatches(const ReceiverChunk& c, long photons) {
  const size_t cellCount = receivers_.cellCount(), patchCount = parts_ ? parts_->patchCount() : 0;
  size_t d = 0, e = 0;
  for (size_t b = 0; b < c.cellEnds.size(); ++b) {
    for (; d < c.cellEnds[b]; ++d) {
      const ReceiverDeposit& x = c.cells[d];
      cellSquares_.add(x.cell, x.lumens.Y);
      cellSquares_.add(cellCount + cellOwner_[x.cell], x.lumens.Y);
    }
    for (; e < c.patchEnds[b]; ++e) {
      const PatchDeposit& x = c.patches[e];
      patchSquares_.add(x.patch, x.watts);
      patchSquares_.add(patchCount + patchOwner_[x.patch], x.watts);
    }
    const long n = batchPhotons(b, c.cellEnds.size(), photons);
    cellSquares_.endChunk(n);
    patchSquares_.endChunk(n);
  }
}

void ReceiverDetector::reduce(ReceiverChunk& c, const ChunkInfo& info) {
  addBatches(c, info.photons);
  for (const ReceiverDeposit& d : c.cells) out_.cellLumens[d.cell] += d.lumens;
  for (size_t r = 0; r < c.arrived.size(); ++r)
    for (size_t a = 0; a < 3; ++a) out_.arrivedLm[r][a] += c.arrived[r][a];
  for (const PatchDeposit& d : c.patches) out_.patchWatts[d.patch] += d.watts;
  for (size_t r = 0; r < c.classes.size(); ++r)
    for (const auto& [key, flux] : c.classes[r]) out_.classes[r][key] += flux;
  out_.segments += c.segments;
}

IlluminancePass ReceiverDetector::finish() {
  out_.batches = cellSquares_.batches();
  out_.cellSquares = cellSquares_.squares();
  out_.patchSquares = patchSquares_.squares();
  return std::move(out_);
}

bool IlluminanceTracer::tracesPhotons() const { return receivers_.anyBinned() || parts_; }

IlluminancePass IlluminanceTracer::tracePass(uint64_t seed, long pass, long photons) const {
  if (!tracesPhotons()) {
    IlluminancePass none;
    none.cellLumens.assign(receivers_.cellCount(), XYZ{});
    none.arrivedLm.assign(receivers_.size(), {});
    if (keepsPathClasses()) none.classes.assign(receivers_.size(), PathTally{});
    return none;
  }
  ReceiverDetector receivers(*this, photons);
  PhotonEngine(scene_, embree_, lights_, walk_)
      .trace({.seed = seed, .stream = kForwardStream, .pass = pass, .photons = photons}, receivers);
  return receivers.finish();
}

}  // namespace lampyris
