#include "report_images.h"

#include <cstdio>

#include "lampyris/trace/image_output.h"
#include "lampyris/trace/image_preview.h"

namespace lampyris::app {

namespace {

std::string num(double v, int significant = 4) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string enlargement(const ImagePreview& p) {
  return p.pixelScale == 1 ? "shown pixel for pixel"
                           : "each image pixel shown as " + std::to_string(p.pixelScale) + " × " +
                                 std::to_string(p.pixelScale) + " screen pixels (nearest neighbour)";
}

std::string ticks(const BarScale& bar) {
  return "0 to " + num(bar.topCdM2) + " cd/m², ticks every " + num(bar.tickCdM2) + " cd/m²";
}

std::string trueColourCaption(const ImagePreview& p) {
  return "True colour: sRGB (IEC 61966-2-1, D65 white) from the image's CIE XYZ, exposed so that display white is " +
         num(p.whiteCdM2) +
         " cd/m² (chosen so that 99 % of the lit pixels show without clipping); a pixel's screen luminance is its "
         "luminance over " +
         num(p.whiteCdM2) +
         " cd/m², brighter colours keep their hue. Scale bar: the grey a white surface of each luminance shows as, " +
         ticks(p.trueColourBar) + ". " + enlargement(p) + ".";
}

std::string luminanceCaption(const ImagePreview& p) {
  return "Luminance in false colour (viridis), linear from " + ticks(p.luminanceBar) +
         " (the 99th percentile of the lit pixels' luminance rounded up to a tick); brighter pixels show the top "
         "colour. " +
         enlargement(p) + ".";
}

}  // namespace

regulation::ReportContext::Image reportImageOf(const ImageResult& img, const std::string& dir) {
  const ImagePreview p = previewOf(img);
  const ImageFiles files = imageFiles(dir, img.name);
  const ImageStats& s = img.stats;
  regulation::ReportContext::Image out;
  out.title = "image '" + img.name + "'";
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

}  // namespace lampyris::app
