#pragma once
// Fitting measured tables with Ceres to the analytic models of analytic.h, and the `fitted`
// material that reads the result back (.fit.yaml, docs/scene-file.md, "Output files").
//
// The fit: one residual per measured reflection value, w·(log(f_model + ε) − log(f + ε)) with
// w = √cos θs (the cost weights each value by the cosine that carries its energy) and
// ε = 1e-6 × the largest value; a Cauchy loss of scale 1 (a factor e) keeps outliers (specular spikes,
// detector glints) from dragging the fit; positive parameters are fitted by their logarithm
// within bounds; the best of several starts is kept. Parameters are keyed as the scene's
// material keys: `reflectance` (Lambert part), `A`, `B`, `g` (ABg), `alpha`, `ior` (GGX,
// Fresnel-weighted by a dielectric of index ior).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lampyris/bsdf/bsdf.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/error.h"

namespace lampyris {

enum class FitModel { LambertAbg, LambertGgx, Ggx, Abg };
Result<FitModel> parseFitModel(const std::string& name);  // "lambert+abg" | "lambert+ggx" | "ggx" | "abg"
std::string fitModelName(FitModel m);

struct FitIncidence {
  double thetaIDeg = 0;
  double tisMeasured = 0;  // ∫ f cos dω of the table's block (after its TIS normalisation)
  double tisFitted = 0;    // the same integral of the fitted model (Monte Carlo, 1e5 samples)
};

struct FitResult {
  FitModel model = FitModel::Abg;
  std::vector<std::pair<std::string, double>> parameters;
  double rmsLog = 0;  // √mean (ln f_fit − ln f)²
  double rmsRel = 0;  // √mean ((f_fit − f) / f)²
  int points = 0;
  int starts = 0;
  double wavelengthNm = 0;  // the wavelength fitted, 0 when the table is not spectral
  std::string source;
  std::vector<FitIncidence> incidences;
  std::vector<std::string> warnings;  // e.g. a poor fit
  [[nodiscard]] double parameter(const std::string& key) const;
};

constexpr double kPoorFitRmsLog = 0.25;  // above this the best fit is reported as poor

Result<FitResult> fitMeasuredTable(const MeasuredTable& table, FitModel model);
// Same on raw points (θs ≤ 90°), for synthetic tables in tests.
Result<FitResult> fitMeasuredPoints(const std::vector<MeasuredPoint>& points, FitModel model);

// The analytic model of a fit (the `fitted` material).
std::unique_ptr<Bsdf> makeFittedBsdf(const FitResult& fit);
std::string fitToYaml(const FitResult& fit);
Result<FitResult> readFitYaml(const std::string& path);
Result<std::unique_ptr<Bsdf>> loadFittedBsdf(const std::string& fitYamlPath);

// SVG of measured (points) against fitted (line) BSDF in the plane of incidence, one panel per
// incidence angle, log scale.
std::string fitPlotSvg(const MeasuredTable& table, const FitResult& fit);

}  // namespace lampyris
