#include "lampyris/trace/output/illuminance_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/text.h"
#include "lampyris/trace/output/image_preview.h"
#include "output/xyz_exr.h"

namespace lampyris {

std::string illuminanceCsv(const IlluminanceMap& m) {
  std::string out = "u_mm,v_mm,illuminance_lx,rel_noise,ci95_low_lx,ci95_high_lx\n";
  char buf[224];
  for (size_t i = 0; i < m.Y.size(); ++i) {
    const double noise = m.Y[i] > 0 ? m.relNoise[i] : double(INFINITY);  // no light yet: unknown, not exact
    const Interval in = m.interval(i);
    std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.9g,%.6g,%.9g,%.9g\n", m.cellCentreMm[i].x, m.cellCentreMm[i].y, m.Y[i],
                  noise, in.low, in.high);
    out += buf;
  }
  return out;
}

Status writeIlluminanceExr(const IlluminanceMap& m, const std::string& path) {
  ExrAttributes a;
  a.strings = {{"units", "lx"}};
  a.floats = {{"cellWidthMm", float(m.widthMm / m.cellsU)}, {"cellHeightMm", float(m.heightMm / m.cellsV)}};
  return writeXyzExr(path, m.cellsU, m.cellsV, m.X, m.Y, m.Z, a, "map");
}

// The map in false colour on the images' linear scale (viridis, 0 lx to the 99th percentile of
// the lit cells), enlarged as images are, with its lx scale bar.
Status writeIlluminancePng(const IlluminanceMap& m, const std::string& path) {
  ImageResult asImage;
  asImage.name = m.name;
  asImage.width = m.cellsU;
  asImage.height = m.cellsV;
  asImage.X = m.X;
  asImage.Y = m.Y;
  asImage.Z = m.Z;
  asImage.relNoise = m.relNoise;
  asImage.stats = imageStatistics(m.Y);
  ImagePreview preview = previewOf(asImage);
  preview.unit = "lx";
  LAMPYRIS_ASSIGN_OR_RETURN(auto png, luminanceView(asImage, preview).png());
  return writeFileAtomically(path, png);
}

Status writeIlluminanceFiles(const IlluminanceMap& m, const std::string& dir) {
  const std::string base = (std::filesystem::path(dir) / ("illuminance_" + m.name)).string();
  LAMPYRIS_TRY(writeFileAtomically(base + ".csv", illuminanceCsv(m)));
  LAMPYRIS_TRY(writeIlluminanceExr(m, base + ".exr"));
  return writeIlluminancePng(m, base + ".png");
}

void writeIlluminanceJson(JsonWriter& j, const IlluminanceMap& m) {
  j.beginObject();
  j.field("name", m.name).field("method", toString(m.method)).field("cells_u", m.cellsU).field("cells_v", m.cellsV);
  j.field("width_mm", m.widthMm).field("height_mm", m.heightMm);
  j.field("passes", m.passes).field("photons", m.photons).field("noise", m.noise);
  j.field("noise_measure", "rms rel. standard error of the lit cells (≥ 5% of the 99.5th percentile)");
  j.field("mean_lx", m.meanLx).field("min_lx", m.minLx).field("max_lx", m.maxLx);
  j.field("uniformity_min_mean", m.uniformity);
  j.field("flux_lm", m.fluxLm).field("flux_sigma_lm", m.fluxSigmaLm);
  j.field("noise_method", toString(m.noiseMethod)).field("noise_dof", m.noiseDof);
  if (m.pathClasses) writePathClassesJson(j, *m.pathClasses);
  j.endObject();
}

}  // namespace lampyris
