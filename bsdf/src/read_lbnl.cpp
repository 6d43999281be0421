// LBNL/WINDOW BSDF XML (WindowElement, BSDF-v1.4) with Klems angle bases. A few elements are
// read by a small tag scanner (names compared without case, as WINDOW writes them in several
// cases); everything else in the file is ignored. Only the photopic ("Visible") data are read.
// IncidentDataStructure "Columns": each text row of ScatteringData is one outgoing patch and
// each column one incident patch; "Rows" is the transpose (Radiance's bsdf_m.c reads them so).
#include <algorithm>
#include <cctype>
#include <string_view>

#include "lampyris/bsdf/measured.h"
#include "reader_util.h"

namespace lampyris {

namespace {

struct Element {
  std::string_view body;
  size_t offset;  // of the body in the text
};

class XmlScanner {
 public:
  XmlScanner(std::string file, std::string text)
      : file_(std::move(file)), text_(std::move(text)), lower_(toLower(text_)) {}

  // Elements named `name` within [from, to) of the text, not nested in each other.
  std::vector<Element> all(std::string_view name, size_t from = 0, size_t to = std::string::npos) const {
    std::vector<Element> out;
    const std::string open = "<" + toLower(name), close = "</" + toLower(name) + ">";
    to = std::min(to, lower_.size());
    size_t pos = from;
    while (true) {
      size_t s = lower_.find(open, pos);
      if (s == std::string::npos || s >= to) break;
      const char after = s + open.size() < lower_.size() ? lower_[s + open.size()] : '>';
      if (after != '>' && after != ' ' && after != '\t' && after != '\n' && after != '\r' && after != '/') {
        pos = s + 1;
        continue;
      }
      const size_t gt = lower_.find('>', s);
      if (gt == std::string::npos) break;
      if (lower_[gt - 1] == '/') {
        out.push_back({{}, gt + 1});
        pos = gt + 1;
        continue;
      }
      const size_t e = lower_.find(close, gt);
      if (e == std::string::npos || e > to) break;
      out.push_back({std::string_view(text_).substr(gt + 1, e - gt - 1), gt + 1});
      pos = e + close.size();
    }
    return out;
  }
  std::optional<Element> first(std::string_view name, size_t from = 0, size_t to = std::string::npos) const {
    auto v = all(name, from, to);
    if (v.empty()) return std::nullopt;
    return v.front();
  }
  std::string textOf(std::string_view name, size_t from = 0, size_t to = std::string::npos) const {
    const auto e = first(name, from, to);
    return e ? std::string(trim(e->body)) : std::string();
  }
  int lineAt(size_t offset) const {
    return 1 + int(std::count(text_.begin(), text_.begin() + long(std::min(offset, text_.size())), '\n'));
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_, text_, lower_;
};

// The Klems Full basis, used when a file names it without listing its blocks.
std::vector<KlemsRing> klemsFull() {
  const double bounds[] = {0, 5, 15, 25, 35, 45, 55, 65, 75, 90};
  const int counts[] = {1, 8, 16, 20, 24, 24, 24, 16, 12};
  std::vector<KlemsRing> rings;
  int first = 0;
  for (int k = 0; k < 9; ++k) {
    rings.push_back({bounds[k], bounds[k + 1], counts[k], first});
    first += counts[k];
  }
  return rings;
}

Result<std::vector<KlemsRing>> readBasis(const XmlScanner& x, const Element& basis) {
  std::vector<KlemsRing> rings;
  const size_t from = basis.offset, to = basis.offset + basis.body.size();
  int first = 0;
  for (const auto& block : x.all("AngleBasisBlock", from, to)) {
    const size_t bf = block.offset, bt = block.offset + block.body.size();
    const int line = x.lineAt(bf);
    LAMPYRIS_ASSIGN_OR_RETURN(auto lo,
                              detail::finiteNumber(x.textOf("LowerTheta", bf, bt), x.file(), line, "LowerTheta"));
    LAMPYRIS_ASSIGN_OR_RETURN(auto hi,
                              detail::finiteNumber(x.textOf("UpperTheta", bf, bt), x.file(), line, "UpperTheta"));
    const auto n = parseInt(x.textOf("nPhis", bf, bt));
    if (!n || *n < 1)
      return makeError(x.file(), line,
                       "found nPhis " + detail::quoted(x.textOf("nPhis", bf, bt)) + ", expected a count ≥ 1");
    LAMPYRIS_TRY(detail::angleInRange(hi, 0, 90, x.file(), line, "UpperTheta"));
    if (!(hi > lo) || (!rings.empty() && std::abs(lo - rings.back().thetaHiDeg) > 1e-6))
      return makeError(x.file(), line,
                       "found ThetaBounds [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], expected bounds continuing the previous block");
    rings.push_back({lo, hi, int(*n), first});
    first += int(*n);
  }
  if (rings.empty()) {
    const std::string name = toLower(x.textOf("AngleBasisName", from, to));
    if (name == "lbnl/klems full") return klemsFull();
    return makeError(x.file(), x.lineAt(from),
                     "found AngleBasis '" + x.textOf("AngleBasisName", from, to) +
                         "' without AngleBasisBlock, expected its blocks (only LBNL/Klems Full is built in)");
  }
  return rings;
}

}  // namespace

std::vector<double> klemsEnergies(const KlemsTable& t, int matrix);

namespace {

// One WavelengthDataBlock: its direction picks the matrix (reflection/transmission, front/back);
// IncidentDataStructure says whether text rows are outgoing (Columns) or incident (Rows) patches.
Status readDataBlock(const XmlScanner& x, const Element& blk, const std::string& basisName, bool columns,
                     KlemsTable& k) {
  const std::string& path = x.file();
  const size_t n = size_t(k.patches);
  const size_t bf = blk.offset, bt = blk.offset + blk.body.size();
  const int line = x.lineAt(bf);
  const std::string dir = toLower(x.textOf("WavelengthDataDirection", bf, bt));
  int m;
  if (dir == "reflection front")
    m = 0;
  else if (dir == "transmission front")
    m = 1;
  else if (dir == "reflection back")
    m = 2;
  else if (dir == "transmission back")
    m = 3;
  else
    return makeError(path, line,
                     "found WavelengthDataDirection " + detail::quoted(x.textOf("WavelengthDataDirection", bf, bt)) +
                         ", expected Reflection/Transmission Front/Back");
  for (const char* b : {"ColumnAngleBasis", "RowAngleBasis"}) {
    const std::string name = x.textOf(b, bf, bt);
    if (toLower(name) != basisName)
      return makeError(
          path, line,
          "found " + std::string(b) + " " + detail::quoted(name) + ", expected the defined basis '" + basisName + "'");
  }
  const auto data = x.first("ScatteringData", bf, bt);
  if (!data) return makeError(path, line, "found no ScatteringData, expected " + std::to_string(n * n) + " values");
  const int dataLine = x.lineAt(data->offset);
  const auto tokens = splitAny(data->body, " \t\r\n,", true);
  if (tokens.size() != n * n)
    return makeError(path, dataLine,
                     "found " + std::to_string(tokens.size()) + " values in ScatteringData, expected " +
                         std::to_string(n * n) + " (" + std::to_string(n) + " × " + std::to_string(n) +
                         " Klems patches)");
  auto& mtx = k.matrices[size_t(m)];
  mtx.assign(n * n, 0.0);
  for (size_t i = 0; i < tokens.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, detail::bsdfValue(tokens[i], path, dataLine));
    const size_t row = i / n, col = i % n;  // text row, column
    const size_t out = columns ? row : col, in = columns ? col : row;
    mtx[out * n + in] = v;
  }
  return {};
}

// Energy per incident patch and side: reflection + transmission above 1 is warned about.
void energyWarnings(const std::string& path, const KlemsTable& k, std::vector<std::string>& warnings) {
  for (int side = 0; side < 2; ++side) {
    const auto r = klemsEnergies(k, 2 * side), tr = klemsEnergies(k, 2 * side + 1);
    double worst = 0;
    int count = 0, worstPatch = 0;
    for (int in = 0; in < k.patches; ++in) {
      const double e = (r.empty() ? 0 : r[size_t(in)]) + (tr.empty() ? 0 : tr[size_t(in)]);
      if (e > 1) {
        ++count;
        if (e > worst) {
          worst = e;
          worstPatch = in;
        }
      }
    }
    if (count > 0)
      warnings.push_back(path + ": " + (side ? "back" : "front") + " side: " + std::to_string(count) +
                         " incident patch(es) return more than they receive; worst patch " +
                         std::to_string(worstPatch) + ": ∫ f cos dω = " + std::to_string(worst) + ", excess " +
                         std::to_string(worst - 1));
  }
}

}  // namespace

Result<MeasuredTable> readLbnlXml(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(std::string text, readWholeFile(path));
  const XmlScanner x(path, std::move(text));
  const auto def = x.first("DataDefinition");
  if (!def)
    return makeError(path, 0, "found no DataDefinition element, expected an LBNL BSDF XML (WindowElement) file");
  const std::string structure = x.textOf("IncidentDataStructure");
  const std::string lowStructure = toLower(structure);
  if (lowStructure.rfind("tensortree", 0) == 0)
    return makeError(
        path, x.lineAt(x.first("IncidentDataStructure")->offset),
        "found IncidentDataStructure " + structure +
            " (a tensor tree), expected Columns or Rows (Klems matrices); tensor-tree BSDFs are not supported");
  if (lowStructure != "columns" && lowStructure != "rows")
    return makeError(path, def ? x.lineAt(def->offset) : 0,
                     "found IncidentDataStructure " + detail::quoted(structure) + ", expected Columns or Rows");
  const auto basisEl = x.first("AngleBasis", def->offset, def->offset + def->body.size());
  if (!basisEl)
    return makeError(path, x.lineAt(def->offset), "found no AngleBasis in DataDefinition, expected a Klems basis");
  KlemsTable k;
  LAMPYRIS_ASSIGN_OR_RETURN(k.rings, readBasis(x, *basisEl));
  const std::string basisName =
      toLower(x.textOf("AngleBasisName", basisEl->offset, basisEl->offset + basisEl->body.size()));
  MeasuredTable t;
  t.file = path;
  t.format = "lbnl-klems";
  k.patches = k.rings.back().first + k.rings.back().phiCount;
  k.material = x.textOf("Name");
  int blocks = 0;
  for (const auto& wd : x.all("WavelengthData")) {
    const size_t wf = wd.offset, wt = wd.offset + wd.body.size();
    const std::string band = x.textOf("Wavelength", wf, wt);
    if (toLower(band) != "visible") {
      t.notes.push_back("skipped the '" + band + "' band at line " + std::to_string(x.lineAt(wf)) +
                        " (photopic 'Visible' data only)");
      continue;
    }
    for (const auto& blk : x.all("WavelengthDataBlock", wf, wt)) {
      LAMPYRIS_TRY(readDataBlock(x, blk, basisName, lowStructure == "columns", k));
      ++blocks;
    }
  }
  if (blocks == 0)
    return makeError(path, 0, "found no Visible WavelengthDataBlock, expected at least one Klems matrix");
  t.notes.push_back("LBNL Klems basis of " + std::to_string(k.patches) + " patches; material '" + k.material + "'");
  energyWarnings(path, k, t.warnings);
  t.klems = std::move(k);
  return t;
}

}  // namespace lampyris
