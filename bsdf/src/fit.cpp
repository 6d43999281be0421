// Ceres fit of measured BRDF values to Lambert + ABg, Lambert + GGX, GGX or ABg.
#include "lampyris/bsdf/fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "lampyris/bsdf/analytic.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/bsdf/testing.h"

namespace lampyris {

namespace {
constexpr double kDeg = std::numbers::pi / 180;

struct ModelLayout {
  std::vector<std::string> names;  // fitted coordinates (log_ for logarithms)
  std::vector<double> lower, upper;
};

ModelLayout layoutOf(FitModel m) {
  const double lA[2] = {std::log(1e-8), std::log(1e4)}, lB[2] = {std::log(1e-8), std::log(10.0)};
  const double lAlpha[2] = {std::log(1e-3), 0.0};
  switch (m) {
    case FitModel::Abg:
      return {{"log_A", "log_B", "g"}, {lA[0], lB[0], 0.2}, {lA[1], lB[1], 4.0}};
    case FitModel::Ggx:
      return {{"log_alpha", "ior"}, {lAlpha[0], 1.01}, {lAlpha[1], 4.0}};
    case FitModel::LambertAbg:
      return {{"reflectance", "log_A", "log_B", "g"}, {0.0, lA[0], lB[0], 0.2}, {1.0, lA[1], lB[1], 4.0}};
    case FitModel::LambertGgx:
      return {{"reflectance", "log_alpha", "ior"}, {0.0, lAlpha[0], 1.01}, {1.0, lAlpha[1], 4.0}};
  }
  return {};
}

// The model's value, written once for double and Jets.
template <typename T>
T modelValue(FitModel m, const T* p, const Vec3d& wo, const Vec3d& wi) {
  using std::exp;
  switch (m) {
    case FitModel::Abg:
      return analytic::abg(exp(p[0]), exp(p[1]), p[2], wo, wi);
    case FitModel::Ggx:
      return analytic::ggxDielectricReflection(exp(p[0]), p[1], wo, wi);
    case FitModel::LambertAbg:
      return analytic::lambert(p[0]) + analytic::abg(exp(p[1]), exp(p[2]), p[3], wo, wi);
    case FitModel::LambertGgx:
      return analytic::lambert(p[0]) + analytic::ggxDielectricReflection(exp(p[1]), p[2], wo, wi);
  }
  return T(0);
}

struct Sample {
  Vec3d wo, wi;
  double value, weight;
};

struct LogResidual {
  FitModel model;
  Sample s;
  double eps;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    using std::log;
    r[0] = T(s.weight) * (log(modelValue(model, p[0], s.wo, s.wi) + T(eps)) - T(std::log(s.value + eps)));
    return true;
  }
};

Vec3d directionOf(double thetaDeg, double phiDeg) {
  const double t = thetaDeg * kDeg, p = phiDeg * kDeg;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

std::vector<std::vector<double>> startsOf(FitModel m, const std::vector<Sample>& samples) {
  std::vector<double> values;
  for (const auto& s : samples) values.push_back(s.value);
  std::sort(values.begin(), values.end());
  const double peak = values.back(), floorValue = values[values.size() / 10];
  const double rho = std::clamp(floorValue * std::numbers::pi, 0.0, 0.95);
  std::vector<std::vector<double>> starts;
  for (double B : {1e-4, 1e-2, 1.0})
    for (double g : {1.0, 2.0, 3.0}) {
      const double logA = std::log(std::max(peak, 1e-6) * B);
      if (m == FitModel::Abg) starts.push_back({logA, std::log(B), g});
      if (m == FitModel::LambertAbg) starts.push_back({rho, logA, std::log(B), g});
    }
  for (double alpha : {0.01, 0.05, 0.2, 0.6})
    for (double ior : {1.3, 1.5, 2.2}) {
      if (m == FitModel::Ggx) starts.push_back({std::log(alpha), ior});
      if (m == FitModel::LambertGgx) starts.push_back({rho, std::log(alpha), ior});
    }
  return starts;
}

// One residual block per sample on the parameter block p, within the layout's bounds.
void buildProblem(FitModel m, const std::vector<Sample>& samples, double eps, std::vector<double>* p,
                  ceres::Problem* problem) {
  const ModelLayout layout = layoutOf(m);
  const int n = int(layout.names.size());
  for (const auto& s : samples) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<LogResidual, 4>(new LogResidual{m, s, eps});
    cost->AddParameterBlock(n);
    cost->SetNumResiduals(1);
    problem->AddResidualBlock(cost, new ceres::CauchyLoss(1.0), p->data());
  }
  for (int k = 0; k < n; ++k) {
    problem->SetParameterLowerBound(p->data(), k, layout.lower[size_t(k)]);
    problem->SetParameterUpperBound(p->data(), k, layout.upper[size_t(k)]);
  }
}

struct Solved {
  double cost = INFINITY;
  std::string termination, message;
};

Solved solve(FitModel m, const std::vector<Sample>& samples, double eps, const FitOptions& fitOptions,
             std::vector<double>* p) {
  const ModelLayout layout = layoutOf(m);
  for (size_t k = 0; k < layout.names.size(); ++k) (*p)[k] = std::clamp((*p)[k], layout.lower[k], layout.upper[k]);
  ceres::Problem problem;
  buildProblem(m, samples, eps, p, &problem);
  ceres::Solver::Options options;
  options.max_num_iterations = fitOptions.maxIterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {summary.final_cost, ceres::TerminationTypeToString(summary.termination_type), summary.message};
}

// Σ r² of the weighted log residuals (without the loss) at p.
double sumOfSquares(FitModel m, const std::vector<Sample>& samples, double eps, const std::vector<double>& p) {
  double sum = 0;
  for (const auto& s : samples)
    sum += std::pow(s.weight * (std::log(modelValue(m, p.data(), s.wo, s.wi) + eps) - std::log(s.value + eps)), 2);
  return sum;
}

// σ of each fitted coordinate: √diag(σ̂²·(JᵀJ)⁻¹) at p (fit.h, "Uncertainty"); NaN when the
// Jacobian is rank deficient.
std::vector<double> coordinateErrors(FitModel m, const std::vector<Sample>& samples, double eps,
                                     std::vector<double> p) {
  const size_t n = p.size();
  std::vector<double> out(n, NAN);
  if (samples.size() <= n) return out;
  ceres::Problem problem;
  buildProblem(m, samples, eps, &p, &problem);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.apply_loss_function = false;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks{{p.data(), p.data()}};
  if (!covariance.Compute(blocks, &problem)) return out;
  std::vector<double> c(n * n);
  if (!covariance.GetCovarianceBlock(p.data(), p.data(), c.data())) return out;
  const double residualVariance = sumOfSquares(m, samples, eps, p) / double(samples.size() - n);
  for (size_t k = 0; k < n; ++k) out[k] = std::sqrt(std::max(0.0, c[k * n + k]) * residualVariance);
  return out;
}

std::vector<std::pair<std::string, double>> namedParameters(FitModel m, const std::vector<double>& p) {
  const auto layout = layoutOf(m);
  std::vector<std::pair<std::string, double>> out;
  for (size_t k = 0; k < layout.names.size(); ++k) {
    const std::string& n = layout.names[k];
    if (n.rfind("log_", 0) == 0)
      out.emplace_back(n.substr(4), std::exp(p[k]));
    else
      out.emplace_back(n, p[k]);
  }
  return out;
}

// σ of the parameters from those of the coordinates: σ_x = x·σ_ln x for a log coordinate.
std::vector<std::pair<std::string, double>> namedErrors(FitModel m, const std::vector<double>& p,
                                                        const std::vector<double>& sigma) {
  auto out = namedParameters(m, p);
  const auto layout = layoutOf(m);
  for (size_t k = 0; k < out.size(); ++k)
    out[k].second = layout.names[k].rfind("log_", 0) == 0 ? out[k].second * sigma[k] : sigma[k];
  return out;
}

}  // namespace

