#include "lampyris/run/sun_sweep.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/json_writer.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris::app {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string folderOf(double elevationDeg, double azimuthDeg) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "sun_el%g_az%g", elevationDeg, azimuthDeg);
  return buf;
}

// The lit pixels of each lit image (imageStatistics' threshold); one mask per image.
std::vector<std::vector<bool>> litMasks(const std::vector<ImageResult>& lit) {
  std::vector<std::vector<bool>> masks;
  for (const ImageResult& img : lit) {
    std::vector<bool> m(img.Y.size());
    for (size_t i = 0; i < m.size(); ++i) m[i] = img.Y[i] > 0 && img.Y[i] >= img.stats.litThresholdCdM2;
    masks.push_back(std::move(m));
  }
  return masks;
}

// An image's mean over `mask` (all pixels when the mask is empty) and its maximum.
ImageLuminance luminanceOf(const ImageResult& img, const std::vector<bool>& mask) {
  ImageLuminance l{img.name, 0, 0, 0, img.noise};
  double sum = 0;
  for (size_t i = 0; i < img.Y.size(); ++i) {
    l.maxCdM2 = std::max(l.maxCdM2, img.Y[i]);
    if (!mask.empty() && !mask[i]) continue;
    sum += img.Y[i];
    ++l.pixels;
  }
  l.meanCdM2 = l.pixels > 0 ? sum / double(l.pixels) : 0;
  return l;
}

// One run of `scene` as it stands into OUT/folder; the scene comes back in *scene.
Result<RunOutcome> runInto(Scene& scene, const RunOptions& base, const EmbreeScene& embree, const std::string& folder,
                           std::vector<std::string> edits) {
  RunOptions o = base;
  o.outDir = (std::filesystem::path(base.outDir) / folder).string();
  o.embree = &embree;
  o.skipFarField = true;
  o.sceneEdits = std::move(edits);
  RunOutcome r;
  r.scene = std::move(scene);
  const Status s = runSceneInto(r, o);
  scene = std::move(r.scene);
  if (!s) return s.error();
  return r;
}

// The lit lamp: every source but the sun, images only.
Status runLit(Scene& scene, const RunOptions& o, const EmbreeScene& embree, SunSweepTable& t,
              std::vector<std::vector<bool>>& masks) {
  std::vector<Source> all = scene.sources;
  std::optional<PartIrradianceDetector> parts = scene.partIrradiance;
  std::vector<IlluminanceReceiver> receivers = scene.illuminance;
  scene.sources.erase(scene.sources.begin() + long(scene.sunSweep->source));
  scene.partIrradiance.reset();
  scene.illuminance.clear();
  const auto start = std::chrono::steady_clock::now();
  auto r = runInto(scene, o, embree, "lit", {"sources: the lamp's own, without the sun", "detectors: images only"});
  scene.sources = std::move(all);
  scene.partIrradiance = std::move(parts);
  scene.illuminance = std::move(receivers);
  if (!r) return r.error();
  t.litSeconds = secondsSince(start);
  masks = litMasks(r->images);
  for (size_t i = 0; i < r->images.size(); ++i) t.lit.push_back(luminanceOf(r->images[i], masks[i]));
  if (r->interrupted()) t.interruptedIn = "the lit lamp's run: " + r->interruptedIn;
  return {};
}

// One sun position: the sun alone.
Status runPoint(Scene& scene, const RunOptions& o, const EmbreeScene& embree, SunSweepPoint& p,
                const std::vector<std::vector<bool>>& masks, std::string& interruptedIn) {
  const SunSweep& sweep = *scene.sunSweep;
  std::vector<Source> all = scene.sources;
  Source sun = all[sweep.source];
  sun.sun->direction = p.sunlight;
  sun.frame = Frame::fromZ(p.sunlight);
  scene.sources = {sun};
  char edit[160];
  std::snprintf(edit, sizeof edit, "sources: '%s' alone, elevation %g°, azimuth %g°, direction [%.6f, %.6f, %.6f]",
                sun.name.c_str(), p.elevationDeg, p.azimuthDeg, p.sunlight.x, p.sunlight.y, p.sunlight.z);
  const auto start = std::chrono::steady_clock::now();
  auto r = runInto(scene, o, embree, p.folder, {edit});
  scene.sources = std::move(all);
  if (!r) return r.error();
  p.seconds = secondsSince(start);
  p.parts = r->partIrradiance;
  for (size_t i = 0; i < r->images.size(); ++i)
    p.phantom.push_back(luminanceOf(r->images[i], i < masks.size() ? masks[i] : std::vector<bool>{}));
  if (r->interrupted()) interruptedIn = "the run at " + p.folder + ": " + r->interruptedIn;
  return {};
}

}  // namespace

Vec3d sweptSunlight(const SunSweep& sweep, double elevationDeg, double azimuthDeg) {
  return -normalize(sweep.frame.toDirection({azimuthDeg, elevationDeg}));
}

