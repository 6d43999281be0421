// IES LM-63 reader: header (version line, keywords, TILT) then the numeric stream.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "lampyris/core/text.h"
#include "lampyris/photometry/ies.h"
#include "photometry_text.h"

namespace lampyris {

namespace {

struct Version {
  std::string format;       // "LM-63-2002", ...
  size_t maxLine = 256;     // characters per line the version allows
  bool lampFactor = false;  // the 12th number is the ballast-lamp photometric factor
  std::string warning;      // set for a non-standard version line
};

// The first line names the version; files of the 1986 layout have none.
bool versionFromLine(std::string_view line, Version& v) {
  const std::string s = toLower(trim(line));
  if (s.rfind("iesna", 0) != 0 && s.rfind("ies:", 0) != 0) {
    v = {"LM-63-1986", 132, true, ""};
    return false;
  }
  if (s == "iesna:lm-63-1995")
    v = {"LM-63-1995", 132, false, ""};
  else if (s == "iesna:lm-63-2002")
    v = {"LM-63-2002", 256, false, ""};
  else if (s == "ies:lm-63-2019")
    v = {"LM-63-2019", 256, false, ""};
  else if (s == "iesna91")
    v = {"LM-63-1991", 132, true, ""};
  else if (s.find("2019") != std::string::npos || s.find("-19") != std::string::npos)
    v = {"LM-63-2019", 256, false, ""};
  else if (s.find("2002") != std::string::npos || s.find("-02") != std::string::npos)
    v = {"LM-63-2002", 256, false, ""};
  else if (s.find("95") != std::string::npos)
    v = {"LM-63-1995", 132, false, ""};
  else if (s.find("91") != std::string::npos)
    v = {"LM-63-1991", 132, true, ""};
  else
    v = {"LM-63-2002", 256, false, ""};
  if (v.warning.empty() && s != "iesna:lm-63-1995" && s != "iesna:lm-63-2002" && s != "ies:lm-63-2019" &&
      s != "iesna91")
    v.warning = "non-standard version line '" + std::string(trim(line)) + "', read as " + v.format;
  return true;
}

struct Header {
  Version version;
  std::vector<std::pair<std::string, std::string>> keywords;
  size_t tiltLine = 0;  // 0-based index of the TILT= line
};

// Keyword lines "[KEY] value"; [MORE] continues the previous keyword.
void addHeaderLine(std::string_view raw, int lineNo, bool versioned, Header& h, std::vector<std::string>& warnings) {
  const std::string_view line = trim(raw);
  if (line.empty()) return;
  if (line.front() == '[') {
    const size_t close = line.find(']');
    if (close != std::string_view::npos) {
      const std::string key(line.substr(1, close - 1));
      const std::string value(trim(line.substr(close + 1)));
      if (key == "MORE" && !h.keywords.empty())
        h.keywords.back().second += "\n" + value;
      else
        h.keywords.emplace_back(key, value);
      return;
    }
  }
  if (versioned) warnings.push_back("line " + std::to_string(lineNo) + ": text outside a [KEYWORD], kept as a comment");
  h.keywords.emplace_back("", std::string(line));
}

Result<Header> readHeader(const std::vector<std::string_view>& lines, const std::string& name,
                          std::vector<std::string>& warnings) {
  Header h;
  if (lines.empty() || std::all_of(lines.begin(), lines.end(), [](auto l) { return trim(l).empty(); }))
    return makeError(name, 1, "found an empty file, expected an IES LM-63 header");
  const bool versioned = versionFromLine(lines[0], h.version);
  if (!h.version.warning.empty()) warnings.push_back(h.version.warning);
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].size() > h.version.maxLine) {
      warnings.push_back("line " + std::to_string(i + 1) + " is " + std::to_string(lines[i].size()) +
                         " characters long, " + h.version.format + " allows " + std::to_string(h.version.maxLine));
      break;
    }
  for (size_t i = versioned ? 1 : 0; i < lines.size(); ++i) {
    const std::string_view t = trim(lines[i]);
    if (toLower(t.substr(0, 5)) == "tilt=") {
      h.tiltLine = i;
      return h;
    }
    addHeaderLine(lines[i], int(i + 1), versioned, h, warnings);
  }
  return makeError(name, int(lines.size()), "found end of file, expected a TILT= line after the header");
}