Status FitOptions::validate() const {
  if (maxIterations < 1)
    return makeError("", 0, "found max_iterations " + std::to_string(maxIterations) + ", expected a whole number ≥ 1");
  return {};
}

Result<FitModel> parseFitModel(const std::string& name) {
  if (name == "lambert+abg") return FitModel::LambertAbg;
  if (name == "lambert+ggx") return FitModel::LambertGgx;
  if (name == "ggx") return FitModel::Ggx;
  if (name == "abg") return FitModel::Abg;
  return makeError("", 0, "found model '" + name + "', expected lambert+abg, lambert+ggx, ggx or abg");
}

std::string fitModelName(FitModel m) {
  switch (m) {
    case FitModel::LambertAbg:
      return "lambert+abg";
    case FitModel::LambertGgx:
      return "lambert+ggx";
    case FitModel::Ggx:
      return "ggx";
    case FitModel::Abg:
      return "abg";
  }
  return "";
}

double FitResult::parameter(const std::string& key) const {
  for (const auto& [k, v] : parameters)
    if (k == key) return v;
  return NAN;
}

double FitResult::standardError(const std::string& key) const {
  for (const auto& [k, v] : standardErrors)
    if (k == key) return v;
  return NAN;
}

Result<FitResult> fitMeasuredPoints(const std::vector<MeasuredPoint>& points, FitModel model,
                                    const FitOptions& options) {
  LAMPYRIS_TRY(options.validate());
  std::vector<Sample> samples;
  double peak = 0;
  for (const auto& pt : points) {
    if (!(pt.value > 0) || pt.thetaSDeg >= 90) continue;
    const Vec3d wo = directionOf(pt.thetaIDeg, 0), wi = directionOf(pt.thetaSDeg, pt.phiSDeg);
    samples.push_back({wo, wi, pt.value, std::sqrt(std::max(0.0, wi.z))});
    peak = std::max(peak, pt.value);
  }
  const auto layout = layoutOf(model);
  if (samples.size() < layout.names.size() + 1)
    return makeError("", 0,
                     "found " + std::to_string(samples.size()) + " positive reflection values, expected at least " +
                         std::to_string(layout.names.size() + 1) + " to fit " + fitModelName(model));
  const double eps = 1e-6 * peak;
  FitResult fit;
  fit.model = model;
  Solved bestSolved;
  std::vector<double> best;
  for (auto start : startsOf(model, samples)) {
    const Solved solved = solve(model, samples, eps, options, &start);
    ++fit.starts;
    if (solved.cost < bestSolved.cost) {
      bestSolved = solved;
      best = start;
    }
  }
  if (best.empty())
    return makeError(
        "", 0,
        "found no finite cost in " + std::to_string(fit.starts) + " starts, expected a fit of " + fitModelName(model));
  fit.parameters = namedParameters(model, best);
  fit.standardErrors = namedErrors(model, best, coordinateErrors(model, samples, eps, best));
  fit.termination = bestSolved.termination;
  fit.terminationMessage = bestSolved.message;
  if (!fit.converged())
    fit.warnings.push_back("the " + fitModelName(model) + " fit did not converge: Ceres ended with " + fit.termination +
                           ": " + fit.terminationMessage);
  for (const auto& error : fit.standardErrors)
    if (!std::isfinite(error.second)) {
      fit.warnings.push_back("the standard errors of the " + fitModelName(model) +
                             " fit are unknown: its Jacobian is rank deficient (a parameter the data do not fix)");
      break;
    }
  double sumLog = 0, sumRel = 0;
  for (const auto& s : samples) {
    const double f = modelValue(model, best.data(), s.wo, s.wi);
    sumLog += std::pow(std::log(f + eps) - std::log(s.value + eps), 2);
    sumRel += std::pow((f - s.value) / s.value, 2);
  }
  fit.points = int(samples.size());
  fit.rmsLog = std::sqrt(sumLog / double(samples.size()));
  fit.rmsRel = std::sqrt(sumRel / double(samples.size()));
  if (fit.rmsLog > kPoorFitRmsLog)
    fit.warnings.push_back("the best " + fitModelName(model) + " fit is poor: rms_log " + std::to_string(fit.rmsLog) +
                           " > " + std::to_string(kPoorFitRmsLog) + " (rms_rel " + std::to_string(fit.rmsRel) + ")");
  // TIS of the fitted model at each incidence of the data.
  std::map<double, bool> incidences;
  for (const auto& pt : points) incidences[pt.thetaIDeg] = true;
  const auto bsdf = makeFittedBsdf(fit);
  for (const auto& [theta, unused] : incidences) {
    (void)unused;
    const auto f = testing::whiteFurnace(*bsdf, directionOf(theta, 0), 100000, 17);
    fit.incidences.push_back({theta, NAN, f.albedo});
    if (f.albedo - 3 * f.standardError > 1)
      fit.warnings.push_back("the fitted " + fitModelName(model) + " returns more than it receives at incidence " +
                             std::to_string(theta) + "°: ∫ f cos dω = " + std::to_string(f.albedo) +
                             " (the Lambert part is not reduced by the lobe's Fresnel reflection)");
  }
  return fit;
}

