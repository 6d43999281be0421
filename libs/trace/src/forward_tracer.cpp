#include "lampyris/trace/forward_tracer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <optional>

#include "lampyris/trace/batch_moments.h"

namespace lampyris {

namespace {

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
    switch (why) {
      case PhotonEnd::BounceLimit:
        energy.bounceLimit += y;
        break;
      case PhotonEnd::Absorbed:
        energy.absorbed += y;
        break;
      case PhotonEnd::Leaked:
        energy.leaked += y;
        break;
      case PhotonEnd::Roulette:
      case PhotonEnd::Escaped:
        break;  // roulette: survivors carry it
    }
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

}  // namespace

ForwardTracer::ForwardTracer(const Scene& scene, const EmbreeScene& embree, const FarFieldAccumulator& binning)
    : scene_(scene), embree_(embree), binning_(binning), lights_(scene) {
  walk_.maxBounces = scene.trace.maxBounces;
  if (scene.trace.pathClasses.on) pathVisits_ = scene.trace.pathClasses.maxVisits;
}

void ForwardTracer::traceChunk(uint64_t seed, uint64_t first, long count, double photonsInPass,
                               std::vector<FarFieldDeposit>& out, EnergyBalance& energy, PathTally* classes,
                               std::vector<uint32_t>* batchEnds) const {
  PathTracker tracker(std::max(1, pathVisits_));
  for (long i = 0; i < count; ++i) {
    Rng rng(seed, kForwardStream, first + uint64_t(i));
    const PhotonSample ph = lights_.sampleLe(rng, photonsInPass);
    FarFieldVisitor v{binning_, out, energy, cmf(ph.nm) * ph.lumens, ph.light};
    energy.emitted += v.carried.Y;
    if (!classes) {
      walkPhoton(scene_, embree_, rng, ph.origin, ph.direction, ph.nm, walk_, v);
    } else {
      tracker.reset();
      FarFieldPathVisitor pv{v, tracker, *classes};
      walkPhoton(scene_, embree_, rng, ph.origin, ph.direction, ph.nm, walk_, pv);
    }
    if (batchEnds && ((i + 1) % kBatchPhotons == 0 || i + 1 == count)) batchEnds->push_back(uint32_t(out.size()));
  }
}

namespace {

// One chunk's deposits into the pass's bins, and its batches (kBatchPhotons photons each, the
// last one the rest) into the pass's batch squares.
void addChunk(const std::vector<FarFieldDeposit>& deposits, const std::vector<uint32_t>& batchEnds, long photons,
              ForwardPass& out, BatchSquares& squares) {
  size_t d = 0;
  for (size_t b = 0; b < batchEnds.size(); ++b) {
    XYZ total;
    for (; d < batchEnds[b]; ++d) {
      const FarFieldDeposit& e = deposits[d];
      out.binLumens[size_t(e.bin)] += XYZ{e.X, e.Y, e.Z};
      squares.add(size_t(e.bin), e.Y);
      total += XYZ{e.X, e.Y, e.Z};
    }
    const long n = b + 1 < batchEnds.size() ? kBatchPhotons : photons - long(b) * kBatchPhotons;
    squares.endChunk(n);
    const std::array<double, 3> t{total.X, total.Y, total.Z};
    for (size_t i = 0; i < 3; ++i)
      for (size_t j = 0; j < 3; ++j) out.batches.totalSquares[i][j] += t[i] * t[j] / double(n);
  }
}

// The per-source batches of one chunk (ForwardPass::sourcePairSquares), with a scratch of S
// values per bin kept zero between batches.
struct SourceBatches {
  size_t sources;
  std::vector<double> value;  // [bin · S + source], the batch's Y
  std::vector<char> seen;
  std::vector<uint32_t> touched;
  std::vector<double> totals;  // [3 · source + X/Y/Z]
  SourceBatches(size_t s, size_t bins) : sources(s), value(s * bins, 0.0), seen(bins, 0), totals(3 * s, 0.0) {}
  void add(const FarFieldDeposit& e) {
    if (!seen[size_t(e.bin)]) {
      seen[size_t(e.bin)] = 1;
      touched.push_back(uint32_t(e.bin));
    }
    value[size_t(e.bin) * sources + e.source] += e.Y;
    double* t = &totals[3 * e.source];
    t[0] += e.X;
    t[1] += e.Y;
    t[2] += e.Z;
  }
  void endBatch(double n, ForwardPass& out) {
    for (const uint32_t bin : touched) {
      double* v = &value[size_t(bin) * sources];
      size_t pair = 0;
      for (size_t a = 0; a < sources; ++a)
        for (size_t b = a; b < sources; ++b) out.sourcePairSquares[pair++][bin] += v[a] * v[b] / n;
      std::fill(v, v + sources, 0.0);
      seen[bin] = 0;
    }
    touched.clear();
    const size_t m = totals.size();
    for (size_t i = 0; i < m; ++i)
      for (size_t j = 0; j < m; ++j) out.sourceTotalSquares[i * m + j] += totals[i] * totals[j] / n;
    std::fill(totals.begin(), totals.end(), 0.0);
  }
};

void addSourceChunk(const std::vector<FarFieldDeposit>& deposits, const std::vector<uint32_t>& batchEnds, long photons,
                    SourceBatches& batches, ForwardPass& out) {
  size_t d = 0;
  for (size_t b = 0; b < batchEnds.size(); ++b) {
    for (; d < batchEnds[b]; ++d) {
      const FarFieldDeposit& e = deposits[d];
      out.sourceBinLumens[e.source][size_t(e.bin)] += XYZ{e.X, e.Y, e.Z};
      batches.add(e);
    }
    batches.endBatch(double(b + 1 < batchEnds.size() ? kBatchPhotons : photons - long(b) * kBatchPhotons), out);
  }
}

}  // namespace

ForwardPass ForwardTracer::tracePass(uint64_t seed, long pass, long photons) const {
  const long chunks = (photons + kForwardChunk - 1) / kForwardChunk;
  std::vector<std::vector<FarFieldDeposit>> deposits(static_cast<size_t>(chunks));
  std::vector<std::vector<uint32_t>> batchEnds(static_cast<size_t>(chunks));
  std::vector<EnergyBalance> energies(static_cast<size_t>(chunks));
  std::vector<PathTally> classes(keepsPathClasses() ? size_t(chunks) : 0);
  auto countOf = [&](long c) { return std::min(kForwardChunk, photons - c * kForwardChunk); };
  tbb::parallel_for(0L, chunks, [&](long c) {
    deposits[size_t(c)].reserve(size_t(countOf(c)));
    traceChunk(seed, uint64_t(pass) * uint64_t(photons) + uint64_t(c * kForwardChunk), countOf(c), double(photons),
               deposits[size_t(c)], energies[size_t(c)], classes.empty() ? nullptr : &classes[size_t(c)],
               &batchEnds[size_t(c)]);
  });
  ForwardPass out;
  out.photons = photons;
  out.binLumens.assign(binning_.binCount(), XYZ{});
  const size_t sources = lights_.size(), bins = binning_.binCount();
  std::optional<SourceBatches> sourceBatches;
  if (perSource_) {
    out.sourceBinLumens.assign(sources, std::vector<XYZ>(bins));
    out.sourcePairSquares.assign(sources * (sources + 1) / 2, std::vector<double>(bins, 0.0));
    out.sourceTotalSquares.assign(9 * sources * sources, 0.0);
    sourceBatches.emplace(sources, bins);
  }
  BatchSquares squares(bins);
  for (size_t c = 0; c < deposits.size(); ++c) {  // fixed order: the sums do not depend on the threads
    addChunk(deposits[c], batchEnds[c], countOf(long(c)), out, squares);
    if (perSource_) addSourceChunk(deposits[c], batchEnds[c], countOf(long(c)), *sourceBatches, out);
    out.energy += energies[c];
  }
  out.batches.photons = photons;
  out.batches.batches = squares.batches();
  out.batches.binSquares = squares.squares();
  for (const PathTally& chunk : classes)  // chunk order, as the bins
    for (const auto& [key, flux] : chunk) out.classes[key] += flux;
  return out;
}

}  // namespace lampyris
