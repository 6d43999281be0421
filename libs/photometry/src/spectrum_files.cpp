// Spectrum files: generic multi-column tables, Speos v1.0 spectra and LightTools dfat data.
#include "lampyris/photometry/spectrum_files.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/core/text.h"

namespace lampyris {
namespace {

using Lines = std::vector<std::string_view>;

// The field separator of a line: the first of comma, semicolon, tab present; else blanks.
char separatorOf(std::string_view line) {
  for (const char c : {',', ';', '\t'})
    if (line.find(c) != std::string_view::npos) return c;
  return ' ';
}

std::vector<std::string_view> fieldsOf(std::string_view line) {
  const char sep = separatorOf(line);
  std::vector<std::string_view> out =
      sep == ' ' ? splitAny(line, " \t", true) : splitAny(line, std::string_view(&sep, 1), false);
  for (auto& f : out) f = trim(f);
  while (!out.empty() && out.back().empty()) out.pop_back();  // a trailing separator
  return out;
}

// All fields numbers (at least two): the row's values; otherwise empty.
std::vector<double> numbersOf(std::string_view line) {
  std::vector<double> v;
  for (std::string_view f : fieldsOf(line)) {
    const auto d = parseDouble(f);
    if (!d) return {};
    v.push_back(*d);
  }
  return v.size() >= 2 ? v : std::vector<double>{};
}

bool isBlankOrComment(std::string_view line) { return line.empty() || line[0] == '#'; }

std::string shortened(std::string_view s) { return std::string(s.substr(0, 60)) + (s.size() > 60 ? "..." : ""); }

// Appends one data row to the table, checking it against the rows before it.
Status addRow(const std::string& path, int lineNo, std::string_view line, SpectrumTable& t) {
  const std::vector<double> v = numbersOf(line);
  const size_t want = t.values.size() + 1;
  if (v.empty())
    return makeError(path, lineNo,
                     "found '" + shortened(line) + "', expected " + std::to_string(want) + " numbers: wavelength and " +
                         std::to_string(want - 1) + " value" + (want > 2 ? "s" : ""));
  if (v.size() != want)
    return makeError(path, lineNo,
                     "found " + std::to_string(v.size()) + " numbers, expected " + std::to_string(want) +
                         " like the first data row");
  for (size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      return makeError(path, lineNo,
                       "found a non-finite number in field " + std::to_string(k + 1) + ", expected finite values");
  if (!t.nm.empty() && !(v[0] > t.nm.back()))
    return makeError(path, lineNo,
                     "found wavelength " + std::string(fieldsOf(line)[0]) +
                         " not above the previous one, expected increasing wavelengths");
  for (size_t k = 1; k < v.size(); ++k)
    if (v[k] < 0)
      return makeError(path, lineNo,
                       "found negative value " + std::string(fieldsOf(line)[k]) + " in column " +
                           std::to_string(k + 1) + ", expected values >= 0");
  t.nm.push_back(v[0]);
  for (size_t k = 1; k < v.size(); ++k) t.values[k - 1].push_back(v[k]);
  return {};
}

// Reads the data rows from line index `first` on; the table's column count is set by the
// first row. Stops at `maxRows` rows (Speos files state their count); returns the index
// after the last row read.
Result<size_t> readRows(const std::string& path, const Lines& lines, size_t first, size_t maxRows, SpectrumTable& t) {
  size_t i = first;
  for (; i < lines.size() && t.nm.size() < maxRows; ++i) {
    const std::string_view line = trim(lines[i]);
    if (isBlankOrComment(line)) continue;
    if (t.values.empty()) {
      const size_t n = numbersOf(line).size();
      if (n < 2)
        return makeError(path, int(i) + 1,
                         "found '" + shortened(line) + "', expected a data row: wavelength and value");
      t.values.resize(n - 1);
    }
    LAMPYRIS_TRY(addRow(path, int(i) + 1, line, t));
  }
  return i;
}

// Anything after the data must be blank or a comment.
Status expectEnd(const std::string& path, const Lines& lines, size_t from, const std::string& what) {
  for (size_t i = from; i < lines.size(); ++i)
    if (!isBlankOrComment(trim(lines[i])))
      return makeError(path, int(i) + 1,
                       "found '" + shortened(trim(lines[i])) + "' after " + what + ", expected the end of the file");
  return {};
}

// "OPTIS - Spectrum file v1.0", a name, the sample count, then the samples.
Status readSpeos(const std::string& path, const Lines& lines, size_t first, SpectrumTable& t) {
  const std::string_view magic = trim(lines[first]);
  t.format = "Speos spectrum " + std::string(magic.substr(magic.rfind(' ') + 1));
  if (!magic.ends_with("v1.0") && !magic.ends_with("v1"))
    return makeError(path, int(first) + 1, "found '" + std::string(magic) + "', expected version v1 or v1.0");
  if (first + 2 >= lines.size())
    return makeError(path, int(lines.size()), "found the end of the file, expected a name line and the sample count");
  t.name = std::string(trim(lines[first + 1]));
  const auto count = parseInt(lines[first + 2]);
  if (!count || *count < 2)
    return makeError(path, int(first) + 3,
                     "found '" + shortened(trim(lines[first + 2])) + "', expected the sample count (an integer >= 2)");
  t.header = {{"name", t.name}, {"samples", std::to_string(*count)}};
  LAMPYRIS_ASSIGN_OR_RETURN(const size_t end, readRows(path, lines, first + 3, size_t(*count), t));
  if (t.nm.size() < size_t(*count))
    return makeError(path, int(lines.size()),
                     "found the end of the file after " + std::to_string(t.nm.size()) + " samples, expected the " +
                         std::to_string(*count) + " the header states");
  if (t.values.size() != 1)
    return makeError(path, int(first) + 4, "found " + std::to_string(t.values.size() + 1) + " columns, expected 2");
  t.columns = {t.name.empty() ? "value" : t.name};
  return expectEnd(path, lines, end, "the " + std::to_string(*count) + " samples the header states");
}

// "dfat 1.0", then keyword lines (dataname:, continuous/discrete, radiometric/photometric).
Status readLightTools(const std::string& path, const Lines& lines, size_t first, SpectrumTable& t) {
  t.format = "LightTools spectral data (" + std::string(trim(lines[first])) + ")";
  size_t i = first + 1;
  for (; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    if (isBlankOrComment(line)) continue;
    if (!numbersOf(line).empty()) break;
    const std::string lower = toLower(line);
    if (lower.rfind("dataname:", 0) == 0) {
      t.name = std::string(trim(line.substr(9)));
      t.header.emplace_back("dataname", t.name);
    } else if (lower == "continuous" || lower == "discrete") {
      t.header.emplace_back("kind", lower);
    } else if (lower == "radiometric" || lower == "photometric") {
      t.header.emplace_back("quantity", lower);
    } else {
      t.header.emplace_back("line " + std::to_string(i + 1), std::string(line));
      t.warnings.push_back("line " + std::to_string(i + 1) + " '" + shortened(line) + "' is not a known dfat keyword");
    }
  }
  LAMPYRIS_TRY(readRows(path, lines, i, SIZE_MAX, t));
  t.columns = {t.name.empty() ? "value" : t.name};
  return {};
}

// Header lines, then rows. The header line just before the data names the columns when it
// has one field per column.
Status readGenericTable(const std::string& path, const Lines& lines, size_t first, SpectrumTable& t) {
  t.format = "table";
  size_t i = first;
  std::string_view names;
  for (; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    if (isBlankOrComment(line)) continue;
    if (!numbersOf(line).empty()) break;
    if (!names.empty()) t.header.emplace_back("line", std::string(names));
    names = line;
  }
  if (i == lines.size()) return makeError(path, 0, "found no rows of numbers, expected rows of wavelength and values");
  LAMPYRIS_TRY(readRows(path, lines, i, SIZE_MAX, t));
  const std::vector<std::string_view> f = fieldsOf(names);
  for (size_t k = 0; k < t.values.size(); ++k)
    t.columns.push_back(f.size() == t.values.size() + 1 ? std::string(f[k + 1]) : "column " + std::to_string(k + 2));
  if (!names.empty() && f.size() == t.values.size() + 1)
    t.header.emplace_back("wavelength column", std::string(f[0]));
  else if (!names.empty())
    t.header.emplace_back("line", std::string(names));
  return {};
}

}  // namespace

Result<SpectrumTable> readSpectrumTable(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  const Lines lines = splitLines(text);
  size_t first = 0;
  while (first < lines.size() && isBlankOrComment(trim(lines[first]))) ++first;
  if (first == lines.size()) return makeError(path, 0, "found no data, expected a spectrum table");
  SpectrumTable t;
  const std::string_view head = trim(lines[first]);
  if (head.starts_with("OPTIS - Spectrum file"))
    LAMPYRIS_TRY(readSpeos(path, lines, first, t));
  else if (toLower(head).starts_with("dfat"))
    LAMPYRIS_TRY(readLightTools(path, lines, first, t));
  else
    LAMPYRIS_TRY(readGenericTable(path, lines, first, t));
  if (t.nm.size() < 2) return makeError(path, 0, "found fewer than two samples, expected a table of wavelength, value");
  if (t.nm.back() < 10.0) {  // micrometres, as core's reader decides
    t.micrometres = true;
    for (double& l : t.nm) l *= 1000.0;
  }
  if (t.nm.back() < kCieMinNm || t.nm.front() > kCieMaxNm)
    return makeError(path, 0,
                     "found wavelengths " + std::to_string(t.nm.front()) + "-" + std::to_string(t.nm.back()) +
                         " nm, expected some inside 360-830 nm");
  return t;
}

Result<Spectrum> readSpectrum(const std::string& path, Spectrum::Outside outside) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto t, readSpectrumTable(path));
  if (t.format == "table" && t.columns.size() == 1) return readSpectrumFile(path, outside);
  return t.column(0, outside);
}

Result<Spectrum> readSpectrumColumn(const std::string& path, const std::string& column, Spectrum::Outside outside) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto t, readSpectrumTable(path));
  for (size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k] == column) return t.column(k, outside);
  const std::string want = toLower(trim(column));
  for (size_t k = 0; k < t.columns.size(); ++k)
    if (toLower(trim(t.columns[k])) == want) return t.column(k, outside);
  std::string names;
  for (const auto& c : t.columns) names += (names.empty() ? "'" : ", '") + c + "'";
  return makeError(path, 0, "found no column '" + column + "', expected one of " + names);
}

}  // namespace lampyris
