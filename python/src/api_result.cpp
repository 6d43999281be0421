#include "api_result.h"

#include <filesystem>

#include "errors.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/lamp_check.h"
#include "lampyris/run/scene_regulation.h"
#include "lampyris/trace/output/image_output.h"

namespace lampyris::python {

Scene summaryOf(const Scene& s) {
  Scene out;
  out.path = s.path;
  out.sources = s.sources;
  out.intensity = s.intensity;
  out.images = s.images;
  out.regulation = s.regulation;
  out.functions = s.functions;
  out.trace = s.trace;
  out.fileUnitMm = s.fileUnitMm;
  return out;
}

regulation::Verdicts ApiResult::check(const CheckArgs& a) const {
  const Scene& scene = outcome_.scene;
  if (!outcome_.intensity)
    raiseInputError(
        Error{scene.path, 0, 0, "found no far field in this result, expected a scene with an intensity detector"});
  if (!(a.confidence > 0 && a.confidence < 1))
    raiseInputError("check: found confidence " + std::to_string(a.confidence) + ", expected a probability in (0, 1)");
  RegulationRequest request = scene.regulation.value_or(RegulationRequest{});
  if (a.standard) request.standard = *a.standard;
  if (a.function) request.function = *a.function;
  if (a.category) request.category = *a.category;
  if (a.color) request.color = *a.color;
  if (!scene.regulation && !a.standard)
    raiseInputError(
        Error{scene.path, 0, 0, "found no `regulation:` block, expected one or check(standard=..., function=...)"});
  auto reg = valueOrRaise(app::loadRegulationOf(request, scene.path));
  throwIfError(app::gridCoversRegulation(scene, reg));
  regulation::CheckOptions options;
  options.confidence = a.confidence;
  return valueOrRaise(regulation::check(reg, *outcome_.intensity, options));
}

namespace {

regulation::CheckOptions optionsAt(double confidence) {
  if (!(confidence > 0 && confidence < 1))
    raiseInputError("check: found confidence " + std::to_string(confidence) + ", expected a probability in (0, 1)");
  regulation::CheckOptions o;
  o.confidence = confidence;
  return o;
}

}  // namespace

regulation::LampVerdicts ApiResult::checkLamp(double confidence) const {
  if (!outcome_.functions)
    raiseInputError(Error{outcome_.scene.path, 0, 0,
                          "found no far field of the functions in this result, expected a "
                          "finished run of a scene with functions: and an intensity grid"});
  const app::LampRegulations regs = valueOrRaise(app::lampRegulationsOf(outcome_.scene));
  return valueOrRaise(app::checkLamp(regs, *outcome_.functions, optionsAt(confidence)));
}

regulation::Verdicts ApiResult::checkFunction(size_t f, double confidence) const {
  const lampyris::LampFunction& function = outcome_.scene.functions.at(f);
  auto reg = valueOrRaise(app::loadRegulationOf(function.regulation, outcome_.scene.path));
  return valueOrRaise(regulation::check(reg, outcome_.functionGrids.at(f), optionsAt(confidence)));
}

void ApiResult::save(const std::string& dir, std::optional<bool> report) {
  const bool lamp = !outcome_.scene.functions.empty();
  const bool withReport =
      report.value_or((outcome_.scene.regulation || lamp) && outcome_.intensity && !outcome_.interrupted());
  if (withReport && outcome_.interrupted())
    raiseInputError(
        "save: found an interrupted run, expected a finished one for a report (report=False saves the rest)");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) raiseInputError(Error{dir, 0, 0, "cannot create the output folder: " + ec.message()});
  outcome_.imagePngs.clear();
  for (const ImageResult& image : outcome_.images) {
    throwIfError(writeImageFiles(image, dir));
    outcome_.imagePngs.push_back((std::filesystem::path(dir) / ("image_" + image.name + ".png")).string());
  }
  app::RunOptions o = options_;
  o.outDir = dir;
  throwIfError(app::writeResultFiles(outcome_, o));
  if (!withReport) return;
  const regulation::ReportContext context = app::reportContextOf(outcome_, options_.scenePath);
  if (lamp) {
    throwIfError(regulation::writeLampReports(dir, checkLamp(0.95), outcome_.functionGrids, context));
    return;
  }
  const regulation::Verdicts verdicts = check({});
  throwIfError(regulation::writeReports(dir, verdicts, *outcome_.intensity, context));
}

}  // namespace lampyris::python
