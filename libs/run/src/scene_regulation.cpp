#include "lampyris/run/scene_regulation.h"

#include <filesystem>

#include "lampyris/regulation/checker.h"
#include "lampyris/run/report_images.h"
#include "lampyris/run/version.h"

namespace lampyris::app {

using namespace lampyris::regulation;

Result<Regulation> regulationOf(const Scene& scene) {
  if (!scene.regulation)
    return Error{scene.path, 0, 0, "found no `regulation:` block, expected one for evaluate (or use run)"};
  return loadRegulationOf(*scene.regulation, scene.path);
}

Result<Regulation> loadRegulationOf(const RegulationRequest& b, const std::string& scenePath) {
  Request r{b.standard, b.function, b.category, b.color};
  r.mounting = b.mounting == "low" ? Mounting::Low : b.mounting == "high" ? Mounting::High : Mounting::Normal;
  r.outboardSign = b.outboard == "left" ? -1 : +1;
  r.markedD = b.markedD;
  r.condition = b.condition;
  auto reg = loadRegulation(r, defaultRegulationsDir());
  // The regulation file's error, said of the scene's line that asked for it.
  const std::string where = b.line > 0 ? scenePath + ":" + std::to_string(b.line) : scenePath;
  if (!reg) return reg.error().withContext(where + ": regulation");
  return reg;
}

Status gridCoversRegulation(const Scene& scene, const Regulation& reg) {
  if (!scene.intensity) return Error{scene.path, 0, 0, "found no intensity detector, expected one for evaluate"};
  const RequiredGrid need = requiredGrid(reg);
  for (const HV& at : need.directions) {
    int ih = 0, iv = 0;
    if (!binCentredOn(scene.intensity->grid, at, ih, iv))
      return Error{scene.path, 0, 0,
                   "the intensity grid (h_deg " + scene.intensity->grid.h.toString() + ", v_deg " +
                       scene.intensity->grid.v.toString() + ") has no bin centred on test point " + pointName(at) +
                       ", expected a grid through every test point, e.g. h_deg " + need.h.toString() + ", v_deg " +
                       need.v.toString()};
  }
  return {};
}

ReportContext reportContextOf(const RunOutcome& outcome, const std::string& scenePath) {
  const ProgressiveSummary& s = outcome.summary;
  ReportContext ctx;
  ctx.title = std::filesystem::path(scenePath).filename().string();
  ctx.runPlan = describe(outcome.plan);
  ctx.info = {{"scene", scenePath},
              {"passes", std::to_string(s.passes)},
              {"photons", std::to_string(s.photons)},
              {"noise reached (brightest 10% of bins)", std::to_string(s.noise)},
              {"stopped by", toString(s.reason)},
              {"seconds", std::to_string(s.seconds)},
              {"estimated seconds to the noise target", std::to_string(s.secondsToTarget)},
              {"lampyris", kLampyrisVersion}};
  for (size_t i = 0; i < outcome.imagePngs.size() && i < outcome.images.size(); ++i)  // the PNGs as written
    ctx.images.push_back(
        reportImageOf(outcome.images[i], std::filesystem::path(outcome.imagePngs[i]).parent_path().string()));
  return ctx;
}

}  // namespace lampyris::app
