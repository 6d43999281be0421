// ABg scatter with a mirror lobe. In the projected plane (β = (wi.x, wi.y)), f·cos θi dω = f dβ,
// so the scatter lobe is the planar density A / (B + |x|^g) of x = β − β0 over the unit disk.
// x is sampled from a tabulated CDF over annuli (radii 2 (k/K)³, fine near the peak), uniform
// in area within an annulus so the planar density stays bounded at the peak; samples outside the unit disk are below
// the horizon and fail, which keeps the estimator unbiased and sampling consistent with pdf().
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "lampyris/bsdf/analytic.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/core/sampling.h"

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMaxRadius = 2;  // |β − β0| ≤ |β| + |β0| ≤ 2
constexpr int kRadialCells = 2048;

double radiusOf(int k) {
  const double t = double(k) / kRadialCells;
  return kMaxRadius * t * t * t;
}

class Abg final : public Bsdf {
 public:
  Abg(double A, double B, double g, double specular) : A_(A), B_(B), g_(g), specular_(specular) {
    // Weight of each annulus: ∫ 2π r / (B + r^g) dr over it (Simpson's rule).
    std::vector<double> w(kRadialCells);
    for (int k = 0; k < kRadialCells; ++k) {
      const double r0 = radiusOf(k), r1 = radiusOf(k + 1);
      auto integrand = [&](double r) { return 2 * kPi * r / (B_ + std::pow(r, g_)); };
      w[size_t(k)] = (r1 - r0) / 6 * (integrand(r0) + 4 * integrand(0.5 * (r0 + r1)) + integrand(r1));
    }
    radial_ = Distribution1D(w);
    double total = 0;
    for (double v : w) total += v;
    const double scatterBound = A_ * total;  // ≥ the scatter albedo at any incidence
    specularProbability_ = specular_ > 0 ? specular_ / (specular_ + scatterBound) : 0.0;
  }

  double eval(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    return analytic::abg(A_, B_, g_, wo, wi);
  }

  double pdf(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    return (1 - specularProbability_) * scatterPdf(wo, wi);
  }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                   TransportMode mode) const override {
    if (wo.z <= 0) return std::nullopt;
    if (uLobe < specularProbability_)
      return BsdfSample{{-wo.x, -wo.y, wo.z}, specular_ / specularProbability_, 0, kReflection | kSpecular, 1};
    int k;
    const double x = radial_.sample(u1, nullptr, &k);
    const double du = std::clamp(x * kRadialCells - k, 0.0, 1.0);
    const double r0 = radiusOf(k), r1 = radiusOf(k + 1);
    const double r = std::sqrt(r0 * r0 + du * (r1 * r1 - r0 * r0));
    const double phi = 2 * kPi * u2;
    const double bx = -wo.x + r * std::cos(phi), by = -wo.y + r * std::sin(phi);
    const double b2 = bx * bx + by * by;
    if (b2 >= 1) return std::nullopt;  // below the horizon
    const Vec3d wi{bx, by, std::sqrt(1 - b2)};
    const double p = pdf(wo, wi, nm, mode);
    if (p <= 0) return std::nullopt;
    return BsdfSample{wi, eval(wo, wi, nm, mode) * wi.z / p, p, kReflection | kGlossy, 1};
  }

  unsigned flags() const override { return kReflection | kGlossy | (specular_ > 0 ? unsigned(kSpecular) : 0u); }
  std::string toString() const override {
    return "Abg{A " + std::to_string(A_) + ", B " + std::to_string(B_) + ", g " + std::to_string(g_) + ", specular " +
           std::to_string(specular_) + "}";
  }

 private:
  // Density per steradian of the scatter lobe's sampler: planar density of x (constant over
  // each annulus) times cos θi.
  double scatterPdf(const Vec3d& wo, const Vec3d& wi) const {
    const double dx = wi.x + wo.x, dy = wi.y + wo.y;
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r >= kMaxRadius) return 0;
    const int k = std::clamp(int(std::cbrt(r / kMaxRadius) * kRadialCells), 0, kRadialCells - 1);
    const double r0 = radiusOf(k), r1 = radiusOf(k + 1);
    const double planar = radial_.cellProbability(k) / (kPi * (r1 * r1 - r0 * r0));
    return planar * wi.z;
  }

  double A_, B_, g_, specular_;
  Distribution1D radial_;
  double specularProbability_ = 0;
};

}  // namespace

std::unique_ptr<Bsdf> makeAbg(double A, double B, double g, double specular) {
  return std::make_unique<Abg>(std::max(0.0, A), std::max(1e-12, B), std::max(1e-3, g), std::clamp(specular, 0.0, 1.0));
}

}  // namespace lampyris
