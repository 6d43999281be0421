// IES LM-63-2019 writer.
#include <ctime>

#include "lampyris/photometry/ies.h"
#include "photometry_text.h"

namespace lampyris {

namespace {

constexpr size_t kMaxLine = 256;  // LM-63-2019 line limit

std::string todayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

// "[KEY] value", continued with [MORE] lines for embedded newlines and overlong values.
void appendKeyword(std::string& out, const std::string& key, const std::string& value) {
  std::string tag = "[" + key + "]";
  size_t start = 0;
  do {
    size_t end = value.find('\n', start);
    if (end == std::string::npos) end = value.size();
    std::string piece = value.substr(start, end - start);
    do {
      const size_t room = kMaxLine - tag.size() - 1;
      out += tag + (piece.empty() ? "" : " " + piece.substr(0, room)) + "\n";
      piece = piece.size() > room ? piece.substr(room) : "";
      tag = "[MORE]";
    } while (!piece.empty());
    start = end + 1;
  } while (start <= value.size());
}

// Numbers separated by blanks, wrapped before kMaxLine characters.
void appendNumbers(std::string& out, const double* v, size_t n) {
  std::string line;
  for (size_t i = 0; i < n; ++i) {
    const std::string s = formatShortest(v[i]);
    if (!line.empty() && line.size() + 1 + s.size() > kMaxLine) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + s;
  }
  out += line + "\n";
}

}  // namespace

std::string writeIes(const PhotometricTable& t, const IesWriteOptions& o) {
  std::string out = "IES:LM-63-2019\n";
  appendKeyword(out, "TEST", o.test);
  appendKeyword(out, "TESTLAB", o.testLab);
  appendKeyword(out, "ISSUEDATE", o.issueDate.empty() ? todayUtc() : o.issueDate);
  appendKeyword(out, "MANUFAC", o.manufacturer);
  for (const auto& [key, value] : o.extraKeywords) appendKeyword(out, key, value);
  out += "TILT=NONE\n";
  const size_t nv = t.verticalDeg.size(), nh = t.horizontalDeg.size();
  // One lamp; lumens −1 for absolute photometry; multiplier 1; metres; a point opening.
  out += "1 " + (t.statedLumens < 0 ? std::string("-1") : formatShortest(t.statedLumens)) + " 1 " + std::to_string(nv) +
         " " + std::to_string(nh) + " " + std::to_string(int(t.type)) + " 2 0 0 0\n";
  out += "1 1 0\n";  // ballast factor 1, file generation type 1 (undefined), input watts 0
  appendNumbers(out, t.verticalDeg.data(), nv);
  appendNumbers(out, t.horizontalDeg.data(), nh);
  for (size_t ih = 0; ih < nh; ++ih) appendNumbers(out, t.candela.data() + t.index(ih, 0), nv);
  return out;
}

PhotometricTable tableFromGrid(const IntensityGrid& g) {
  PhotometricTable t;
  t.type = g.convention == AngleConvention::VerticalPolar ? PhotometricType::A : PhotometricType::B;
  t.format = "LM-63-2019";
  t.statedLumens = -1;
  const int nh = g.h.count(), nv = g.v.count();
  for (int iv = 0; iv < nv; ++iv) t.verticalDeg.push_back(g.v.at(iv));
  for (int ih = 0; ih < nh; ++ih) t.horizontalDeg.push_back(g.h.at(ih));
  t.candela.resize(size_t(nh) * size_t(nv));
  for (int ih = 0; ih < nh; ++ih)
    for (int iv = 0; iv < nv; ++iv) t.candela[t.index(size_t(ih), size_t(iv))] = g.Y[g.index(ih, iv)];
  return t;
}

std::string writeIesLm63_2019(const IntensityGrid& grid, const std::string& testLabel, const std::string& issueDate) {
  const PhotometricTable t = tableFromGrid(grid);
  IesWriteOptions o;
  o.test = testLabel;
  o.testLab = "Lampyris simulation (not a laboratory measurement)";
  o.issueDate = issueDate;
  o.manufacturer = "Lampyris simulated lamp";
  const bool vertical = grid.convention == AngleConvention::VerticalPolar;
  o.extraKeywords = {
      {"FILEGENINFO",
       "Far-field luminous intensity computed by the Lampyris Monte Carlo tracer; absolute photometry "
       "(lumens -1), candela at the grid points, each the mean over a bin of +/- step/2."},
      {"_LAMPYRIS_CONVENTION",
       vertical ? "vertical_polar: V = asin(u), H = atan2(r, a) for a direction (r, u, a) along right, up, axis; "
                  "identical to LM-63 photometric type A"
                : "horizontal_polar: H = asin(r), V = atan2(u, a) for a direction (r, u, a) along right, up, axis; "
                  "identical to LM-63 photometric type B (written as type B, not resampled to type A)"},
      {"_LAMPYRIS_GRID", "H " + grid.h.toString() + ", V " + grid.v.toString() +
                             "; intensity outside the grid is not computed (0 in this file)"},
  };
  return writeIes(t, o);
}

}  // namespace lampyris
