#include "lampyris/core/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
double wrapUnit(double u) { return u < 0 ? u + 1 : u; }
}  // namespace

// Malley's method through the polar map: exactly invertible, unlike the concentric map's
// piecewise branches; the distortion does not matter for the tracer's variance.
Vec3d sampleCosineHemisphere(double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u1))};
}
double cosineHemispherePdf(double cosTheta) { return cosTheta > 0 ? cosTheta / kPi : 0; }
Vec2d invertCosineHemisphere(const Vec3d& w) {
  return {w.x * w.x + w.y * w.y, wrapUnit(std::atan2(w.y, w.x) / (2 * kPi))};
}

Vec3d sampleUniformSphere(double u1, double u2) {
  const double z = 1 - 2 * u1, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
double uniformSpherePdf() { return 1 / (4 * kPi); }
Vec2d invertUniformSphere(const Vec3d& w) { return {(1 - w.z) / 2, wrapUnit(std::atan2(w.y, w.x) / (2 * kPi))}; }

Vec3d sampleUniformCone(double cosMax, double u1, double u2) {
  const double z = 1 - u1 * (1 - cosMax), r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
double uniformConePdf(double cosMax, double cosTheta) {
  return cosTheta >= cosMax ? 1 / (2 * kPi * (1 - cosMax)) : 0.0;
}
Vec2d invertUniformCone(double cosMax, const Vec3d& w) {
  return {(1 - w.z) / (1 - cosMax), wrapUnit(std::atan2(w.y, w.x) / (2 * kPi))};
}

Vec2d sampleUniformDisk(double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi)};
}
Vec2d invertUniformDisk(const Vec2d& p) { return {p.x * p.x + p.y * p.y, wrapUnit(std::atan2(p.y, p.x) / (2 * kPi))}; }

namespace {
// cos θ of Henyey–Greenstein for a number u, and back.
double henyeyGreensteinCos(double g, double u) {
  if (std::abs(g) < 1e-4) return 1 - 2 * u;
  const double s = (1 - g * g) / (1 - g + 2 * g * u);
  return std::clamp((1 + g * g - s * s) / (2 * g), -1.0, 1.0);
}
double invertHenyeyGreensteinCos(double g, double cosTheta) {
  if (std::abs(g) < 1e-4) return (1 - cosTheta) / 2;
  const double s = std::sqrt(std::max(0.0, 1 + g * g - 2 * g * cosTheta));
  return ((1 - g * g) / s - 1 + g) / (2 * g);
}
}  // namespace

Vec3d sampleHenyeyGreenstein(double g, double u1, double u2) {
  const double cosT = henyeyGreensteinCos(g, u1), sinT = std::sqrt(std::max(0.0, 1 - cosT * cosT));
  const double phi = 2 * kPi * u2;
  return {sinT * std::cos(phi), sinT * std::sin(phi), cosT};
}
double henyeyGreensteinPdf(double cosTheta, double g) {
  const double d = 1 + g * g - 2 * g * cosTheta;
  return (1 - g * g) / (4 * kPi * d * std::sqrt(d));
}
Vec2d invertHenyeyGreenstein(double g, const Vec3d& w) {
  return {std::clamp(invertHenyeyGreensteinCos(g, w.z), 0.0, 1.0), wrapUnit(std::atan2(w.y, w.x) / (2 * kPi))};
}

double sampleExponential(double sigma, double u) { return -std::log1p(-u) / sigma; }
double exponentialPdf(double sigma, double t) { return t >= 0 ? sigma * std::exp(-sigma * t) : 0.0; }

Distribution1D::Distribution1D(std::span<const double> weights)
    : weights_(weights.begin(), weights.end()), cdf_(weights.size() + 1, 0.0) {
  for (size_t i = 0; i < weights_.size(); ++i) cdf_[i + 1] = cdf_[i] + std::max(0.0, weights_[i]);
  total_ = cdf_.back();
  if (total_ <= 0) {  // all-zero: fall back to uniform so sampling stays defined
    std::fill(weights_.begin(), weights_.end(), 1.0);
    for (size_t i = 0; i < weights_.size(); ++i) cdf_[i + 1] = double(i + 1);
    total_ = double(weights_.size());
  }
  for (double& c : cdf_) c /= total_;
  cdfSearch_ = GuidedSearch(cdf_);
  invCells_ = 1 / double(weights_.size());
  pdfScale_ = double(weights_.size()) / total_;
}

double Distribution1D::sample(double u, double* pdf, int* cell) const {
  const int i = std::clamp(int(cdfSearch_.lastNotAbove(cdf_, u)), 0, int(weights_.size()) - 1);
  const double width = cdf_[size_t(i) + 1] - cdf_[size_t(i)];
  const double du = width > 0 ? (u - cdf_[size_t(i)]) / width : 0.5;
  if (pdf) *pdf = weights_[size_t(i)] * pdfScale_;
  if (cell) *cell = i;
  constexpr double kBelowOne = 0x1.fffffffffffffp-1;  // nextafter(1, 0), without the libm call
  return std::min((double(i) + du) * invCells_, kBelowOne);
}

double Distribution1D::pdf(double x) const {
  const int n = int(weights_.size());
  const int i = std::clamp(int(x * n), 0, n - 1);
  return weights_[size_t(i)] / total_ * n;
}

double Distribution1D::invert(double x) const {
  const int n = int(weights_.size());
  const int i = std::clamp(int(x * n), 0, n - 1);
  const double du = x * n - i;
  return cdf_[size_t(i)] + du * (cdf_[size_t(i) + 1] - cdf_[size_t(i)]);
}

Distribution2D::Distribution2D(std::span<const double> w, int nx, int ny) : nx_(nx), ny_(ny) {
  std::vector<double> rowTotals(size_t(ny), 0.0);
  rows_.reserve(size_t(ny));
  for (int j = 0; j < ny; ++j) {
    auto row = w.subspan(size_t(j) * size_t(nx), size_t(nx));
    for (double v : row) rowTotals[size_t(j)] += std::max(0.0, v);
    rows_.emplace_back(row);
  }
  marginal_ = Distribution1D(rowTotals);
}

Vec2d Distribution2D::sample(double u1, double u2, double* pdf) const {
  double pdfY = 0, pdfX = 0;
  int row = 0;
  const double y = marginal_.sample(u2, &pdfY, &row);
  const double x = rows_[size_t(row)].sample(u1, &pdfX);
  if (pdf) *pdf = pdfX * pdfY;
  return {x, y};
}

double Distribution2D::pdf(const Vec2d& p) const {
  const int row = std::clamp(int(p.y * ny_), 0, ny_ - 1);
  return marginal_.pdf(p.y) * rows_[size_t(row)].pdf(p.x);
}

Vec2d Distribution2D::invert(const Vec2d& p) const {
  const int row = std::clamp(int(p.y * ny_), 0, ny_ - 1);
  return {rows_[size_t(row)].invert(p.x), marginal_.invert(p.y)};
}

}  // namespace lampyris