Result<SunSweepTable> runSunSweep(Scene& scene, const RunOptions& o) {
  if (!scene.sunSweep) return Error{scene.path, 0, 0, "found no `sun_sweep:` block, expected one for sun-sweep"};
  if (!scene.partIrradiance && scene.images.empty())
    return Error{scene.path, 0, 0,
                 "found neither detectors.part_irradiance nor images, expected one of them for sun-sweep"};
  LAMPYRIS_ASSIGN_OR_RETURN(auto embree, EmbreeScene::build(scene));
  SunSweepTable t;
  std::vector<std::vector<bool>> masks;
  if (!scene.images.empty() && scene.sources.size() > 1) LAMPYRIS_TRY(runLit(scene, o, *embree, t, masks));
  for (double el : scene.sunSweep->elevationDeg)
    for (double az : scene.sunSweep->azimuthDeg) {
      if (!t.interruptedIn.empty()) return t;
      SunSweepPoint p;
      p.elevationDeg = el;
      p.azimuthDeg = az;
      p.sunlight = sweptSunlight(*scene.sunSweep, el, az);
      p.folder = folderOf(el, az);
      LAMPYRIS_TRY(runPoint(scene, o, *embree, p, masks, t.interruptedIn));
      if (t.interruptedIn.empty()) t.points.push_back(std::move(p));  // an interrupted point: --resume
    }
  return t;
}

std::string sunSweepPartsCsv(const SunSweepTable& t) {
  std::string csv = "elevation_deg,azimuth_deg,part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,peak_z_mm,rel_noise\n";
  char buf[256];
  for (const SunSweepPoint& p : t.points) {
    if (!p.parts) continue;
    const std::string rows = partIrradianceCsv(*p.parts);
    std::snprintf(buf, sizeof buf, "%g,%g,", p.elevationDeg, p.azimuthDeg);
    for (size_t at = rows.find('\n') + 1; at < rows.size();) {  // each row after the header
      const size_t end = rows.find('\n', at);
      csv += buf + rows.substr(at, end + 1 - at);
      at = end + 1;
    }
  }
  return csv;
}

std::string sunSweepPhantomCsv(const SunSweepTable& t) {
  std::string csv = "elevation_deg,azimuth_deg,image,phantom_cd_m2,phantom_max_cd_m2,lit_cd_m2,phantom_to_lit\n";
  char buf[256];
  for (const SunSweepPoint& p : t.points)
    for (size_t i = 0; i < p.phantom.size(); ++i) {
      const ImageLuminance& ph = p.phantom[i];
      if (i < t.lit.size() && t.lit[i].meanCdM2 > 0)
        std::snprintf(buf, sizeof buf, "%g,%g,%s,%.6g,%.6g,%.6g,%.6g\n", p.elevationDeg, p.azimuthDeg, ph.image.c_str(),
                      ph.meanCdM2, ph.maxCdM2, t.lit[i].meanCdM2, ph.meanCdM2 / t.lit[i].meanCdM2);
      else
        std::snprintf(buf, sizeof buf, "%g,%g,%s,%.6g,%.6g,,\n", p.elevationDeg, p.azimuthDeg, ph.image.c_str(),
                      ph.meanCdM2, ph.maxCdM2);
      csv += buf;
    }
  return csv;
}

namespace {

void writeLuminance(JsonWriter& j, const ImageLuminance& l) {
  j.beginObject().field("image", l.image).field("mean_cd_m2", l.meanCdM2).field("max_cd_m2", l.maxCdM2);
  j.field("pixels", l.pixels).field("noise", l.noise).endObject();
}

}  // namespace

std::string sunSweepJson(const SunSweepTable& t, const Scene& scene, double seconds) {
  JsonWriter j;
  j.beginObject().field("scene", scene.path).field("seconds", seconds);
  j.field("sun", scene.sources[scene.sunSweep->source].name);
  j.field("phantom_measure", "mean luminance over the lit lamp's lit pixels (all pixels without a lit run)");
  if (!t.interruptedIn.empty()) j.field("interrupted_in", t.interruptedIn);
  j.key("lit").beginObject().field("seconds", t.litSeconds).key("images").beginArray();
  for (const auto& l : t.lit) writeLuminance(j, l);
  j.endArray().endObject().key("points").beginArray();
  for (const SunSweepPoint& p : t.points) {
    j.beginObject().field("elevation_deg", p.elevationDeg).field("azimuth_deg", p.azimuthDeg);
    j.key("sunlight_direction").beginArray().value(p.sunlight.x).value(p.sunlight.y).value(p.sunlight.z).endArray();
    j.field("folder", p.folder).field("seconds", p.seconds);
    if (p.parts) writePartIrradianceJson(j.key("part_irradiance"), *p.parts, scene);
    j.key("phantom").beginArray();
    for (const auto& l : p.phantom) writeLuminance(j, l);
    j.endArray().endObject();
  }
  j.endArray().endObject();
  return j.str() + "\n";
}

}  // namespace lampyris::app