Result<FitResult> fitMeasuredTable(const MeasuredTable& table, FitModel model, const FitOptions& options) {
  if (table.klems)
    return makeError(table.file, 0,
                     "found an LBNL Klems system BSDF, expected surface-scatter data to fit (Klems matrices are traced "
                     "as measured, not fitted)");
  // One wavelength: the one nearest 555 nm when the table is spectral.
  double nm = 0;
  for (const auto& p : table.points)
    if (p.nm > 0 && (nm == 0 || std::abs(p.nm - 555) < std::abs(nm - 555))) nm = p.nm;
  std::vector<MeasuredPoint> points;
  for (const auto& p : table.points)
    if (p.nm == nm && p.thetaSDeg < 90) points.push_back(p);
  if (points.empty())
    return makeError(table.file, 0, "found no reflection values, expected a BRDF to fit (BTDF tables are not fitted)");
  auto fit = fitMeasuredPoints(points, model, options);
  if (!fit) return fit.error().withContext(table.file);
  fit->wavelengthNm = nm;
  fit->source = table.file;
  for (auto& inc : fit->incidences)
    for (const auto& b : table.blocks)
      if (!b.transmission && b.nm == nm && b.thetaIDeg == inc.thetaIDeg) inc.tisMeasured = blockEnergy(b);
  return fit;
}

