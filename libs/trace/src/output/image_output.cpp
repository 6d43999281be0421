#include "lampyris/trace/output/image_output.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/text.h"
#include "lampyris/trace/output/image_preview.h"
#include "output/xyz_exr.h"

namespace lampyris {

Status writeImageExr(const ImageResult& img, const std::string& path) {
  ExrAttributes a;
  a.floats = {{"pixelMm", float(img.pixelMm)}};
  a.strings = {{"units", "cd/m2"}, {"method", toString(img.plan.method)}};
  return writeXyzExr(path, img.width, img.height, img.X, img.Y, img.Z, a, "image");
}

Status writeImagePng(const ImageResult& img, const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto png, trueColourView(img, previewOf(img)).png());
  return writeFileAtomically(path, png);
}

Status writeLuminancePng(const ImageResult& img, const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto png, luminanceView(img, previewOf(img)).png());
  return writeFileAtomically(path, png);
}

ImageFiles imageFiles(const std::string& dir, const std::string& name) {
  const std::string base = (std::filesystem::path(dir) / ("image_" + name)).string();
  return {base + ".exr", base + ".png", base + "_luminance.png"};
}

Status writeImageFiles(const ImageResult& image, const std::string& dir) {
  const ImageFiles files = imageFiles(dir, image.name);
  LAMPYRIS_TRY(writeImageExr(image, files.exr));
  LAMPYRIS_TRY(writeImagePng(image, files.png));
  return writeLuminancePng(image, files.luminancePng);
}

namespace {

// How the camera samples were spread: per pixel and pass, over all pixels and over the lit ones.
void writeCameraSamplesJson(JsonWriter& j, const ImageResult& r) {
  const int uniform = r.plan.samplesPerPixel;
  long sum = 0, litSum = 0, lit = 0;
  int lo = INT_MAX, hi = 0;
  for (size_t i = 0; i < r.Y.size(); ++i) {
    const int n = r.samplesPerPixel.empty() ? uniform : r.samplesPerPixel[i];
    sum += n;
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    if (r.Y[i] >= r.stats.litThresholdCdM2 && r.Y[i] > 0) {
      litSum += n;
      ++lit;
    }
  }
  const auto mean = [](long s, long n) { return n > 0 ? double(s) / double(n) : 0.0; };
  j.key("camera_samples").beginObject();
  j.field("adaptive", !r.samplesPerPixel.empty()).field("pilot_per_pixel", r.pilotSamples);
  j.field("min_per_pixel", r.Y.empty() ? uniform : lo).field("max_per_pixel", r.Y.empty() ? uniform : hi);
  j.field("mean_per_pixel", mean(sum, long(r.Y.size()))).field("mean_per_lit_pixel", mean(litSum, lit));
  j.endObject();
}

}  // namespace

void writeImageJson(JsonWriter& j, const ImageResult& r) {
  j.beginObject();
  j.field("name", r.name);
  if (!r.function.empty()) j.field("function", r.function);
  j.field("method", toString(r.plan.method)).field("photon_pass", r.plan.photonPass);
  j.field("width", r.width).field("height", r.height).field("pixel_mm", r.pixelMm);
  j.field("passes", r.passes).field("photons", r.photons).field("photons_per_pass", r.photonsPerPass);
  j.field("visibility_points", r.visibilityPoints);
  j.field("resumed_from_pass", r.resumedFromPass).field("samples_per_pixel", r.plan.samplesPerPixel);
  writeCameraSamplesJson(j, r);
  j.key("integration_radius").beginObject();
  j.field("unit", "pixel footprint").field("mean_over_passes", r.radiusScaleMean).field("last_pass", r.radiusScaleLast);
  j.field("points_mean_mm", r.pointRadiusMeanMm).field("points_p95_mm", r.pointRadiusP95Mm);
  j.endObject();
  j.key("passes_per_rank").beginArray();
  for (long n : r.passesPerRank) j.value(n);
  j.endArray();
  j.field("noise", r.noise).field("seconds", r.seconds).field("stop_reason", toString(r.reason));
  j.field("noise_method", "pass_spread").field("noise_dof", r.noiseDof);
  j.field("mean_cd_m2", r.stats.meanCdM2).field("max_cd_m2", r.stats.maxCdM2);
  j.field("uniformity_min_max", r.stats.uniformityMinMax).field("uniformity_min_mean", r.stats.uniformityMinMean);
  j.field("lit_pixels", r.stats.litPixels).field("lit_threshold_cd_m2", r.stats.litThresholdCdM2);
  const ImagePreview preview = previewOf(r);
  j.key("preview").beginObject().field("white_cd_m2", preview.whiteCdM2);
  j.field("true_colour_bar_max_cd_m2", preview.trueColourBar.topCdM2);
  j.field("true_colour_bar_tick_cd_m2", preview.trueColourBar.tickCdM2);
  j.field("luminance_bar_max_cd_m2", preview.luminanceBar.topCdM2);
  j.field("luminance_bar_tick_cd_m2", preview.luminanceBar.tickCdM2);
  j.field("pixel_scale", preview.pixelScale).endObject();
  if (r.pixelMm > 0) j.field("intensity_cd", r.intensity.cd).field("intensity_sigma_cd", r.intensity.sigma);
  if (r.pathClasses) writePathClassesJson(j, *r.pathClasses);
  j.key("plan").beginArray();
  for (const auto& n : r.plan.notes) j.value(n);
  j.endArray();
  j.endObject();
}

}  // namespace lampyris
