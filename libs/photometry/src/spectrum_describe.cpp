// describeSpectrumFile: a summary of a spectrum file for `lampyris info`.
#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/spectrum_files.h"
#include "ray_json.h"
#include "ray_reader.h"

namespace lampyris {
namespace {

using rayfile::num;

struct ColumnStats {
  double peakNm = 0, peakValue = 0;
  double x = 0, y = 0;
  double efficacy = 0;  // 683 · Σ S V / Σ S at 1 nm: lm/W if the column is an emission spectrum
};

ColumnStats statistics(const SpectrumTable& t, size_t k) {
  ColumnStats s;
  const auto& v = t.values[k];
  const size_t peak = size_t(std::max_element(v.begin(), v.end()) - v.begin());
  s.peakNm = t.nm[peak];
  s.peakValue = v[peak];
  const Spectrum sp = t.column(k, Spectrum::Outside::Zero);
  const XYZ c = spectrumToXYZ(sp);
  s.x = c.x();
  s.y = c.y();
  double sum = 0;
  for (double nm = std::ceil(sp.minNm()); nm <= sp.maxNm(); nm += 1) sum += sp(nm);
  s.efficacy = sum > 0 ? kLumensPerWatt * c.Y / sum : 0;
  return s;
}

// "1 nm" when uniform (to 1e-6 nm), else the smallest and largest step.
std::string stepSummary(const std::vector<double>& nm) {
  double lo = INFINITY, hi = 0;
  for (size_t i = 1; i < nm.size(); ++i) {
    lo = std::min(lo, nm[i] - nm[i - 1]);
    hi = std::max(hi, nm[i] - nm[i - 1]);
  }
  return hi - lo < 1e-6 ? num(lo) + " nm" : "non-uniform, " + num(lo) + "-" + num(hi) + " nm";
}

std::string describeText(const std::string& path, const SpectrumTable& t) {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"file", path},
      {"format", t.format},
      {"samples", std::to_string(t.nm.size())},
      {"wavelengths",
       num(t.nm.front()) + "-" + num(t.nm.back()) + " nm" + (t.micrometres ? " (converted from um)" : "")},
      {"step", stepSummary(t.nm)},
      {"columns", std::to_string(t.columns.size())}};
  if (!t.name.empty()) rows.emplace_back("name", t.name);
  for (size_t k = 0; k < t.columns.size(); ++k) {
    const ColumnStats s = statistics(t, k);
    rows.emplace_back("column '" + t.columns[k] + "'", "peak " + num(s.peakValue) + " at " + num(s.peakNm) + " nm, x " +
                                                           num(s.x) + " y " + num(s.y) + ", efficacy " +
                                                           num(s.efficacy) + " lm/W (if an emission spectrum)");
  }
  for (const auto& [k, v] : t.header) rows.emplace_back("header: " + k, v);
  for (const auto& w : t.warnings) rows.emplace_back("warning", w);
  return rayfile::alignedTable(rows);
}

std::string describeJson(const std::string& path, const SpectrumTable& t) {
  using rayfile::jsonNumber;
  std::string o = "{\n";
  auto field = [&o](const std::string& k, const std::string& v) { o += "  " + jsonEscape(k) + ": " + v + ",\n"; };
  field("file", jsonEscape(path));
  field("kind", jsonEscape("spectrum"));
  field("format", jsonEscape(t.format));
  field("name", jsonEscape(t.name));
  field("samples", std::to_string(t.nm.size()));
  field("range_nm", "[" + jsonNumber(t.nm.front()) + ", " + jsonNumber(t.nm.back()) + "]");
  field("micrometres", t.micrometres ? "true" : "false");
  std::string cols = "[";
  for (size_t k = 0; k < t.columns.size(); ++k) {
    const ColumnStats s = statistics(t, k);
    cols += std::string(k ? ", " : "") + "{\"name\": " + jsonEscape(t.columns[k]) +
            ", \"peak_nm\": " + jsonNumber(s.peakNm) + ", \"peak_value\": " + jsonNumber(s.peakValue) +
            ", \"x\": " + jsonNumber(s.x) + ", \"y\": " + jsonNumber(s.y) +
            ", \"efficacy_lm_per_W\": " + jsonNumber(s.efficacy) + "}";
  }
  field("columns", cols + "]");
  std::string warnings = "[";
  for (size_t i = 0; i < t.warnings.size(); ++i) warnings += (i ? ", " : "") + jsonEscape(t.warnings[i]);
  o += "  \"warnings\": " + warnings + "]\n}\n";
  return o;
}

}  // namespace

Result<std::string> describeSpectrumFile(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto t, readSpectrumTable(path));
  return json ? describeJson(path, t) : describeText(path, t);
}

}  // namespace lampyris
