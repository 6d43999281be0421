#pragma once
// Angular emission profile of a source, in the source's frame (z = axis). Two densities per
// steradian: density(ω) = I(ω)/∫I dΩ, the normalised distribution (what the source emits), and
// pdf(ω), the one sample() draws from (∝ intensity where the profile is sampled exactly, an
// approximation of it where it is tabulated). sample() returns in *weight
// density(ω)/pdf(ω), 1 for exactly importance-sampled profiles: the mean of weights is 1, so a
// photon carries flux_lm / N times its weight.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/sampling.h"
#include "lampyris/core/vec.h"

namespace lampyris {

class EmissionProfile {
 public:
  virtual ~EmissionProfile() = default;
  virtual Vec3d sample(double u1, double u2, double* weight) const = 0;
  // Relative intensity I(ω)/∫I dΩ (per sr) in a local direction: the normalised distribution.
  [[nodiscard]] virtual double density(const Vec3d& dirLocal) const = 0;
  // The density sample() draws from (per sr).
  [[nodiscard]] virtual double pdf(const Vec3d& dirLocal) const = 0;
  [[nodiscard]] virtual std::string toString() const = 0;
};

// I ∝ cos θ on the front hemisphere.
std::shared_ptr<const EmissionProfile> makeLambertianProfile();

// A tabulated intensity function I(dirLocal) (cd, any scale), sampled from a grid of cells
// uniform in θ (0.25°) and φ (1°), so narrow beams near the axis are resolved. Within a cell
// directions are uniform in solid angle. The pdf is piecewise constant and positive wherever I
// may be (a small floor), and the weight I/(pdf·∫I) corrects it exactly: unbiased for the exact
// function, whatever its shape. `exactIntegral` (∫ I dΩ, when the caller knows it in closed
// form) replaces the grid quadrature in that normalisation.
class TabulatedProfile final : public EmissionProfile {
 public:
  TabulatedProfile(std::function<double(const Vec3d&)> intensityOf, std::string description,
                   std::optional<double> exactIntegral = std::nullopt);
  Vec3d sample(double u1, double u2, double* weight) const override;
  double density(const Vec3d& dirLocal) const override;
  double pdf(const Vec3d& dirLocal) const override;
  std::string toString() const override { return description_; }
  [[nodiscard]] double integral() const { return integral_; }  // ∫ I dΩ, lm when I is in cd

 private:
  static constexpr int kTheta = 720, kPhi = 360;
  // Per sr, from the density per unit square of dist_ in a cell of θ row `row`.
  [[nodiscard]] double solidAnglePdf(double pdfUnitSquare, int row) const;
  std::function<double(const Vec3d&)> intensity_;
  std::string description_;
  Distribution2D dist_;
  std::vector<double> cellSolidAngle_;  // per θ row
  double integral_ = 0;
};

}  // namespace lampyris
