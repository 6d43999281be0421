#include "lampyris/photometry/describe.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/ies.h"
#include "photometry_text.h"

namespace lampyris {

namespace {

std::string num(double v) { return formatShortest(v); }

std::string typeMeaning(PhotometricType t) {
  switch (t) {
    case PhotometricType::C:
      return "C (C-gamma: vertical = gamma from the nadir, horizontal = C half-plane)";
    case PhotometricType::B:
      return "B (horizontal polar axis: H = asin(x), V = atan2(y, z); Lampyris horizontal_polar)";
    case PhotometricType::A:
      return "A (vertical polar axis: V = asin(y), H = atan2(x, z); Lampyris vertical_polar)";
  }
  return "?";
}

struct Peak {
  double cd = 0, h = 0, v = 0;
};
Peak peakOf(const PhotometricTable& t) {
  Peak p;
  for (size_t ih = 0; ih < t.horizontalDeg.size(); ++ih)
    for (size_t iv = 0; iv < t.verticalDeg.size(); ++iv)
      if (t.candela[t.index(ih, iv)] > p.cd) p = {t.candela[t.index(ih, iv)], t.horizontalDeg[ih], t.verticalDeg[iv]};
  return p;
}

std::string axisText(const std::vector<double>& a) {
  return std::to_string(a.size()) + ", " + num(a.front()) + " to " + num(a.back()) + " deg";
}

std::string describeJson(const PhotometricTable& t, const std::string& path) {
  const Peak p = peakOf(t);
  auto axis = [](const std::vector<double>& a) {
    return "{\"count\": " + std::to_string(a.size()) + ", \"first\": " + num(a.front()) +
           ", \"last\": " + num(a.back()) + "}";
  };
  std::string out = "{\n";
  out += "  \"file\": " + jsonEscape(path) + ",\n";
  out += "  \"format\": " + jsonEscape(t.format) + ",\n";
  out += "  \"photometric_type\": " + jsonEscape(toString(t.type)) + ",\n";
  out += "  \"vertical_deg\": " + axis(t.verticalDeg) + ",\n";
  out += "  \"horizontal_deg\": " + axis(t.horizontalDeg) + ",\n";
  out += "  \"symmetry\": " + jsonEscape(toString(t.symmetry())) + ",\n";
  out += "  \"max_cd\": " + num(p.cd) + ",\n";
  out += "  \"max_at\": {\"h_deg\": " + num(p.h) + ", \"v_deg\": " + num(p.v) + "},\n";
  out += "  \"stated_lm\": " + (t.statedLumens < 0 ? std::string("null") : num(t.statedLumens)) + ",\n";
  out +=
      "  \"light_output_ratio\": " + (t.lightOutputRatio < 0 ? std::string("null") : num(t.lightOutputRatio)) + ",\n";
  out += "  \"expected_lm\": " + (t.expectedLumens() < 0 ? std::string("null") : num(t.expectedLumens())) + ",\n";
  out += "  \"integrated_lm\": " + num(t.integratedLumens()) + ",\n";
  out += "  \"keywords\": {";
  for (size_t i = 0; i < t.keywords.size(); ++i)
    out += std::string(i ? ", " : "") +
           jsonEscape(t.keywords[i].first.empty() ? "_COMMENT" + std::to_string(i) : t.keywords[i].first) + ": " +
           jsonEscape(t.keywords[i].second);
  out += "},\n  \"warnings\": [";
  for (size_t i = 0; i < t.warnings.size(); ++i) out += std::string(i ? ", " : "") + jsonEscape(t.warnings[i]);
  return out + "]\n}\n";
}

std::string describeText(const PhotometricTable& t, const std::string& path) {
  const Peak p = peakOf(t);
  char buf[256];
  std::string out;
  auto row = [&](const std::string& k, const std::string& v) {
    std::snprintf(buf, sizeof buf, "%-20s ", (k + ":").c_str());
    out += buf + v + "\n";
  };
  row("file", path);
  row("format", t.format);
  row("photometric type", typeMeaning(t.type));
  row("vertical angles", axisText(t.verticalDeg));
  row("horizontal angles", axisText(t.horizontalDeg));
  row("symmetry", toString(t.symmetry()));
  std::snprintf(buf, sizeof buf, "%.6g cd at H %s, V %s deg", p.cd, num(p.h).c_str(), num(p.v).c_str());
  row("peak", buf);
  row("stated flux", t.statedLumens < 0 ? "absolute photometry (lumens -1)" : num(t.statedLumens) + " lm (lamps)");
  row("light output ratio", t.lightOutputRatio < 0 ? "not stated" : num(t.lightOutputRatio));
  const double integral = t.integratedLumens();
  std::snprintf(buf, sizeof buf, "%.6g lm (exact integral of the bilinear table)", integral);
  row("integrated flux", buf);
  if (t.expectedLumens() > 0) {
    std::snprintf(buf, sizeof buf, "%.4f", integral / t.expectedLumens());
    row("integrated/expected", buf);
  }
  for (const auto& [k, v] : t.keywords) {
    std::string value = v;
    std::replace(value.begin(), value.end(), '\n', ' ');
    row(k.empty() ? "comment" : "[" + k + "]", value);
  }
  for (const auto& w : t.warnings) row("warning", w);
  return out;
}

}  // namespace

std::string describeTable(const PhotometricTable& t, const std::string& path, bool json) {
  return json ? describeJson(t, path) : describeText(t, path);
}

Result<std::string> describePhotometricFile(const std::string& path, bool json) {
  const std::string ext = toLower(std::filesystem::path(path).extension().string());
  LAMPYRIS_ASSIGN_OR_RETURN(const PhotometricTable t,
                            ext == ".ldt"   ? readEulumdat(path)
                            : ext == ".ies" ? readIes(path)
                                            : Result<PhotometricTable>(Error{
                                                  path, 0, 0, "found extension '" + ext + "', expected .ies or .ldt"}));
  return describeTable(t, path, json);
}

}  // namespace lampyris
