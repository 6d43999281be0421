// The .fit.yaml (docs/scene-file.md, "Output files") written by `lampyris fit` and read by the `fitted`
// material, and the SVG plot of a fit.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "lampyris/bsdf/fit.h"
#include "lampyris/core/text.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris {

namespace {

YamlKeys parameterKeys(FitModel m) {
  switch (m) {
    case FitModel::Abg:
      return {"A", "B", "g"};
    case FitModel::Ggx:
      return {"alpha", "ior"};
    case FitModel::LambertAbg:
      return {"reflectance", "A", "B", "g"};
    case FitModel::LambertGgx:
      return {"reflectance", "alpha", "ior"};
  }
  return {};
}

}  // namespace

std::string fitToYaml(const FitResult& fit) {
  YAML::Emitter out;
  out.SetDoublePrecision(8);
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << fitModelName(fit.model);
  if (!fit.source.empty()) out << YAML::Key << "source" << YAML::Value << fit.source;
  if (fit.wavelengthNm > 0) out << YAML::Key << "wavelength_nm" << YAML::Value << fit.wavelengthNm;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : fit.parameters) out << YAML::Key << k << YAML::Value << v;
  out << YAML::EndMap;
  if (!fit.standardErrors.empty()) {
    out << YAML::Key << "standard_errors" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : fit.standardErrors) {
      out << YAML::Key << k << YAML::Value;
      if (std::isfinite(v))
        out << v;
      else
        out << YAML::Null;  // not computed: rank-deficient Jacobian
    }
    out << YAML::EndMap;
  }
  if (!fit.termination.empty()) {
    out << YAML::Key << "termination" << YAML::Value << fit.termination;
    out << YAML::Key << "termination_message" << YAML::Value << fit.terminationMessage;
  }
  out << YAML::Key << "rms_log" << YAML::Value << fit.rmsLog;
  out << YAML::Key << "rms_rel" << YAML::Value << fit.rmsRel;
  out << YAML::Key << "points" << YAML::Value << fit.points;
  out << YAML::Key << "starts" << YAML::Value << fit.starts;
  out << YAML::Key << "incidences" << YAML::Value << YAML::BeginSeq;
  for (const auto& i : fit.incidences) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "theta_i_deg" << YAML::Value << i.thetaIDeg;
    out << YAML::Key << "tis_measured" << YAML::Value;
    if (std::isfinite(i.tisMeasured))
      out << i.tisMeasured;
    else
      out << YAML::Null;
    out << YAML::Key << "tis_fitted" << YAML::Value << i.tisFitted << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!fit.warnings.empty()) {
    out << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
    for (const auto& w : fit.warnings) out << w;
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

Status readParameters(YamlMap& root, FitResult& fit) {
  YamlContext& ctx = root.context();
  if (!root.has("parameters"))
    return ctx.error(root.self(), "found no 'parameters' mapping, expected the model's parameters");
  const YamlKeys keys = parameterKeys(fit.model);
  LAMPYRIS_ASSIGN_OR_RETURN(auto params, root.map("parameters", keys));
  for (const auto& kv : params.self()) {
    const std::string k = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) continue;  // an unknown key, recorded
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, params.nonNegative(k));
    fit.parameters.emplace_back(k, v);
  }
  for (std::string_view k : keys)
    if (!params.has(k))
      return ctx.error(params.self(),
                       "found no parameter '" + std::string(k) + "', expected it for " + fitModelName(fit.model));
  return {};
}

// `standard_errors` (optional: files written before it have none), a σ ≥ 0 or null per parameter.
Status readStandardErrors(YamlMap& root, FitResult& fit) {
  if (!root.has("standard_errors")) return {};
  const YamlKeys keys = parameterKeys(fit.model);
  LAMPYRIS_ASSIGN_OR_RETURN(auto errors, root.map("standard_errors", keys));
  for (std::string_view k : keys) {
    if (!errors.has(k)) continue;
    if (errors.node(k).IsNull()) {
      fit.standardErrors.emplace_back(std::string(k), std::nan(""));
      continue;
    }
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, errors.nonNegative(k));
    fit.standardErrors.emplace_back(std::string(k), v);
  }
  errors.finish();
  return {};
}

