// optimize.json, best.yaml, the best design's files and the objective's page (optimize_output.h).
#include "lampyris/run/optimize_output.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/design_writer.h"
#include "lampyris/run/lamp_check.h"
#include "lampyris/run/scene_regulation.h"
#include "optimize_plot.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;

std::string objectiveUnit(OptimizeGoal g) {
  switch (g) {
    case OptimizeGoal::LeastFlux:
      return "lm";
    case OptimizeGoal::MostMargin:
      return "-margin (1 = 100 %)";
    case OptimizeGoal::MostUniform:
      return "-uniformity (min/max)";
  }
  return "";
}

regulation::Verdict verdictOf(const std::string& s) {
  using regulation::Verdict;
  for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::Undecided, Verdict::NotChecked})
    if (regulation::toString(v) == s) return v;
  return Verdict::Undecided;
}

void parametersObject(JsonWriter& j, const std::vector<DesignParameter>& params, const std::vector<double>& x) {
  j.beginObject();
  for (size_t k = 0; k < params.size() && k < x.size(); ++k) j.field(params[k].name, x[k]);
  j.endObject();
}

void scoreFields(JsonWriter& j, const DesignScore& s) {
  j.field("objective", s.objective).field("objective_sigma", s.sigma).field("verdict", regulation::toString(s.verdict));
  j.field("total_flux_lm", s.totalFluxLm).field("flux_scale", s.fluxScale);
  if (std::isfinite(s.uniformity)) j.field("uniformity", s.uniformity).field("uniformity_sigma", s.uniformitySigma);
  if (s.governing) j.field("governing", regulation::marginText(s.governing));
  j.field("seconds", s.seconds).field("bvh_rebuilt", s.bvhRebuilt).field("passes", s.passes);
  if (!s.failure.empty()) j.field("failure", s.failure);
}

}  // namespace

std::string optimizeJson(const OptimizeOutcome& o, const OptimizeSpec& spec, const std::string& scenePath) {
  JsonWriter j;
  j.beginObject().field("scene", scenePath).field("goal", toString(spec.goal)).field("method", spec.method);
  j.field("objective_unit", objectiveUnit(spec.goal));
  j.key("parameters").beginArray();
  for (const DesignParameter& p : o.parameters)
    j.beginObject().field("name", p.name).field("low", p.low).field("high", p.high).field("start", p.start).endObject();
  j.endArray().key("evaluations").beginArray();
  for (const OptimizeEvaluation& e : o.evaluations) {
    j.beginObject().key("parameters");
    parametersObject(j, o.parameters, e.x);
    scoreFields(j, e.score);
    j.field("retrace", e.retrace).endObject();
  }
  j.endArray();
  if (o.best >= 0 && !o.bestX.empty()) {
    j.key("best").beginObject().field("evaluation", o.best).key("parameters");
    parametersObject(j, o.parameters, o.bestX);
    scoreFields(j, o.bestFinal);
    j.endObject();
  }
  j.field("stopped_by", o.stoppedBy.empty() ? std::string("running") : o.stoppedBy).endObject();
  return j.str() + "\n";
}

Status writeOptimizeProgress(const std::string& outDir, const OptimizeOutcome& outcome, const OptimizeSpec& spec,
                             const std::string& scenePath) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) return makeError(outDir, 0, "cannot create the folder: " + ec.message());
  return writeFileAtomically((fs::path(outDir) / "optimize.json").string(), optimizeJson(outcome, spec, scenePath));
}

namespace {

// The best design's usual files in DIR/best: the far field, run.json and the regulation's report.
Status writeBestRun(const fs::path& dir, const OptimizeOutcome& o, const RunOptions& run) {
  if (!o.bestRun) return {};
  RunOptions options = run;
  options.outDir = (dir / "best").string();
  std::error_code ec;
  fs::create_directories(options.outDir, ec);
  if (ec) return makeError(options.outDir, 0, "cannot create the folder: " + ec.message());
  LAMPYRIS_TRY(writeResultFiles(*o.bestRun, options));
  const RunOutcome& r = *o.bestRun;
  const regulation::ReportContext ctx = reportContextOf(r, run.scenePath);
  if (!r.scene.functions.empty() && r.functions) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto regs, lampRegulationsOf(r.scene));
    LAMPYRIS_ASSIGN_OR_RETURN(auto lamp, checkLamp(regs, *r.functions));
    return regulation::writeLampReports(options.outDir, lamp, r.functionGrids, ctx);
  }
  if (!r.scene.regulation || !r.intensity) return {};
  LAMPYRIS_ASSIGN_OR_RETURN(auto reg, regulationOf(r.scene));
  LAMPYRIS_ASSIGN_OR_RETURN(auto verdicts, regulation::check(reg, *r.intensity));
  return regulation::writeReports(options.outDir, verdicts, *r.intensity, ctx);
}

}  // namespace

Status writeOptimizeFiles(const std::string& outDir, const OptimizeOutcome& o, const OptimizeSpec& spec,
                          const RunOptions& run) {
  LAMPYRIS_TRY(writeOptimizeProgress(outDir, o, spec, run.scenePath));
  const fs::path dir(outDir);
  if (!o.bestSceneText.empty()) {
    LAMPYRIS_ASSIGN_OR_RETURN(const Scene best, loadSceneText(o.bestSceneText, run.scenePath));
    const DesignFiles files{"best.yaml", false,
                            "The best design of `lampyris optimize` on " + fs::absolute(run.scenePath).string() + " (" +
                                toString(spec.goal) + "); its generated parts are the .step files beside it."};
    LAMPYRIS_TRY(writeDesign(best, o.bestSceneText, dir, files));
  }
  LAMPYRIS_TRY(writeBestRun(dir, o, run));
  return writeFileAtomically((dir / "report.html").string(), optimizeReportHtml(o, spec, run.scenePath));
}

Result<std::vector<OptimizeEvaluation>> readOptimizeProgress(const std::string& outDir,
                                                             const std::vector<DesignParameter>& parameters) {
  const std::string path = (fs::path(outDir) / "optimize.json").string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return makeError(path, e.mark.line + 1, std::string("cannot read the optimisation to resume: ") + e.what());
  }
  const YAML::Node params = root["parameters"];
  if (!params || params.size() != parameters.size())
    return makeError(path, 0, "found other parameters than the scene's optimize block, expected the same to resume");
  for (size_t k = 0; k < parameters.size(); ++k)
    if (params[k]["name"].as<std::string>("") != parameters[k].name)
      return makeError(path, 0,
                       "found parameter '" + params[k]["name"].as<std::string>("") + "', expected '" +
                           parameters[k].name + "' to resume");
  std::vector<OptimizeEvaluation> out;
  for (const YAML::Node& e : root["evaluations"]) {
    OptimizeEvaluation ev;
    for (const DesignParameter& p : parameters) ev.x.push_back(e["parameters"][p.name].as<double>());
    DesignScore& s = ev.score;
    s.objective = e["objective"].IsNull() ? INFINITY : e["objective"].as<double>();
    s.sigma = e["objective_sigma"].IsNull() ? 0 : e["objective_sigma"].as<double>();
    s.verdict = verdictOf(e["verdict"].as<std::string>(""));
    s.totalFluxLm = e["total_flux_lm"].as<double>();
    s.fluxScale = e["flux_scale"].as<double>();
    s.seconds = e["seconds"].as<double>();
    s.passes = e["passes"].as<long>();
    s.failure = e["failure"].as<std::string>("");
    ev.retrace = e["retrace"].as<bool>();
    out.push_back(ev);
  }
  return out;
}

}  // namespace lampyris::app
