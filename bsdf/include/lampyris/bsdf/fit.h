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
//
// Uncertainty: the noise model behind the weights is ln f scattered with standard deviation
// σ/√cos θs (every weighted residual of variance σ²), σ unknown and estimated from the residuals
// at the optimum, σ̂² = Σ r² / (N − p). The standard errors are √diag(σ̂²·(JᵀJ)⁻¹) from
// ceres::Covariance (J of the residuals without the loss, which is near-quadratic for residuals
// ≪ 1), carried from the log coordinates to the parameters to first order (σ_A = A·σ_lnA). They
// ignore the bounds: a parameter at its bound has no meaningful σ. The kept start's Ceres
// termination (CONVERGENCE, NO_CONVERGENCE, FAILURE) is recorded; anything but CONVERGENCE
// adds a warning naming it and Ceres' message.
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

// Solver settings of every start; validate() names the field, its value and the bound.
struct FitOptions {
  int maxIterations = 200;  // Ceres' max_num_iterations per start, ≥ 1
  [[nodiscard]] Status validate() const;
};

struct FitResult {
  FitModel model = FitModel::Abg;
  std::vector<std::pair<std::string, double>> parameters;
  // σ of each parameter (same keys, same order); empty when not computed (a .fit.yaml written
  // before they were recorded), NaN where the covariance could not be computed.
  std::vector<std::pair<std::string, double>> standardErrors;
  // ceres::TerminationTypeToString of the kept start and Ceres' message; empty when unknown (an
  // older .fit.yaml).
  std::string termination, terminationMessage;
  [[nodiscard]] bool converged() const { return termination.empty() || termination == "CONVERGENCE"; }
  double rmsLog = 0;  // √mean (ln f_fit − ln f)²
  double rmsRel = 0;  // √mean ((f_fit − f) / f)²
  int points = 0;
  int starts = 0;
  double wavelengthNm = 0;  // the wavelength fitted, 0 when the table is not spectral
  std::string source;
  std::vector<FitIncidence> incidences;
  std::vector<std::string> warnings;  // e.g. a poor fit
  [[nodiscard]] double parameter(const std::string& key) const;
  [[nodiscard]] double standardError(const std::string& key) const;  // NaN when not known
};

constexpr double kPoorFitRmsLog = 0.25;  // above this the best fit is reported as poor

Result<FitResult> fitMeasuredTable(const MeasuredTable& table, FitModel model, const FitOptions& options = {});
// Same on raw points (θs ≤ 90°), for synthetic tables in tests.
Result<FitResult> fitMeasuredPoints(const std::vector<MeasuredPoint>& points, FitModel model,
                                    const FitOptions& options = {});

// The analytic model of a fit (the `fitted` material).
std::unique_ptr<Bsdf> makeFittedBsdf(const FitResult& fit);
std::string fitToYaml(const FitResult& fit);
Result<FitResult> readFitYaml(const std::string& path);
Result<std::unique_ptr<Bsdf>> loadFittedBsdf(const std::string& fitYamlPath);

// SVG of measured (points) against fitted (line) BSDF in the plane of incidence, one panel per
// incidence angle, log scale.
std::string fitPlotSvg(const MeasuredTable& table, const FitResult& fit);

}  // namespace lampyris
