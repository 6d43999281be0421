#pragma once
// The far field as a photon detector (photon_engine.h): each photon's light leaving the scene
// into the grid's bins, its energy balance, and with kPaths its path class. The chunks' deposits
// become the pass's bins and batches (batch_moments.h), and per source when it keeps them.
#include <cassert>
#include <cmath>
#include <optional>

#include "far_field/source_batches.h"
#include "lampyris/core/cie.h"
#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/path/batch_moments.h"
#include "lampyris/trace/path/photon_engine.h"

namespace lampyris {

// Collects what happens to one photon for the far field.
// Debug builds check every deposit (assert): a NaN or Inf must never reach a tally. Release
// builds (NDEBUG) compile it away, out of the hot loop.
struct FarFieldVisitor {
  const FarFieldAccumulator& binning;
  std::vector<FarFieldDeposit>& out;
  EnergyBalance& energy;
  XYZ carried;  // lumens·cmf(λ) of the photon as emitted
  uint32_t source;
  void onEscape(const Vec3d& dir, double throughput) {
    ++energy.segments;
    const int bin = binning.binOf(dir);
    const XYZ c = carried * throughput;
    assert(isFinite(c) && "forward tracer: a NaN or Inf photon weight reached the far-field tally");
    energy.escaped += c.Y;
    if (bin >= 0) {
      energy.escapedInGrid += c.Y;
      out.push_back({bin, source, c.X, c.Y, c.Z});
    }
  }
  void onSurface(const SurfaceHit&, const Vec3d&, double, int) { ++energy.segments; }
  void onMediumScatter(const Vec3d&, const Vec3d&, double, uint32_t) {}
  void onAbsorbed(double lost) {
    assert(std::isfinite(lost) && "forward tracer: a NaN or Inf absorbed weight reached the energy balance");
    energy.absorbed += carried.Y * lost;
  }
  void onEnd(PhotonEnd why, double throughput) {
    const double y = carried.Y * throughput;
    assert(std::isfinite(y) && "forward tracer: a NaN or Inf photon weight reached the energy balance");
    if (why == PhotonEnd::BounceLimit) energy.bounceLimit += y;
    if (why == PhotonEnd::Absorbed) energy.absorbed += y;
    if (why == PhotonEnd::Leaked) energy.leaked += y;
    // roulette: survivors carry it; escaped: in onEscape
  }
};

// The same, and the photon's path class for the light it brings into the grid: a visitor of its
// own, so that the default walk (FarFieldVisitor) is not touched by path classes.
struct FarFieldPathVisitor : FarFieldVisitor {
  PathTracker& path;
  PathTally& classes;
  void onEscape(const Vec3d& dir, double throughput) {
    const size_t before = out.size();
    FarFieldVisitor::onEscape(dir, throughput);
    if (out.size() > before) classes[path.current()].add(out.back().Y, 0, 0);
  }
  void onSurface(const SurfaceHit& hit, const Vec3d& wo, double throughput, int bounce) {
    FarFieldVisitor::onSurface(hit, wo, throughput, bounce);
    path.hit(hit.part);
  }
  void onBsdfSample(unsigned lobeFlags) { path.scattered(lobeFlags); }
};

template <bool kPaths>
class FarFieldDetector {
 public:
  struct Chunk {
    std::vector<FarFieldDeposit> deposits;
    std::vector<uint32_t> batchEnds;  // size of `deposits` after each batch
    EnergyBalance energy;
    PathTally classes;
    PathTracker tracker{1};
  };
  // `sources` > 0: tallies per source (or group: source s into groupOf[s]) too
  // (ForwardPass::sourceBinLumens).
  FarFieldDetector(const FarFieldAccumulator& binning, size_t sources, const std::vector<uint32_t>& groupOf,
                   long photons, int pathVisits)
      : binning_(binning), groupOf_(groupOf), squares_(binning.binCount()), pathVisits_(pathVisits) {
    out_.photons = photons;
    out_.binLumens.assign(binning.binCount(), XYZ{});
    if (sources > 0) {
      out_.sourceBinLumens.assign(sources, std::vector<XYZ>(binning.binCount()));
      out_.sourcePairSquares.assign(sources * (sources + 1) / 2, std::vector<double>(binning.binCount(), 0.0));
      out_.sourceTotalSquares.assign(9 * sources * sources, 0.0);
      sourceBatches_.emplace(sources, binning.binCount());
    }
  }
  [[nodiscard]] Chunk newChunk() const {
    Chunk c{.tracker = PathTracker(std::max(1, pathVisits_))};
    c.deposits.reserve(size_t(kForwardChunk));
    return c;
  }
  [[nodiscard]] auto visitor(Chunk& c, const PhotonSample& ph) const {
    const uint32_t tally = groupOf_.empty() ? ph.light : groupOf_[ph.light];
    FarFieldVisitor v{binning_, c.deposits, c.energy, cmf(ph.nm) * ph.lumens, tally};
    c.energy.emitted += v.carried.Y;
    if constexpr (kPaths) {
      c.tracker.reset();
      return FarFieldPathVisitor{v, c.tracker, c.classes};
    } else {
      return v;
    }
  }
  void endBatch(Chunk& c) const { c.batchEnds.push_back(uint32_t(c.deposits.size())); }
  void reduce(Chunk& c, const ChunkInfo& info) {
    addBatches(c, info.photons);
    if (sourceBatches_) sourceBatches_->addChunk(c.deposits, c.batchEnds, info.photons, out_);
    out_.energy += c.energy;
    for (const auto& [key, flux] : c.classes) out_.classes[key] += flux;
  }
  // The pass, once every chunk is reduced.
  [[nodiscard]] ForwardPass finish() {
    out_.batches.photons = out_.photons;
    out_.batches.batches = squares_.batches();
    out_.batches.binSquares = squares_.squares();
    return std::move(out_);
  }

 private:
  // One chunk's deposits into the pass's bins, and its batches (kBatchPhotons photons each, the
  // last one the rest) into the pass's batch squares.
  void addBatches(const Chunk& c, long photons) {
    size_t d = 0;
    for (size_t b = 0; b < c.batchEnds.size(); ++b) {
      XYZ total;
      for (; d < c.batchEnds[b]; ++d) {
        const FarFieldDeposit& e = c.deposits[d];
        out_.binLumens[size_t(e.bin)] += XYZ{e.X, e.Y, e.Z};
        squares_.add(size_t(e.bin), e.Y);
        total += XYZ{e.X, e.Y, e.Z};
      }
      const long n = batchPhotons(b, c.batchEnds.size(), photons);
      squares_.endChunk(n);
      const std::array<double, 3> t{total.X, total.Y, total.Z};
      for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) out_.batches.totalSquares[i][j] += t[i] * t[j] / double(n);
    }
  }

  const FarFieldAccumulator& binning_;
  const std::vector<uint32_t>& groupOf_;  // empty: each source its own tally
  ForwardPass out_;
  BatchSquares squares_;
  std::optional<SourceBatches> sourceBatches_;
  int pathVisits_;
};

}  // namespace lampyris