Status readIncidences(YamlMap& root, FitResult& fit) {
  if (!root.has("incidences")) return {};
  for (const auto& n : root.node("incidences")) {
    LAMPYRIS_ASSIGN_OR_RETURN(
        auto m, YamlMap::from(n, root.context(), "an incidence", {"theta_i_deg", "tis_measured", "tis_fitted"}));
    FitIncidence i;
    LAMPYRIS_ASSIGN_OR_RETURN(i.thetaIDeg, m.number("theta_i_deg"));
    if (m.has("tis_measured") && m.node("tis_measured").IsNull())
      i.tisMeasured = std::nan("");  // not measured
    else {
      LAMPYRIS_ASSIGN_OR_RETURN(i.tisMeasured, m.number("tis_measured"));
    }
    LAMPYRIS_ASSIGN_OR_RETURN(i.tisFitted, m.number("tis_fitted"));
    m.finish();
    fit.incidences.push_back(i);
  }
  return {};
}

Result<FitResult> readFit(YamlContext& ctx, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto root,
      YamlMap::from(node, ctx, "a .fit.yaml",
                    {"model", "source", "wavelength_nm", "parameters", "standard_errors", "termination",
                     "termination_message", "rms_log", "rms_rel", "points", "starts", "incidences", "warnings"}));
  FitResult fit;
  if (!root.has("model"))
    return ctx.error(node, "found no 'model', expected one of lambert+abg, lambert+ggx, ggx, abg");
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string model, root.string("model"));
  auto parsed = parseFitModel(model);
  if (!parsed) return ctx.error(root.node("model"), parsed.error().message);
  fit.model = *parsed;
  LAMPYRIS_TRY(readParameters(root, fit));
  LAMPYRIS_TRY(readStandardErrors(root, fit));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.termination, root.string("termination", fit.termination));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.terminationMessage, root.string("termination_message", fit.terminationMessage));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.rmsLog, root.number("rms_log", fit.rmsLog));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.rmsRel, root.number("rms_rel", fit.rmsRel));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.wavelengthNm, root.number("wavelength_nm", fit.wavelengthNm));
  LAMPYRIS_ASSIGN_OR_RETURN(fit.source, root.string("source", fit.source));
  LAMPYRIS_ASSIGN_OR_RETURN(const long points, root.integer("points", fit.points));
  LAMPYRIS_ASSIGN_OR_RETURN(const long starts, root.integer("starts", fit.starts));
  fit.points = int(points);
  fit.starts = int(starts);
  if (root.has("warnings")) {
    LAMPYRIS_ASSIGN_OR_RETURN(fit.warnings, root.strings("warnings"));
  }
  LAMPYRIS_TRY(readIncidences(root, fit));
  root.finish();
  return fit;
}

}  // namespace

Result<FitResult> readFitYaml(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, parseYamlFile(path));
  YamlContext ctx(path);
  // Unknown keys first: a misspelt key is reported as itself, not as the error it leads to.
  return ctx.check(readFit(ctx, root));
}

Result<std::unique_ptr<Bsdf>> loadFittedBsdf(const std::string& fitYamlPath) {
  LAMPYRIS_ASSIGN_OR_RETURN(const FitResult fit, readFitYaml(fitYamlPath));
  return makeFittedBsdf(fit);
}

