#include "lampyris/trace/illuminance_output.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/text.h"

namespace lampyris {

std::string illuminanceCsv(const IlluminanceMap& m) {
  std::string out = "u_mm,v_mm,illuminance_lx,rel_noise\n";
  char buf[160];
  for (size_t i = 0; i < m.Y.size(); ++i) {
    const double noise = m.Y[i] > 0 ? m.relNoise[i] : double(INFINITY);  // no light yet: unknown, not exact
    std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.9g,%.6g\n", m.cellCentreMm[i].x, m.cellCentreMm[i].y, m.Y[i], noise);
    out += buf;
  }
  return out;
}

Status writeIlluminanceExr(const IlluminanceMap& m, const std::string& path) {
  const std::string tmp = path + ".tmp";
  try {
    Imf::Header header(m.cellsU, m.cellsV);
    for (const char* c : {"X", "Y", "Z"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    header.insert("units", Imf::StringAttribute("lx"));
    header.insert("cellWidthMm", Imf::FloatAttribute(float(m.widthMm / m.cellsU)));
    header.insert("cellHeightMm", Imf::FloatAttribute(float(m.heightMm / m.cellsV)));
    std::vector<float> X(m.X.begin(), m.X.end()), Y(m.Y.begin(), m.Y.end()), Z(m.Z.begin(), m.Z.end());
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float), ys = sizeof(float) * size_t(m.cellsU);
    fb.insert("X", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(X.data()), xs, ys));
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(Y.data()), xs, ys));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(Z.data()), xs, ys));
    {
      Imf::OutputFile file(tmp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(m.cellsV);
    }
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, std::string("cannot write the OpenEXR map: ") + e.what()};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, "cannot write the file: " + ec.message()};
  }
  return {};
}

Status writeIlluminanceFiles(const IlluminanceMap& m, const std::string& dir) {
  const std::string base = (std::filesystem::path(dir) / ("illuminance_" + m.name)).string();
  LAMPYRIS_TRY(writeFileAtomically(base + ".csv", illuminanceCsv(m)));
  LAMPYRIS_TRY(writeIlluminanceExr(m, base + ".exr"));
  return {};
}

void writeIlluminanceJson(JsonWriter& j, const IlluminanceMap& m) {
  j.beginObject();
  j.field("name", m.name).field("cells_u", m.cellsU).field("cells_v", m.cellsV);
  j.field("width_mm", m.widthMm).field("height_mm", m.heightMm);
  j.field("passes", m.passes).field("photons", m.photons).field("noise", m.noise);
  j.field("noise_measure", "rms rel. standard error of the lit cells (≥ 5% of the 99.5th percentile)");
  j.field("mean_lx", m.meanLx).field("min_lx", m.minLx).field("max_lx", m.maxLx);
  j.field("uniformity_min_mean", m.uniformity);
  j.field("flux_lm", m.fluxLm).field("flux_sigma_lm", m.fluxSigmaLm);
  j.endObject();
}

}  // namespace lampyris