std::unique_ptr<Bsdf> makeFittedBsdf(const FitResult& fit) {
  const double rho = fit.parameter("reflectance");
  auto abg = [&] { return makeAbg(fit.parameter("A"), fit.parameter("B"), fit.parameter("g"), 0.0); };
  auto ggx = [&] {
    return makeGgxDielectricReflection(fit.parameter("alpha"), Spectrum::constant(fit.parameter("ior")));
  };
  auto withLambert = [&](std::unique_ptr<Bsdf> lobe) {
    // Select each part by its albedo at 30°, so sampling follows the energy.
    const double lobeAlbedo = testing::whiteFurnace(*lobe, directionOf(30, 0), 20000, 23).albedo;
    std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts;
    parts.emplace_back(1.0, makeLambertReflection(Spectrum::constant(rho)));
    parts.emplace_back(1.0, std::move(lobe));
    return makeMixture(std::move(parts), {std::max(rho, 1e-3), std::max(lobeAlbedo, 1e-3)});
  };
  switch (fit.model) {
    case FitModel::Abg:
      return abg();
    case FitModel::Ggx:
      return ggx();
    case FitModel::LambertAbg:
      return withLambert(abg());
    case FitModel::LambertGgx:
      return withLambert(ggx());
  }
  return nullptr;
}

}  // namespace lampyris
