// Zemax/OpticStudio tabular BSDF (the BSDF Data Interchange format). The scatter directions
// are on a grid centred on the specular ray: ScatterRadial is the angle from it, ScatterAzimuth
// the angle about it, 0 pointing from the specular ray toward the surface normal (as Ansys'
// Zemax-to-Speos converter reads it; the data agree: at 75° incidence the 180° azimuth runs
// below the horizon past 15°). Blocks follow DataBegin, one per sample rotation and incidence:
// "TIS t", then one line per azimuth holding one value per radial angle; DataEnd closes.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "lampyris/bsdf/measured.h"
#include "reader_util.h"

namespace lampyris {

namespace {

struct ZemaxHeader {
  std::string symmetry, spectral, scatterType;
  std::vector<double> rotations, incidences, azimuths, radials;
  int rotationsLine = 0, incidencesLine = 0, azimuthsLine = 0, radialsLine = 0;
};

class ZemaxReader {
 public:
  ZemaxReader(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {
    lines_ = splitLines(text_);
  }

  Result<MeasuredTable> read() {
    ZemaxHeader h;
    LAMPYRIS_TRY(readHeader(&h));
    LAMPYRIS_TRY(checkHeader(h));
    MeasuredTable t;
    t.file = file_;
    t.format = "zemax";
    t.notes.push_back("Zemax tabular " + h.scatterType + ", " + h.symmetry + ", " + h.spectral +
                      "; grid centred on the specular ray, values normalised to each block's TIS");
    for (size_t k = 0; k < h.incidences.size(); ++k) {
      LAMPYRIS_ASSIGN_OR_RETURN(auto block, readBlock(h, h.incidences[k]));
      detail::appendBlockPoints(block, &t.points);
      t.blocks.push_back(std::move(block));
    }
    const int end = nextContentLine();
    if (end < 0) return makeError(file_, int(lines_.size()), "found end of file, expected DataEnd");
    if (toLower(trim(lines_[size_t(end)])) != "dataend")
      return makeError(file_, end + 1,
                       "found " + detail::quoted(trim(lines_[size_t(end)])) + ", expected DataEnd after " +
                           std::to_string(h.incidences.size()) + " blocks of " + std::to_string(h.azimuths.size()) +
                           " rows");
    return t;
  }

 private:
  // Index of the next line that is neither blank nor a comment, or −1 at the end.
  int nextContentLine() {
    while (pos_ < lines_.size()) {
      const auto l = trim(lines_[pos_]);
      ++pos_;
      if (!l.empty() && l.front() != '#') return int(pos_ - 1);
    }
    return -1;
  }

  // `count` numbers from the following lines (they may wrap over several).
  Result<std::vector<double>> numbers(size_t count, const std::string& what, int* firstLine) {
    std::vector<double> out;
    *firstLine = 0;
    while (out.size() < count) {
      const int li = nextContentLine();
      if (li < 0)
        return makeError(file_, int(lines_.size()),
                         "found end of file, expected " + std::to_string(count) + " values of " + what);
      if (*firstLine == 0) *firstLine = li + 1;
      for (auto tok : splitAny(lines_[size_t(li)], " \t,;", true)) {
        if (out.size() == count)
          return makeError(file_, li + 1,
                           "found more than " + std::to_string(count) + " values of " + what + ", expected " +
                               std::to_string(count));
        auto v = detail::finiteNumber(tok, file_, li + 1, what);
        if (!v && std::isalpha(static_cast<unsigned char>(tok.front())) && std::tolower(tok.front()) != 'n' &&
            std::tolower(tok.front()) != 'i')
          return makeError(file_, li + 1,
                           "found " + std::to_string(out.size()) + " values of " + what + " before " +
                               detail::quoted(tok) + ", expected " + std::to_string(count));
        if (!v) return v.error();
        out.push_back(*v);
      }
    }
    return out;
  }

  Status readHeader(ZemaxHeader* h) {
    for (;;) {
      const int li = nextContentLine();
      if (li < 0) return makeError(file_, int(lines_.size()), "found end of file, expected DataBegin");
      const auto words = splitAny(lines_[size_t(li)], " \t", true);
      const std::string key = toLower(words[0]);
      const std::string value = words.size() > 1 ? std::string(words[1]) : "";
      auto count = [&]() -> Result<size_t> {
        const auto n = words.size() > 1 ? parseInt(words[1]) : std::nullopt;
        if (!n || *n < 1)
          return makeError(
              file_, li + 1,
              "found " + detail::quoted(lines_[size_t(li)]) + ", expected '" + std::string(words[0]) + " <count ≥ 1>'");
        return size_t(*n);
      };
      auto list = [&](std::vector<double>* out, int* line, const char* what) -> Status {
        LAMPYRIS_ASSIGN_OR_RETURN(auto n, count());
        LAMPYRIS_ASSIGN_OR_RETURN(auto v, numbers(n, what, line));
        *out = std::move(v);
        return {};
      };
      if (key == "source") continue;
      if (key == "symmetry") {
        h->symmetry = value;
        continue;
      }
      if (key == "spectralcontent") {
        h->spectral = value;
        continue;
      }
      if (key == "scattertype") {
        h->scatterType = value;
        continue;
      }
      if (key == "samplerotation") {
        LAMPYRIS_TRY(list(&h->rotations, &h->rotationsLine, "SampleRotation"));
        continue;
      }
      if (key == "angleofincidence") {
        LAMPYRIS_TRY(list(&h->incidences, &h->incidencesLine, "AngleOfIncidence"));
        continue;
      }
      if (key == "scatterazimuth") {
        LAMPYRIS_TRY(list(&h->azimuths, &h->azimuthsLine, "ScatterAzimuth"));
        continue;
      }
      if (key == "scatterradial") {
        LAMPYRIS_TRY(list(&h->radials, &h->radialsLine, "ScatterRadial"));
        continue;
      }
      if (key == "databegin") return {};
      if (toLower(words[0]) == toLower(h->spectral) && words.size() == 1) continue;  // the data label
      return makeError(file_, li + 1,
                       "found " + detail::quoted(lines_[size_t(li)]) +
                           ", expected a header keyword (Symmetry, SpectralContent, ScatterType, SampleRotation, "
                           "AngleOfIncidence, ScatterAzimuth, ScatterRadial) or DataBegin");
    }
  }

  Status checkHeader(const ZemaxHeader& h) {
    auto missing = [&](const std::string& what) {
      return makeError(file_, int(pos_), "found DataBegin before " + what + ", expected it in the header");
    };
    if (h.symmetry.empty()) return missing("Symmetry");
    if (h.scatterType.empty()) return missing("ScatterType");
    if (h.incidences.empty()) return missing("AngleOfIncidence");
    if (h.azimuths.empty()) return missing("ScatterAzimuth");
    if (h.radials.size() < 2) return missing("ScatterRadial (at least 2 angles)");
    const std::string sym = toLower(h.symmetry), type = toLower(h.scatterType);
    if (sym != "planesymmetrical" && sym != "asymmetrical")
      return makeError(
          file_, 0,
          "found Symmetry " + h.symmetry + ", expected PlaneSymmetrical or Asymmetrical (others are not supported)");
    if (type != "brdf" && type != "btdf")
      return makeError(file_, 0, "found ScatterType " + h.scatterType + ", expected BRDF or BTDF");
    if (!h.spectral.empty() && toLower(h.spectral) != "monochrome")
      return makeError(
          file_, 0,
          "found SpectralContent " + h.spectral + ", expected Monochrome (spectral Zemax tables are not supported)");
    if (h.rotations.size() > 1 || (h.rotations.size() == 1 && h.rotations[0] != 0))
      return makeError(
          file_, h.rotationsLine,
          "found " + std::to_string(h.rotations.size()) +
              " sample rotation(s), expected the single rotation 0 (anisotropic tables are not supported)");
    for (double a : h.incidences)
      LAMPYRIS_TRY(detail::angleInRange(a, 0, 89.999, file_, h.incidencesLine, "AngleOfIncidence"));
    for (double a : h.azimuths)
      LAMPYRIS_TRY(
          detail::angleInRange(a, 0, sym == "planesymmetrical" ? 180 : 360, file_, h.azimuthsLine, "ScatterAzimuth"));
    for (double a : h.radials) LAMPYRIS_TRY(detail::angleInRange(a, 0, 180, file_, h.radialsLine, "ScatterRadial"));
    LAMPYRIS_TRY(detail::strictlyIncreasing(h.incidences, file_, h.incidencesLine, "AngleOfIncidence"));
    LAMPYRIS_TRY(detail::strictlyIncreasing(h.azimuths, file_, h.azimuthsLine, "ScatterAzimuth"));
    LAMPYRIS_TRY(detail::strictlyIncreasing(h.radials, file_, h.radialsLine, "ScatterRadial"));
    return {};
  }

  Result<ScatterBlock> readBlock(const ZemaxHeader& h, double incidence) {
    ScatterBlock b;
    b.thetaIDeg = incidence;
    b.transmission = toLower(h.scatterType) == "btdf";
    b.frame = GridFrame::Specular;
    b.planeSymmetric = toLower(h.symmetry) == "planesymmetrical";
    b.polarDeg = h.radials;
    b.azimuthDeg = h.azimuths;
    const size_t nr = h.radials.size(), na = h.azimuths.size();
    b.values.assign(nr * na, 0.0);
    const std::string where = "incidence " + std::to_string(incidence) + "°";
    const int li = nextContentLine();
    if (li < 0)
      return makeError(file_, int(lines_.size()),
                       "found end of file, expected 'TIS <value>' for " + where + " (missing DataEnd or blocks)");
    const auto words = splitAny(lines_[size_t(li)], " \t", true);
    if (toLower(words[0]) == "dataend")
      return makeError(
          file_, li + 1,
          "found DataEnd, expected 'TIS <value>' for " + where + " (fewer blocks than AngleOfIncidence lists)");
    if (toLower(words[0]) != "tis" || words.size() != 2)
      return makeError(file_, li + 1,
                       "found " + detail::quoted(lines_[size_t(li)]) + ", expected 'TIS <value>' for " + where);
    LAMPYRIS_ASSIGN_OR_RETURN(auto tis, detail::finiteNumber(words[1], file_, li + 1, "TIS"));
    if (tis < 0)
      return makeError(file_, li + 1, "found negative TIS " + std::string(words[1]) + ", expected a value ≥ 0");
    b.tis = tis;
    b.line = li + 1;
    for (size_t j = 0; j < na; ++j) {
      const int row = nextContentLine();
      if (row < 0)
        return makeError(
            file_, int(lines_.size()),
            "found end of file, expected " + std::to_string(na - j) + " more rows for " + where + " (missing DataEnd)");
      const auto tokens = splitAny(lines_[size_t(row)], " \t,;", true);
      if (tokens.size() != nr)
        return makeError(file_, row + 1,
                         "found " + std::to_string(tokens.size()) + " values, expected " + std::to_string(nr) +
                             " (one per ScatterRadial) in row " + std::to_string(j + 1) + " of " + where);
      for (size_t i = 0; i < nr; ++i) {
        LAMPYRIS_ASSIGN_OR_RETURN(auto v, detail::bsdfValue(tokens[i], file_, row + 1));
        b.values[i * na + j] = v;
      }
    }
    return b;
  }

  std::string file_, text_;
  std::vector<std::string_view> lines_;
  size_t pos_ = 0;
};

}  // namespace

Result<MeasuredTable> readZemaxBsdf(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return ZemaxReader(path, std::move(text)).read();
}

}  // namespace lampyris
