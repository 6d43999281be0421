#pragma once
// An image's passes summed: per-pixel sums of X, Y, Z (cd/m²) and of Y², and the per-pass image
// totals Σ L·A (cd) with their squares. Each pass is an independent estimate of every pixel;
// the image is their mean and a pixel's noise the standard error from their spread. The
// pixels of one pass are correlated (they share photons), so the image's intensity takes its
// error from the spread of the per-pass totals, not from the pixels'.
// Tallies of independent photons alone (receivers by photons, part irradiance) also bring each
// pass's batches (batch_moments.h); when every pass did, the noise of every pixel and of the
// total comes from them, with batches − 1 degrees of freedom instead of passes − 1.
#include <cstdint>
#include <vector>

#include "lampyris/core/cie.h"

namespace lampyris {

// What a checkpoint holds: the sums after whole passes.
struct ImageTallies {
  long passes = 0, photons = 0;
  std::vector<double> sumX, sumY, sumZ, sumYY;
  XYZ sumI, sumII;
  std::vector<uint16_t> samplesPerPixel;  // camera samples of each pixel in every pass; empty: uniform
  // The passes' batches (none: empty, 0): per pixel Σ S_c²/n_c, the same of the total Σ L·A
  // (Y), photons and batches in all, and how many passes brought theirs.
  std::vector<double> sumQ;
  double sumQI = 0;
  long batchPhotons = 0, batches = 0, batchedPasses = 0;
};

// One pass's batches in the accumulator's units squared: per pixel, and of the total Σ L·A.
struct PixelBatches {
  long photons = 0, batches = 0;
  std::vector<double> squares;
  double totalSquares = 0;
};

// I(d) = Σ L·A_pixel over an orthographic image (cd), with standard errors.
struct ImageIntensity {
  double cd = 0, sigma = 0;                     // Y
  double X = 0, Z = 0, sigmaX = 0, sigmaZ = 0;  // the same for X and Z (chromaticity)
};

struct ImageStats {
  double meanCdM2 = 0, maxCdM2 = 0;                    // over lit pixels / over all
  double meanAllCdM2 = 0;                              // over all pixels
  double uniformityMinMax = 0, uniformityMinMean = 0;  // over lit pixels
  long litPixels = 0;
  double litThresholdCdM2 = 0;  // lit: Y ≥ 5% of the 99.5th percentile
};
ImageStats imageStatistics(const std::vector<double>& Y);

// The image noise the stop rule uses: RMS of the per-pixel relative standard error over the
// lit pixels (imageStatistics' threshold); INFINITY when nothing is lit.
double imageNoise(const std::vector<double>& Y, const std::vector<double>& relNoise);

class ImageAccumulator final {
 public:
  ImageAccumulator(size_t pixels, double pixelAreaM2);
  [[nodiscard]] const ImageTallies& tallies() const { return t_; }
  void restore(const ImageTallies& t) { t_ = t; }
  void setSamplesPerPixel(const std::vector<uint16_t>& n) { t_.samplesPerPixel = n; }
  void add(const std::vector<XYZ>& pass, long photons, const PixelBatches* batches = nullptr);
  [[nodiscard]] long passes() const { return t_.passes; }
  [[nodiscard]] long photons() const { return t_.photons; }
  [[nodiscard]] std::vector<double> meanY() const { return mean(t_.sumY); }
  [[nodiscard]] std::vector<double> relNoise() const;  // per pixel, of Y (0 where dark)
  // imageNoise of the mean image; INFINITY while the noise is not known.
  [[nodiscard]] double noise() const;
  // True when the noise comes from the batches; the degrees of freedom of every pixel's noise.
  [[nodiscard]] bool batched() const;
  [[nodiscard]] double noiseDof() const;
  void fill(std::vector<double>& X, std::vector<double>& Y, std::vector<double>& Z, std::vector<double>& relNoise,
            ImageIntensity& intensity) const;

 private:
  [[nodiscard]] std::vector<double> mean(const std::vector<double>& sum) const;
  [[nodiscard]] double varianceOfMean(double sum, double sum2, double squares) const;
  ImageTallies t_;
  double areaM2_ = 0;
};

}  // namespace lampyris
