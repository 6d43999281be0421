// Recognising a table by its content, the energy check, the `measured` BSDF, `info` text and
// the table-from-any-BSDF helper.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "lampyris/bsdf/measured.h"
#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"

namespace lampyris {

std::unique_ptr<Bsdf> makeTabulatedGridBsdf(const MeasuredTable& table);
std::unique_ptr<Bsdf> makeKlemsBsdf(const KlemsTable& table);
std::vector<double> klemsEnergies(const KlemsTable& t, int matrix);

namespace {

enum class Kind { Zemax, Csv, Goniometric, Lbnl, Unknown };

Kind recognise(const std::string& text) {
  const std::string head = toLower(text.substr(0, 4096));
  if (head.find("<windowelement") != std::string::npos || head.find("<?xml") != std::string::npos) return Kind::Lbnl;
  if (head.find("theta_i_deg") != std::string::npos) return Kind::Csv;
  if (head.find("incident_angle") != std::string::npos) return Kind::Goniometric;
  if (head.find("scattertype") != std::string::npos || head.find("databegin") != std::string::npos ||
      head.find("angleofincidence") != std::string::npos)
    return Kind::Zemax;
  return Kind::Unknown;
}

std::string describeBlock(const ScatterBlock& b) {
  std::ostringstream s;
  s << (b.transmission ? "BTDF" : "BRDF") << " incidence " << b.thetaIDeg << "°";
  if (b.nm > 0) s << " at " << b.nm << " nm";
  return s.str();
}

}  // namespace

Result<MeasuredTable> readMeasuredTable(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  Result<MeasuredTable> table = Error{};
  switch (recognise(text)) {
    case Kind::Zemax:
      table = readZemaxBsdf(path);
      break;
    case Kind::Csv:
      table = readBsdfCsv(path);
      break;
    case Kind::Goniometric:
      table = readGoniometricCsv(path);
      break;
    case Kind::Lbnl:
      table = readLbnlXml(path);
      break;
    case Kind::Unknown: {
      const std::string head = text.substr(0, 64);
      if (head.rfind("OPTIS", 0) == 0)
        return makeError(path, 1,
                         "found an Ansys Speos '" + std::string(trim(splitLines(head)[0])) +
                             "' file, expected a Zemax, CSV or LBNL XML table (Speos BSDF files are not supported; "
                             "export them as Zemax .bsdf)");
      return makeError(path, 1,
                       "found no known table header, expected a Zemax tabular BSDF, the CSV header theta_i_deg,..., a "
                       "goniometric CSV (Incident_angle,...) or an LBNL BSDF XML");
    }
  }
  if (!table) return table;
  // Energy per incidence: ∫ f cos dω ≤ 1, or a warning with the excess.
  for (const auto& b : table->blocks) {
    const double e = blockEnergy(b);
    if (e > 1 + 1e-9) {
      std::ostringstream w;
      w << path << ":" << b.line << ": " << describeBlock(b) << ": ∫ f cos dω = " << std::setprecision(4) << e
        << " > 1 (excess " << e - 1 << ")";
      table->warnings.push_back(w.str());
    }
  }
  return table;
}

Result<std::unique_ptr<Bsdf>> makeTabulatedBsdf(const MeasuredTable& table) {
  if (table.klems) return makeKlemsBsdf(*table.klems);
  if (table.blocks.empty()) return makeError(table.file, 0, "found no data blocks, expected at least one incidence");
  return makeTabulatedGridBsdf(table);
}

Result<std::unique_ptr<Bsdf>> loadMeasuredBsdf(const std::string& path, std::vector<std::string>* warnings) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto table, readMeasuredTable(path));
  if (warnings) *warnings = table.warnings;
  return makeTabulatedBsdf(table);
}

Result<std::unique_ptr<Bsdf>> loadMeasuredBsdf(const std::string& path) { return loadMeasuredBsdf(path, nullptr); }