Status checkTilt(std::string_view line, int lineNo, const std::string& name) {
  const std::string value(trim(trim(line).substr(5)));
  if (toLower(value) == "none") return {};
  if (toLower(value) == "include")
    return makeError(name, lineNo, "found TILT=INCLUDE, expected TILT=NONE (lamp-tilt tables are not supported yet)");
  return makeError(name, lineNo,
                   "found TILT=" + value + ", expected TILT=NONE (separate tilt files are not supported)");
}

// The numbers after TILT=NONE, in order, with the field names used in messages.
struct Fields {
  long lamps = 0;
  double lumensPerLamp = 0, multiplier = 1;
  long nv = 0, nh = 0, type = 0, units = 0;
  double width = 0, length = 0, height = 0;
  double ballast = 1, futureUse = 1, watts = 0;
};

Result<Fields> readFields(TokenStream& in) {
  Fields f;
  LAMPYRIS_TRY(in.integer("the number of lamps", 1, 1000000, f.lamps));
  LAMPYRIS_TRY(in.number("the lumens per lamp", f.lumensPerLamp));
  if (f.lumensPerLamp == 0 || !std::isfinite(f.lumensPerLamp))
    return in.errorAtLast("the lumens per lamp: a positive value, or -1 for absolute photometry");
  LAMPYRIS_TRY(in.number("the candela multiplier", f.multiplier));
  if (!(f.multiplier > 0 && std::isfinite(f.multiplier))) return in.errorAtLast("a positive candela multiplier");
  LAMPYRIS_TRY(in.integer("the number of vertical angles", 2, 100000, f.nv));
  LAMPYRIS_TRY(in.integer("the number of horizontal angles", 1, 100000, f.nh));
  if (f.nv * f.nh > 20000000) return in.errorAtLast("at most 20 million candela values");
  LAMPYRIS_TRY(in.integer("the photometric type (1 = C, 2 = B, 3 = A)", 1, 3, f.type));
  LAMPYRIS_TRY(in.integer("the units type (1 = feet, 2 = metres)", 1, 2, f.units));
  LAMPYRIS_TRY(in.number("the luminous opening width", f.width));
  LAMPYRIS_TRY(in.number("the luminous opening length", f.length));
  LAMPYRIS_TRY(in.number("the luminous opening height", f.height));
  LAMPYRIS_TRY(in.number("the ballast factor", f.ballast));
  if (!(f.ballast > 0 && std::isfinite(f.ballast))) return in.errorAtLast("a positive ballast factor");
  LAMPYRIS_TRY(in.number("the ballast-lamp photometric factor (future use)", f.futureUse));
  if (!(f.futureUse > 0 && std::isfinite(f.futureUse)))
    return in.errorAtLast("a positive ballast-lamp factor (normally 1)");
  LAMPYRIS_TRY(in.number("the input watts", f.watts));
  return f;
}

Status readAngles(TokenStream& in, long n, const char* what, std::vector<double>& out) {
  out.resize(size_t(n));
  for (long i = 0; i < n; ++i) {
    const std::string label = std::string(what) + " angle " + std::to_string(i + 1) + " of " + std::to_string(n);
    LAMPYRIS_TRY(in.number(label.c_str(), out[size_t(i)]));
    if (i > 0 && !(out[size_t(i)] > out[size_t(i) - 1])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "a %s angle above %g (angles must increase)", what, out[size_t(i) - 1]);
      return in.errorAtLast(buf);
    }
  }
  return {};
}

