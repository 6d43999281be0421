#include "lampyris/run/report_images.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>

#include "lampyris/trace/output/image_output.h"
#include "lampyris/trace/output/image_preview.h"

namespace lampyris::app {

namespace {

// `significant` digits, without an exponent up to 10^15 (212500, not 2.125e+05).
std::string num(double v, int significant = 4) {
  char buf[64];
  if (std::isfinite(v) && std::abs(v) >= std::pow(10.0, significant) && std::abs(v) < 1e15) {
    const double unit = std::pow(10.0, std::floor(std::log10(std::abs(v))) + 1 - significant);
    std::snprintf(buf, sizeof buf, "%.0f", std::round(v / unit) * unit);
  } else {
    std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  }
  return buf;
}

std::string enlargement(const ImagePreview& p) {
  return p.pixelScale == 1 ? "Shown pixel for pixel"
                           : "Each image pixel shown as " + std::to_string(p.pixelScale) + " × " +
                                 std::to_string(p.pixelScale) + " screen pixels (nearest neighbour)";
}

std::string ticks(const BarScale& bar) { return "ticks every " + num(bar.tickCdM2) + " cd/m²"; }

std::string trueColourCaption(const ImagePreview& p) {
  const std::string white = num(p.whiteCdM2) + " cd/m²";
  return "True colour: sRGB (IEC 61966-2-1, D65 white) from the image's CIE XYZ, exposed so that display white is " +
         white +
         " (chosen so that 99 % of the lit pixels show without clipping): a pixel shows with relative screen "
         "luminance Y / " +
         white +
         "; colours too bright for the screen are dimmed whole, keeping their hue. Scale bar: the grey a white "
         "surface of each luminance shows as, from 0 to " +
         num(p.trueColourBar.topCdM2) + " cd/m², " + ticks(p.trueColourBar) + ". " + enlargement(p) + ".";
}

std::string luminanceCaption(const ImagePreview& p) {
  return "Luminance in false colour (viridis), linear from 0 to " + num(p.luminanceBar.topCdM2) +
         " cd/m² (the 99th percentile of the lit pixels' luminance rounded up to a tick), " + ticks(p.luminanceBar) +
         "; brighter pixels show the top colour. " + enlargement(p) + ".";
}

// The section of an image whose PNGs are `files`, drawn at preview `p`.
regulation::ReportContext::Image reportImage(const ImageResult& img, const ImagePreview& p, const ImageFiles& files) {
  const ImageStats& s = img.stats;
  regulation::ReportContext::Image out;
  out.title = "image '" + img.name + "'" + (img.function.empty() ? "" : " (function " + img.function + ")");
  out.function = img.function;
  out.views = {{trueColourCaption(p), files.png}, {luminanceCaption(p), files.luminancePng}};
  out.figures = {
      {"size", std::to_string(img.width) + " × " + std::to_string(img.height) + " pixels" +
                   (img.pixelMm > 0 ? ", " + num(img.pixelMm) + " mm each (orthographic)" : " (perspective)")},
      {"mean luminance, lit pixels", num(s.meanCdM2) + " cd/m²"},
      {"maximum luminance", num(s.maxCdM2) + " cd/m²"},
      {"uniformity min/max, lit pixels", num(s.uniformityMinMax, 3)},
      {"uniformity min/mean, lit pixels", num(s.uniformityMinMean, 3)},
      {"lit pixels",
       std::to_string(s.litPixels) + " (Y ≥ " + num(s.litThresholdCdM2) + " cd/m², 5 % of the 99.5th percentile)"},
      {"noise, rms relative standard error over lit pixels", num(100 * img.noise, 3) + " %"},
      {"passes, photons", std::to_string(img.passes) + ", " + std::to_string(img.photons)},
      {"stopped by", toString(img.reason) + " after " + num(img.seconds, 3) + " s"}};
  if (img.pixelMm > 0)
    out.figures.push_back({"intensity from the image",
                           num(img.intensity.cd) + " ± " + num(img.intensity.sigma, 2) + " cd (1 standard error)"});
  return out;
}

double numberOr(const YAML::Node& n, double missing) {
  return n && n.IsScalar() ? n.as<double>() : missing;  // null (not finite when written): missing
}

// An images[] entry of run.json (image_output.h, writeImageJson) as the figures the report shows.
std::optional<std::pair<ImageResult, ImagePreview>> imageOfRunJson(const YAML::Node& e) {
  const YAML::Node preview = e["preview"];
  if (!e["name"] || !preview || !preview.IsMap()) return std::nullopt;  // older run.json: no stated exposure
  ImageResult img;
  img.name = e["name"].as<std::string>();
  img.width = e["width"].as<int>();
  img.height = e["height"].as<int>();
  img.pixelMm = numberOr(e["pixel_mm"], 0);
  img.passes = e["passes"].as<long>();
  img.photons = e["photons"].as<long>();
  img.noise = numberOr(e["noise"], INFINITY);
  img.seconds = numberOr(e["seconds"], NAN);
  const std::string reason = e["stop_reason"].as<std::string>("");
  for (StopReason r : {StopReason::NoiseTarget, StopReason::VerdictsDecided, StopReason::TimeLimit,
                       StopReason::PassLimit, StopReason::Interrupted})
    if (toString(r) == reason) img.reason = r;
  img.stats.meanCdM2 = numberOr(e["mean_cd_m2"], NAN);
  img.stats.maxCdM2 = numberOr(e["max_cd_m2"], NAN);
  img.stats.uniformityMinMax = numberOr(e["uniformity_min_max"], NAN);
  img.stats.uniformityMinMean = numberOr(e["uniformity_min_mean"], NAN);
  img.stats.litPixels = e["lit_pixels"].as<long>(0);
  img.stats.litThresholdCdM2 = numberOr(e["lit_threshold_cd_m2"], NAN);
  img.intensity.cd = numberOr(e["intensity_cd"], NAN);
  img.intensity.sigma = numberOr(e["intensity_sigma_cd"], NAN);
  ImagePreview p;
  p.whiteCdM2 = numberOr(preview["white_cd_m2"], NAN);
  p.trueColourBar = {numberOr(preview["true_colour_bar_max_cd_m2"], NAN),
                     numberOr(preview["true_colour_bar_tick_cd_m2"], NAN)};
  p.luminanceBar = {numberOr(preview["luminance_bar_max_cd_m2"], NAN),
                    numberOr(preview["luminance_bar_tick_cd_m2"], NAN)};
  p.pixelScale = preview["pixel_scale"].as<int>(1);
  return std::pair{img, p};
}

}  // namespace

regulation::ReportContext::Image reportImageOf(const ImageResult& img, const std::string& dir) {
  return reportImage(img, previewOf(img), imageFiles(dir, img.name));
}

std::vector<regulation::ReportContext::Image> reportImagesOfResults(const std::string& dir) {
  std::vector<regulation::ReportContext::Image> out;
  try {
    for (const YAML::Node& e : YAML::LoadFile(dir + "/run.json")["images"]) {
      const auto image = imageOfRunJson(e);
      if (!image) continue;
      const ImageFiles files = imageFiles(dir, image->first.name);
      if (std::filesystem::exists(files.png) && std::filesystem::exists(files.luminancePng))
        out.push_back(reportImage(image->first, image->second, files));
    }
  } catch (const YAML::Exception&) {
    return {};  // no readable run.json: a report without images, as for a measured file
  }
  return out;
}

}  // namespace lampyris::app