Result<std::string> describeBsdfFile(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(const MeasuredTable t, readMeasuredTable(path));
  std::ostringstream s;
  s << std::setprecision(6);
  if (json) {
    s << "{\"file\": " << jsonEscape(t.file) << ", \"format\": \"" << t.format << "\", \"blocks\": [";
    for (size_t i = 0; i < t.blocks.size(); ++i) {
      const auto& b = t.blocks[i];
      s << (i ? ", " : "") << "{\"type\": \"" << (b.transmission ? "BTDF" : "BRDF")
        << "\", \"theta_i_deg\": " << b.thetaIDeg
        << ", \"wavelength_nm\": " << (b.nm > 0 ? std::to_string(b.nm) : "null")
        << ", \"tis_stated\": " << (std::isfinite(b.tis) ? std::to_string(b.tis) : "null")
        << ", \"energy\": " << blockEnergy(b) << "}";
    }
    s << "], \"klems_patches\": " << (t.klems ? std::to_string(t.klems->patches) : "null")
      << ", \"points\": " << t.points.size() << ", \"warnings\": [";
    for (size_t i = 0; i < t.warnings.size(); ++i) s << (i ? ", " : "") << jsonEscape(t.warnings[i]);
    s << "]}\n";
    return s.str();
  }
  s << t.file << ": " << t.format << "\n";
  for (const auto& n : t.notes) s << "  " << n << "\n";
  if (t.klems) {
    const auto& k = *t.klems;
    s << "  Klems basis: " << k.patches << " patches in " << k.rings.size() << " rings\n";
    const char* names[4] = {"reflection front", "transmission front", "reflection back", "transmission back"};
    for (int m = 0; m < 4; ++m) {
      const auto e = klemsEnergies(k, m);
      if (e.empty()) continue;
      s << "  " << names[m] << ": hemispherical at normal incidence " << e[0] << "\n";
    }
  }
  // One line per incidence: spectral tables give the range over their wavelengths.
  std::map<std::pair<bool, double>, std::vector<const ScatterBlock*>> byIncidence;
  for (const auto& b : t.blocks) byIncidence[{b.transmission, b.thetaIDeg}].push_back(&b);
  for (const auto& [k, blocks] : byIncidence) {
    const ScatterBlock& b = *blocks.front();
    s << "  " << (b.transmission ? "BTDF" : "BRDF") << " incidence " << b.thetaIDeg << "°: " << b.polarDeg.size()
      << " × " << b.azimuthDeg.size() << " grid";
    if (blocks.size() == 1) {
      s << ", ∫ f cos dω = " << blockEnergy(b);
      if (std::isfinite(b.tis)) s << " (TIS stated " << b.tis << ")";
    } else {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto* x : blocks) {
        lo = std::min(lo, blockEnergy(*x));
        hi = std::max(hi, blockEnergy(*x));
      }
      s << ", " << blocks.size() << " wavelengths " << blocks.front()->nm << "–" << blocks.back()->nm
        << " nm, ∫ f cos dω from " << lo << " to " << hi;
    }
    s << "\n";
  }
  for (const auto& w : t.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

std::string tabulateBsdfAsCsv(const Bsdf& bsdf, const std::vector<double>& incidences, double thetaStep, double phiStep,
                              bool transmission, double nm) {
  std::ostringstream s;
  s << std::setprecision(9) << "theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value\n";
  const double deg = std::numbers::pi / 180;
  for (double ti : incidences) {
    const Vec3d wo{std::sin(ti * deg), 0, std::cos(ti * deg)};
    for (int side = 0; side < (transmission ? 2 : 1); ++side)
      for (double ts = 0; ts <= 90 - thetaStep / 2; ts += thetaStep)
        for (double ps = 0; ps <= 180 + 1e-9; ps += phiStep) {
          const double z = side ? -std::cos(ts * deg) : std::cos(ts * deg);
          const Vec3d wi{std::sin(ts * deg) * std::cos(ps * deg), std::sin(ts * deg) * std::sin(ps * deg), z};
          s << ti << ",0," << (side ? 180 - ts : ts) << "," << ps << ","
            << bsdf.eval(wo, wi, nm, TransportMode::Importance) << "\n";
        }
  }
  return s.str();
}

}  // namespace lampyris