std::string describeOpening(const Fields& f) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%g x %g x %g %s (width x length x height)%s", f.width, f.length, f.height,
                f.units == 1 ? "ft" : "m",
                (f.width < 0 || f.length < 0 || f.height < 0) ? "; negative = round/shaped (LM-63-2019 codes)" : "");
  return buf;
}

}  // namespace

Result<PhotometricTable> parseIes(const std::string& rawText, const std::string& name) {
  PhotometricTable t;
  std::string text = cleanText(rawText, t.warnings);
  const std::vector<std::string_view> lines = splitLines(text);
  LAMPYRIS_ASSIGN_OR_RETURN(auto header, readHeader(lines, name, t.warnings));
  t.format = header.version.format;
  t.keywords = header.keywords;
  LAMPYRIS_TRY(checkTilt(lines[header.tiltLine], int(header.tiltLine + 1), name));

  TokenStream in(lines, header.tiltLine + 1, name);
  LAMPYRIS_ASSIGN_OR_RETURN(const Fields f, readFields(in));
  const int countsLine = in.lastLine();
  t.type = PhotometricType(f.type);
  LAMPYRIS_TRY(readAngles(in, f.nv, "vertical", t.verticalDeg));
  LAMPYRIS_TRY(readAngles(in, f.nh, "horizontal", t.horizontalDeg));
  const int anglesLine = in.lastLine();

  double factor = f.multiplier * f.ballast;
  if (header.version.lampFactor)
    factor *= f.futureUse;
  else if (f.futureUse != 1)
    t.warnings.push_back("the 'future use' factor is " + std::to_string(f.futureUse) + ", not 1; ignored");
  t.candela.resize(size_t(f.nv * f.nh));
  double quantum = 0;
  for (long ih = 0; ih < f.nh; ++ih)
    for (long iv = 0; iv < f.nv; ++iv) {
      const std::string label = "candela value " + std::to_string(ih * f.nv + iv + 1) + " of " +
                                std::to_string(f.nv * f.nh) + " (horizontal angle " +
                                formatShortest(t.horizontalDeg[size_t(ih)]) + ")";
      double cd = 0;
      LAMPYRIS_TRY(in.number(label.c_str(), cd));
      if (!(cd >= 0 && std::isfinite(cd))) return in.errorAtLast("a candela value >= 0");
      if (cd != 0) quantum = std::max(quantum, decimalQuantum(in.lastToken()));
      t.candela[size_t(ih * f.nv + iv)] = cd * factor;
    }
  t.candelaQuantum = quantum * factor;
  LAMPYRIS_TRY(in.expectEnd(t.warnings, "the last of the " + std::to_string(f.nv * f.nh) +
                                            " candela values that line " + std::to_string(countsLine) +
                                            "'s counts call for"));

  t.statedLumens = f.lumensPerLamp < 0 ? -1 : double(f.lamps) * f.lumensPerLamp;
  if (f.lumensPerLamp < 0 && f.lumensPerLamp != -1)
    t.warnings.push_back("lumens per lamp " + formatShortest(f.lumensPerLamp) + " read as -1 (absolute photometry)");
  t.keywords.emplace_back("_LUMINOUS_OPENING", describeOpening(f));
  t.keywords.emplace_back("_INPUT_WATTS", formatShortest(f.watts));
  t.keywords.emplace_back("_LAMPS", std::to_string(f.lamps));
  if (f.multiplier != 1) t.keywords.emplace_back("_CANDELA_MULTIPLIER", formatShortest(f.multiplier));
  if (f.ballast != 1) t.keywords.emplace_back("_BALLAST_FACTOR", formatShortest(f.ballast));
  if (const std::string shape = checkTableShape(t); !shape.empty()) return makeError(name, anglesLine, shape);
  return t;
}

Result<PhotometricTable> readIes(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return parseIes(text, path);
}

}  // namespace lampyris
