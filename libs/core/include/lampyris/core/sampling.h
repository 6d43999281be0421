#pragma once
// Warps from the unit square to directions and points, each with its pdf and its inverse
// (sample then invert gives back the random numbers: a standing round-trip test).
// Directions are in a local frame with z the axis; pdfs are per steradian.
#include <span>
#include <vector>

#include "lampyris/core/guided_search.h"
#include "lampyris/core/vec.h"

namespace lampyris {

Vec3d sampleCosineHemisphere(double u1, double u2);
double cosineHemispherePdf(double cosTheta);
Vec2d invertCosineHemisphere(const Vec3d& w);

Vec3d sampleUniformSphere(double u1, double u2);
double uniformSpherePdf();
Vec2d invertUniformSphere(const Vec3d& w);

// Directions uniform in solid angle within θ ≤ θmax of z (cosMax = cos θmax ∈ [−1, 1)): the
// sun's disk. The pdf is 1/(2π(1 − cosMax)) inside, 0 outside.
Vec3d sampleUniformCone(double cosMax, double u1, double u2);
double uniformConePdf(double cosMax, double cosTheta);
Vec2d invertUniformCone(double cosMax, const Vec3d& w);

// Points uniform on the unit disk (x, y), area density 1/π.
Vec2d sampleUniformDisk(double u1, double u2);
Vec2d invertUniformDisk(const Vec2d& p);

// Henyey–Greenstein phase function with asymmetry g ∈ (−1, 1): a direction about the axis z
// (the travel direction before scattering), cos θ ∝ the phase function, φ uniform. The pdf is
// the phase function itself (per sr), symmetric in the two directions.
Vec3d sampleHenyeyGreenstein(double g, double u1, double u2);
double henyeyGreensteinPdf(double cosTheta, double g);
Vec2d invertHenyeyGreenstein(double g, const Vec3d& w);

// Free flight in a homogeneous medium of coefficient sigma (per unit length): a distance with
// pdf σ·exp(−σ t); the probability of flying past t is exp(−σ t).
double sampleExponential(double sigma, double u);
double exponentialPdf(double sigma, double t);

// Piecewise-constant density on [0, 1) with n cells of equal width; weights need not sum to 1.
class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::span<const double> weights);
  // Returns x in [0,1); *pdf is the density in x; *cell the cell index.
  double sample(double u, double* pdf = nullptr, int* cell = nullptr) const;
  [[nodiscard]] double pdf(double x) const;
  [[nodiscard]] double invert(double x) const;
  [[nodiscard]] int cellCount() const { return int(weights_.size()); }
  [[nodiscard]] double integral() const { return total_ / double(weights_.size()); }  // ∫ f dx
  [[nodiscard]] double cellProbability(int i) const { return weights_[size_t(i)] / total_; }

 private:
  std::vector<double> weights_;
  std::vector<double> cdf_;  // size n + 1
  GuidedSearch cdfSearch_;
  double total_ = 0;
  double invCells_ = 1, pdfScale_ = 0;  // 1/n and n/total, so sampling divides once
};

// Piecewise-constant density on [0,1)^2 (rows over y, columns over x), marginal in y.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(std::span<const double> weights, int nx, int ny);
  Vec2d sample(double u1, double u2, double* pdf = nullptr) const;
  [[nodiscard]] double pdf(const Vec2d& p) const;
  [[nodiscard]] Vec2d invert(const Vec2d& p) const;

 private:
  std::vector<Distribution1D> rows_;
  Distribution1D marginal_;
  int nx_ = 0, ny_ = 0;
};

}  // namespace lampyris
