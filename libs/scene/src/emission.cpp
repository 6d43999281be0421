#include "lampyris/scene/emission.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;

class LambertianProfile final : public EmissionProfile {
 public:
  Vec3d sample(double u1, double u2, double* weight) const override {
    *weight = 1.0;
    return sampleCosineHemisphere(u1, u2);
  }
  double density(const Vec3d& d) const override { return cosineHemispherePdf(d.z); }
  double pdf(const Vec3d& d) const override { return cosineHemispherePdf(d.z); }
  std::string toString() const override { return "lambertian"; }
};

Vec3d fromAngles(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
}  // namespace

std::shared_ptr<const EmissionProfile> makeLambertianProfile() { return std::make_shared<LambertianProfile>(); }

TabulatedProfile::TabulatedProfile(std::function<double(const Vec3d&)> intensityOf, std::string description,
                                   std::optional<double> exactIntegral)
    : intensity_(std::move(intensityOf)), description_(std::move(description)) {
  // Cell weight: the mean of a 3x3 sub-grid times the cell's solid angle; the same samples give
  // the quadrature of ∫ I dΩ when no exact integral is known.
  const int sub = 3;
  const double dTheta = kPi / kTheta, dPhi = 2 * kPi / kPhi;
  std::vector<double> w(size_t(kTheta) * size_t(kPhi));
  cellSolidAngle_.resize(size_t(kTheta));
  double sum = 0;
  for (int i = 0; i < kTheta; ++i) {
    cellSolidAngle_[size_t(i)] = dPhi * (std::cos(i * dTheta) - std::cos((i + 1) * dTheta));
    for (int j = 0; j < kPhi; ++j) {
      double cell = 0;
      for (int a = 0; a < sub; ++a)
        for (int b = 0; b < sub; ++b)
          cell += std::max(0.0, intensity_(fromAngles((i + (a + 0.5) / sub) * dTheta, (j + (b + 0.5) / sub) * dPhi)));
      cell *= cellSolidAngle_[size_t(i)] / (sub * sub);
      w[size_t(i) * size_t(kPhi) + size_t(j)] = cell;
      sum += cell;
    }
  }
  integral_ = exactIntegral.value_or(sum);
  // Floor: a cell whose sub-samples all read 0 may still hold light at its edges; a pdf that is
  // never zero keeps the estimator unbiased, at a negligible cost.
  const double floor = 1e-6 * sum / double(w.size());
  for (size_t i = 0; i < w.size(); ++i)
    w[i] += floor * cellSolidAngle_[i / size_t(kPhi)] / (4 * kPi / double(w.size()));
  dist_ = Distribution2D(w, kPhi, kTheta);
}

Vec3d TabulatedProfile::sample(double u1, double u2, double* weight) const {
  double pdfCell = 0;
  const Vec2d p = dist_.sample(u1, u2, &pdfCell);  // x → φ, y → θ row
  const int row = std::min(kTheta - 1, int(p.y * kTheta));
  const double frac = p.y * kTheta - row;  // uniform in cos θ within the row
  const double c0 = std::cos(row * kPi / kTheta), c1 = std::cos((row + 1) * kPi / kTheta);
  const double cosT = c0 + frac * (c1 - c0), sinT = std::sqrt(std::max(0.0, 1 - cosT * cosT));
  const double phi = 2 * kPi * p.x;
  const Vec3d d{sinT * std::cos(phi), sinT * std::sin(phi), cosT};
  const double pdfSolidAngle = solidAnglePdf(pdfCell, row);
  *weight = pdfSolidAngle > 0 && integral_ > 0 ? std::max(0.0, intensity_(d)) / (pdfSolidAngle * integral_) : 0.0;
  return d;
}

// A cell is 1/(kTheta·kPhi) of the unit square and covers cellSolidAngle_[row], uniformly in
// solid angle (uniform in cos θ and φ).
double TabulatedProfile::solidAnglePdf(double pdfUnitSquare, int row) const {
  return pdfUnitSquare / (double(kTheta) * kPhi) / cellSolidAngle_[size_t(row)];
}

double TabulatedProfile::pdf(const Vec3d& d) const {
  const double theta = std::acos(std::clamp(d.z, -1.0, 1.0));
  double phi = std::atan2(d.y, d.x);
  if (phi < 0) phi += 2 * kPi;
  const int row = std::min(kTheta - 1, int(theta / kPi * kTheta)),
            col = std::min(kPhi - 1, int(phi / (2 * kPi) * kPhi));
  return solidAnglePdf(dist_.pdf({(col + 0.5) / kPhi, (row + 0.5) / kTheta}), row);
}

double TabulatedProfile::density(const Vec3d& d) const {
  return integral_ > 0 ? std::max(0.0, intensity_(d)) / integral_ : 0.0;
}

}  // namespace lampyris
