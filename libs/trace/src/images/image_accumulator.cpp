#include "lampyris/trace/images/image_accumulator.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "lampyris/trace/path/batch_moments.h"

namespace lampyris {

ImageAccumulator::ImageAccumulator(size_t pixels, double pixelAreaM2) : areaM2_(pixelAreaM2) {
  t_.sumX.assign(pixels, 0);
  t_.sumY = t_.sumZ = t_.sumYY = t_.sumX;
}

void ImageAccumulator::add(const std::vector<XYZ>& pass, long photons, const PixelBatches* batches) {
  if (batches && batches->batches > 0) {
    assert(batches->squares.size() == pass.size() && "image: batches of another size");
    if (t_.sumQ.size() != pass.size()) t_.sumQ.assign(pass.size(), 0.0);
    for (size_t i = 0; i < pass.size(); ++i) t_.sumQ[i] += batches->squares[i];
    t_.sumQI += batches->totalSquares;
    t_.batchPhotons += batches->photons;
    t_.batches += batches->batches;
    ++t_.batchedPasses;
  }
  XYZ total;
  for (size_t i = 0; i < pass.size(); ++i) {
    assert(isFinite(pass[i]) && "image: a NaN or Inf reached a pixel of a pass (camera or photon pass)");
    t_.sumX[i] += pass[i].X;
    t_.sumY[i] += pass[i].Y;
    t_.sumZ[i] += pass[i].Z;
    t_.sumYY[i] += pass[i].Y * pass[i].Y;
    total += pass[i];
  }
  total = total * areaM2_;
  t_.sumI += total;
  t_.sumII += XYZ{total.X * total.X, total.Y * total.Y, total.Z * total.Z};
  t_.photons += photons;
  ++t_.passes;
}

std::vector<double> ImageAccumulator::mean(const std::vector<double>& sum) const {
  std::vector<double> m(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) m[i] = sum[i] / double(std::max(1L, t_.passes));
  return m;
}

bool ImageAccumulator::batched() const {
  return t_.passes > 0 && t_.batchedPasses == t_.passes && t_.batches >= 2 && t_.sumQ.size() == t_.sumY.size();
}

double ImageAccumulator::noiseDof() const {
  return batched() ? double(t_.batches - 1) : double(std::max(0L, t_.passes - 1));
}

// Var of the mean of a tally from its sums over the passes: the batches', or the passes' spread.
double ImageAccumulator::varianceOfMean(double sum, double sum2, double squares) const {
  const double n = double(t_.passes);
  if (batched()) return batchVarianceOfMean(sum, squares, double(t_.batchPhotons), double(t_.batches), n);
  const double m = sum / n;
  return std::max(0.0, (sum2 - n * m * m) / (n - 1)) / n;
}

std::vector<double> ImageAccumulator::relNoise() const {
  std::vector<double> r(t_.sumY.size(), 0.0);
  if (!(noiseDof() > 0)) return r;
  const double n = double(t_.passes);
  for (size_t i = 0; i < r.size(); ++i) {
    const double m = t_.sumY[i] / n;
    if (!(m > 0)) continue;
    r[i] = std::sqrt(varianceOfMean(t_.sumY[i], t_.sumYY[i], batched() ? t_.sumQ[i] : 0.0)) / m;
  }
  return r;
}

double ImageAccumulator::noise() const { return noiseDof() > 0 ? imageNoise(meanY(), relNoise()) : double(INFINITY); }

void ImageAccumulator::fill(std::vector<double>& X, std::vector<double>& Y, std::vector<double>& Z,
                            std::vector<double>& rel, ImageIntensity& intensity) const {
  X = mean(t_.sumX);
  Y = mean(t_.sumY);
  Z = mean(t_.sumZ);
  rel = relNoise();
  const double n = double(std::max(1L, t_.passes));
  auto meanAndError = [&](double sum, double sum2, double* mean, double* sigma) {
    *mean = sum / n;
    *sigma = t_.passes > 1 ? std::sqrt(std::max(0.0, (sum2 - n * *mean * *mean) / (n - 1)) / n) : 0.0;
  };
  meanAndError(t_.sumI.Y, t_.sumII.Y, &intensity.cd, &intensity.sigma);
  if (batched()) intensity.sigma = std::sqrt(varianceOfMean(t_.sumI.Y, t_.sumII.Y, t_.sumQI));
  meanAndError(t_.sumI.X, t_.sumII.X, &intensity.X, &intensity.sigmaX);
  meanAndError(t_.sumI.Z, t_.sumII.Z, &intensity.Z, &intensity.sigmaZ);
}

ImageStats imageStatistics(const std::vector<double>& Y) {
  ImageStats s;
  if (Y.empty()) return s;
  std::vector<double> sorted(Y);
  std::sort(sorted.begin(), sorted.end());
  s.maxCdM2 = sorted.back();
  double all = 0;
  for (double y : Y) all += y;
  s.meanAllCdM2 = all / double(Y.size());
  const double p995 = sorted[std::min(sorted.size() - 1, size_t(0.995 * double(sorted.size())))];
  s.litThresholdCdM2 = 0.05 * p995;
  if (!(p995 > 0)) return s;
  double sum = 0, mn = INFINITY;
  for (double y : Y)
    if (y >= s.litThresholdCdM2) {
      sum += y;
      mn = std::min(mn, y);
      ++s.litPixels;
    }
  s.meanCdM2 = sum / double(s.litPixels);
  s.uniformityMinMax = s.maxCdM2 > 0 ? mn / s.maxCdM2 : 0;
  s.uniformityMinMean = s.meanCdM2 > 0 ? mn / s.meanCdM2 : 0;
  return s;
}

double imageNoise(const std::vector<double>& Y, const std::vector<double>& relNoise) {
  const ImageStats s = imageStatistics(Y);
  if (s.litPixels == 0) return INFINITY;
  double sum2 = 0;
  long n = 0;
  for (size_t i = 0; i < Y.size(); ++i)
    if (Y[i] >= s.litThresholdCdM2 && Y[i] > 0) {
      sum2 += relNoise[i] * relNoise[i];
      ++n;
    }
  return n > 0 ? std::sqrt(sum2 / double(n)) : double(INFINITY);
}

}  // namespace lampyris
