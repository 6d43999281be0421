#include "run_json.h"

#include <tbb/version.h>

#include <algorithm>

#include "illuminance_stage.h"
#include "lampyris/core/json_writer.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/run/version.h"
#include "lampyris/trace/output/image_output.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/path_class_report.h"

namespace lampyris::app {

namespace {

// run.json's versions, scene, plan and settings.
void writeRunSetup(JsonWriter& j, const RunOutcome& r, const RunOptions& o, int threads) {
  j.field("lampyris_version", kLampyrisVersion);
  j.key("versions")
      .beginObject()
      .field("embree", EmbreeScene::embreeVersion())
      .field("tbb", std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR))
      .endObject();
  j.field("scene", r.scene.path);
  if (!o.sceneEdits.empty()) {
    j.key("scene_edits").beginArray();
    for (const auto& e : o.sceneEdits) j.value(e);
    j.endArray();
  }
  j.key("plan").beginObject();
  j.field("method", r.plan.method)
      .field("far_field", r.plan.farField)
      .field("camera_pass", r.plan.cameraPass)
      .field("photon_pass", r.plan.photonPass)
      .field("media", r.plan.media);
  j.key("notes").beginArray();
  for (const auto& n : r.plan.notes) j.value(n);
  j.endArray().endObject();
  const TraceSettings& t = r.scene.trace;
  j.key("settings").beginObject();
  j.field("seed", long(o.seed.value_or(t.seed)))
      .field("threads", threads)
      .field("ranks", MpiWorld::instance().size())
      .field("target_noise", o.targetNoise.value_or(t.targetNoise))
      .field("max_seconds", o.maxSeconds.value_or(t.maxSeconds))
      .field("photons_per_pass", t.photonsPerPass)
      .field("min_passes", t.minPasses)
      .field("max_passes", t.maxPasses)
      .field("max_bounces", long(t.maxBounces));
  j.endObject();
}

// With `functions:`: each function's far field (what its intensity_<name>.csv has no place for)
// and the source groups the trace tallied apart.
void writeFunctionsJson(JsonWriter& j, const FunctionFarFields& f, const std::vector<IntensityGrid>& grids) {
  j.field("source_tallies", long(f.groupCount()));
  j.key("functions").beginArray();
  for (size_t i = 0; i < f.size(); ++i) {
    const IntensityGrid& g = grids[i];
    double peak = 0;
    for (double y : g.Y) peak = std::max(peak, y);
    j.beginObject()
        .field("name", f.name(i))
        .field("file", "intensity_" + f.name(i) + ".csv")
        .field("max_cd", peak)
        .field("chromaticity_sigma", g.chromaticitySigma)
        .field("noise_method", toString(g.noiseMethod))
        .field("noise_dof", g.noiseDof)
        .endObject();
  }
  j.endArray();
}

}  // namespace

std::string runJson(const RunOutcome& r, const RunOptions& o, int threads) {
  JsonWriter j;
  j.beginObject();
  writeRunSetup(j, r, o, threads);
  const ProgressiveSummary& s = r.summary;
  j.field("resumed_from_pass", r.resumedFromPass);
  j.field("resume_possible", r.checkpointWrites.resumePossible());
  j.key("segments_per_rank").beginArray();
  for (long n : r.segmentsPerRank) j.value(n);
  j.endArray();
  j.field("passes", s.passes)
      .field("photons", s.photons)
      .field("noise_reached", s.noise)
      .field("noise_measure", "rms rel. standard error of the brightest 10% of bins")
      .field("seconds", s.seconds)
      .field("stopped_by", toString(s.reason))
      .field("seconds_to_noise_target_estimate", s.secondsToTarget);
  // Per pass (each pass is one full estimate of the lamp), in lumens.
  const double k = s.passes > 0 ? 1.0 / double(s.passes) : 0.0;
  j.key("energy_lm_per_pass")
      .beginObject()
      .field("emitted", s.energy.emitted * k)
      .field("escaped", s.energy.escaped * k)
      .field("escaped_into_grid", s.energy.escapedInGrid * k)
      .field("absorbed", s.energy.absorbed * k)
      .field("bounce_limit", s.energy.bounceLimit * k)
      .field("leaked", s.energy.leaked * k)
      .endObject();
  j.key("images").beginArray();
  for (const auto& img : r.images) writeImageJson(j, img);
  j.endArray();
  writeIlluminanceStageJson(j, r);
  if (r.intensity) {
    double peak = 0;
    for (double y : r.intensity->Y) peak = std::max(peak, y);
    // intensity.csv has no place for it: `check --results` reads it back from here.
    j.key("intensity")
        .beginObject()
        .field("convention", toString(r.intensity->convention))
        .field("max_cd", peak)
        .field("chromaticity_sigma", r.intensity->chromaticitySigma)
        .field("noise_method", toString(r.intensity->noiseMethod))
        .field("noise_dof", r.intensity->noiseDof)
        .field("interval",
               "ci95_low_cd, ci95_high_cd in intensity.csv: value -/+ t*rel_noise*value, t the Student "
               "quantile at 0.975 for noise_dof degrees of freedom");
    if (r.farFieldPathClasses) writePathClassesJson(j, *r.farFieldPathClasses);
    j.endObject();
  }
  if (r.functions) writeFunctionsJson(j, *r.functions, r.functionGrids);
  j.endObject();
  return j.str() + "\n";
}

}  // namespace lampyris::app
