#include <algorithm>
#include <cassert>
#include <cmath>

#include "lampyris/trace/receivers/illuminance.h"
#include "lampyris/trace/receivers/receiver_camera_pass.h"

namespace lampyris {

namespace {

// A pass's patch watts as part irradiance's cells: W/m² per patch, then W per part; `squares`
// (W², patches then parts) its batches of `photons` photons (the accumulator's total mixes W/m²
// and W: it has no use, nor its batches).
void addPartPass(const PartPatches& parts, const double* patchWatts, const double* squares, long batches, long photons,
                 long passPhotons, ImageAccumulator& acc) {
  std::vector<XYZ> cells(parts.cellCount());
  PixelBatches b{photons, batches, std::vector<double>(squares, squares + parts.cellCount()), 0.0};
  for (size_t i = 0; i < parts.patchCount(); ++i) b.squares[i] /= parts.patchAreaM2(i) * parts.patchAreaM2(i);
  for (size_t k = 0; k < parts.partCount(); ++k) {
    double total = 0;
    for (size_t i = parts.firstPatch(k); i < parts.firstPatch(k + 1); ++i) {
      total += patchWatts[i];
      cells[i].Y = patchWatts[i] / parts.patchAreaM2(i);
    }
    cells[parts.patchCount() + k].Y = total;
  }
  acc.add(cells, passPhotons, &b);
}

// A binned receiver's batches in lux² (cells) and lm² (its total), from the pass's lm² squares.
PixelBatches receiverBatches(const ReceiverSet& rs, size_t r, const double* squares, long batches, long photons) {
  const double perM2 = 1 / rs.cellAreaM2(r);
  PixelBatches b{photons, batches, {}, squares[rs.cellCount() + r]};
  for (size_t i = rs.firstCell(r); i < rs.firstCell(r + 1); ++i) b.squares.push_back(squares[i] * perM2 * perM2);
  return b;
}

}  // namespace

IlluminanceEstimate::IlluminanceEstimate(const IlluminanceTracer& tracer, uint64_t seed, long photonsPerPass)
    : tracer_(tracer), seed_(seed), photonsPerPass_(photonsPerPass) {
  const ReceiverSet& rs = tracer.receivers();
  ImageOptions cameraOptions = imageOptionsFromScene(tracer.scene());
  cameraOptions.seed = seed;
  cameraOptions.photonsPerPass = photonsPerPass;
  cameras_ = std::make_unique<ReceiverCameraPasses>(tracer.scene(), tracer.embree(), rs, cameraOptions);
  if (cameras_->empty()) cameras_.reset();
  for (size_t r = 0; r < rs.size(); ++r) {
    acc_.emplace_back(rs.cellsOf(r), rs.cellAreaM2(r));
    if (cameras_) acc_.back().setSamplesPerPixel(cameras_->samplesPerCell(r));
  }
  if (tracer.parts()) acc_.emplace_back(tracer.parts()->cellCount(), 1.0);
  if (tracer.keepsPathClasses()) paths_.resize(rs.size());
}

IlluminanceEstimate::~IlluminanceEstimate() = default;

PassTally IlluminanceEstimate::trace(long pass) { return pack(tracer_.tracePass(seed_, pass, photonsPerPass_), pass); }

PassTally IlluminanceEstimate::pack(IlluminancePass p, long pass) {
  ownSegments_ += p.segments;
  const ReceiverSet& rs = tracer_.receivers();
  if (cameras_) {
    std::vector<XYZ> lux(rs.cellCount());
    p.photons += cameras_->trace(pass, lux);
    for (size_t r = 0; r < rs.size(); ++r)
      for (size_t i = rs.firstCell(r); i < rs.firstCell(r + 1) && !rs.binned(r); ++i)
        p.cellLumens[i] = lux[i] * rs.cellAreaM2(r);
  }
  PassTally t;
  t.photons = p.photons;
  t.values.reserve(3 * p.cellLumens.size() + p.patchWatts.size() + 1);
  for (const XYZ& c : p.cellLumens) t.values.insert(t.values.end(), {c.X, c.Y, c.Z});
  t.values.insert(t.values.end(), p.patchWatts.begin(), p.patchWatts.end());
  t.values.push_back(double(p.segments));
  t.values.push_back(double(p.batches));
  p.cellSquares.resize(rs.cellCount() + rs.size());  // empty when the pass traced no photons
  p.patchSquares.resize(tracer_.parts() ? tracer_.parts()->cellCount() : 0);
  t.values.insert(t.values.end(), p.cellSquares.begin(), p.cellSquares.end());
  t.values.insert(t.values.end(), p.patchSquares.begin(), p.patchSquares.end());
  for (const PathTally& c : p.classes) packPathTally(c, t.values);
  return t;
}

void IlluminanceEstimate::add(const PassTally& pass) {
  const ReceiverSet& rs = tracer_.receivers();
  const PartPatches* parts = tracer_.parts();
  const size_t patches = parts ? parts->patchCount() : 0;
  const size_t squaresAt = 3 * rs.cellCount() + patches + 2;  // past the cells, patches, segments, batches
  const size_t end = squaresAt + rs.cellCount() + rs.size() + (parts ? parts->cellCount() : 0);
  assert(pass.values.size() >= end && "illuminance: a pass of other receivers or parts");
  assert((!paths_.empty() || pass.values.size() == end) &&
         "illuminance: a pass with path classes the estimate does not keep");
  const long batches = long(pass.values[squaresAt - 1]);
  const long photons = tracer_.receivers().anyBinned() || parts ? photonsPerPass_ : 0;
  for (size_t r = 0; r < rs.size(); ++r) {
    const double perM2 = 1 / rs.cellAreaM2(r);  // lm per cell → lx
    std::vector<XYZ> lux(acc_[r].tallies().sumY.size());
    for (size_t i = 0; i < lux.size(); ++i) {
      const double* v = &pass.values[3 * (rs.firstCell(r) + i)];
      lux[i] = XYZ{v[0], v[1], v[2]} * perM2;
    }
    if (!rs.binned(r)) {
      acc_[r].add(lux, pass.photons);
      continue;
    }
    const PixelBatches b = receiverBatches(rs, r, &pass.values[squaresAt], batches, photons);
    acc_[r].add(lux, pass.photons, &b);
  }
  if (parts)
    addPartPass(*parts, &pass.values[3 * rs.cellCount()], &pass.values[squaresAt + rs.cellCount() + rs.size()], batches,
                photons, pass.photons, acc_.back());
  size_t at = end;  // past the cells, the patches, the segments and the batches
  for (PathClassAccumulator& a : paths_) {
    PathTally tally;
    [[maybe_unused]] const bool read = readPathTally(pass.values, at, tally);
    assert(read && "illuminance: a pass without the path classes it should carry");
    a.addPass(tally);
  }
  refresh();
}

Status IlluminanceEstimate::restore(size_t i, const ImageTallies& t) {
  if (t.sumY.size() != acc_[i].tallies().sumY.size())
    return Error{"", 0, 0,
                 "the checkpoint holds another cell count, expected " + std::to_string(acc_[i].tallies().sumY.size())};
  if (t.samplesPerPixel != acc_[i].tallies().samplesPerPixel)
    return Error{"", 0, 0, "the checkpoint was traced with other paths per cell, expected the same to resume"};
  acc_[i].restore(t);
  return {};
}

void IlluminanceEstimate::refresh() {
  noise_ = 0;
  for (size_t r = 0; r < tracer_.receivers().size(); ++r) noise_ = std::max(noise_, acc_[r].noise());
  if (tracer_.parts()) noise_ = std::max(noise_, partIrradianceNoise(*tracer_.parts(), acc_.back()));
}

Interval IlluminanceMap::interval(size_t i, double confidence) const {
  if (!(Y[i] > 0)) return {0.0, INFINITY};  // no light yet: unknown, not exact
  const double sigma = relNoise[i] * Y[i];
  if (method != ReceiverMethod::Bidirectional) return tallyInterval(Y[i], sigma, noiseDof, confidence);
  return estimateInterval(Y[i], sigma, noiseDof, confidence);
}

IlluminanceMap illuminanceMap(const ReceiverSet& rs, size_t r, const ImageAccumulator& acc) {
  const IlluminanceReceiver& q = rs.receiver(r);
  IlluminanceMap m;
  m.name = q.name;
  m.cellsU = q.cellsU;
  m.cellsV = q.cellsV;
  m.widthMm = q.widthMm;
  m.heightMm = q.heightMm;
  ImageIntensity flux;  // Σ E·A over the cells: lumens on the receiver
  acc.fill(m.X, m.Y, m.Z, m.relNoise, flux);
  m.fluxLm = flux.cd;
  m.fluxSigmaLm = flux.sigma;
  for (size_t i = 0; i < m.Y.size(); ++i) m.cellCentreMm.push_back(rs.cellCentreMm(r, i));
  const auto [lo, hi] = std::minmax_element(m.Y.begin(), m.Y.end());
  m.minLx = *lo;
  m.maxLx = *hi;
  double sum = 0;
  for (double y : m.Y) sum += y;
  m.meanLx = sum / double(m.Y.size());
  m.uniformity = m.meanLx > 0 ? m.minLx / m.meanLx : 0;
  m.noise = acc.noise();
  m.passes = acc.passes();
  m.photons = acc.photons();
  m.method = rs.method(r);
  m.noiseMethod = acc.batched() ? NoiseMethod::Batches : NoiseMethod::PassSpread;
  m.noiseDof = acc.noiseDof();
  return m;
}

}  // namespace lampyris