std::string fitPlotSvg(const MeasuredTable& table, const FitResult& fit) {
  auto measured = makeTabulatedBsdf(table);
  const auto fitted = makeFittedBsdf(fit);
  const double nm = fit.wavelengthNm > 0 ? fit.wavelengthNm : 550;
  std::vector<double> incidences;
  for (const auto& b : table.blocks)
    if (!b.transmission && std::find(incidences.begin(), incidences.end(), b.thetaIDeg) == incidences.end())
      incidences.push_back(b.thetaIDeg);
  std::sort(incidences.begin(), incidences.end());
  const int cols = std::min<int>(4, int(incidences.size())), rows = (int(incidences.size()) + cols - 1) / cols;
  const double w = 300, h = 220, margin = 40;
  // Common log range over what is plotted.
  auto inPlane = [](double thetaI, double m) {
    const double d = std::numbers::pi / 180;
    return std::pair<Vec3d, Vec3d>{{std::sin(thetaI * d), 0, std::cos(thetaI * d)},
                                   {-std::sin(m * d), 0, std::cos(m * d)}};
  };
  double lo = INFINITY, hi = -INFINITY;
  for (double t : incidences)
    for (int m = -89; m <= 89; ++m) {
      const auto [wo, wi] = inPlane(t, m);
      for (double v : {measured ? (*measured)->eval(wo, wi, nm, TransportMode::Importance) : 0.0,
                       fitted->eval(wo, wi, nm, TransportMode::Importance)})
        if (v > 0) {
          lo = std::min(lo, std::log10(v));
          hi = std::max(hi, std::log10(v));
        }
    }
  if (!std::isfinite(lo)) {
    lo = -3;
    hi = 0;
  }
  lo = std::floor(lo), hi = std::ceil(hi + 1e-9);
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cols * w << "\" height=\"" << rows * h + 30
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<text x=\"8\" y=\"18\" font-size=\"13\">" << fitModelName(fit.model) << " fit of " << table.file
    << " in the plane of incidence"
    << (fit.wavelengthNm > 0 ? " at " + std::to_string(int(fit.wavelengthNm)) + " nm" : "")
    << ": BSDF (1/sr, log) against signed θs (°); "
    << "dots measured, line fitted; rms_log " << std::setprecision(3) << fit.rmsLog << std::setprecision(1)
    << "</text>\n";
  for (size_t k = 0; k < incidences.size(); ++k) {
    const double x0 = double(k % size_t(cols)) * w + margin, y0 = 30 + double(k / size_t(cols)) * h + 10;
    const double pw = w - margin - 10, ph = h - margin - 10;
    auto X = [&](double m) { return x0 + (m + 90) / 180 * pw; };
    auto Y = [&](double v) { return y0 + ph - (std::log10(v) - lo) / (hi - lo) * ph; };
    s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
    s << "<text x=\"" << x0 + 4 << "\" y=\"" << y0 + 14 << "\">θi = " << incidences[k] << "°</text>\n";
    for (double d = lo; d <= hi; d += 1)
      s << "<text x=\"" << x0 - 4 << "\" y=\"" << Y(std::pow(10, d)) + 4 << "\" text-anchor=\"end\">1e" << int(d)
        << "</text>\n";
    for (int m : {-90, -45, 0, 45, 90})
      s << "<text x=\"" << X(m) << "\" y=\"" << y0 + ph + 14 << "\" text-anchor=\"middle\">" << m << "</text>\n";
    std::string line;
    for (int m = -89; m <= 89; ++m) {
      const auto [wo, wi] = inPlane(incidences[k], m);
      const double f = fitted->eval(wo, wi, nm, TransportMode::Importance);
      if (f > 0) {
        std::ostringstream p;
        p << std::fixed << std::setprecision(1) << X(m) << "," << Y(f) << " ";
        line += p.str();
      }
      const double v = measured ? (*measured)->eval(wo, wi, nm, TransportMode::Importance) : 0.0;
      if (v > 0 && m % 2 == 0) s << "<circle cx=\"" << X(m) << "\" cy=\"" << Y(v) << "\" r=\"1.8\" fill=\"#c33\"/>\n";
    }
    s << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"#226\" stroke-width=\"1.5\"/>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace lampyris
