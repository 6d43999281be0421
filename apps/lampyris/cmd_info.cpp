// `lampyris info FILE [--json]`: what an input file holds. Dispatches on the extension through
// a small table; readers of other formats add a row.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/describe.h"
#include "lampyris/photometry/ray_file.h"
#include "lampyris/photometry/spectrum_files.h"
#include "lampyris/scene/scene.h"
#if __has_include("lampyris/cad/import.h")
#include "lampyris/cad/import.h"
#define LAMPYRIS_INFO_STEP 1
#endif

namespace lampyris::app {

namespace {

// "  function tail: UN-R148 rear_position R1, 9.79 lm from 12 sources (red1 … red12 at 0.12)".
std::string functionLine(const Scene& scene, const LampFunction& f) {
  double lm = 0;
  std::vector<std::string> lit;
  for (size_t s = 0; s < scene.sources.size(); ++s)
    if (f.fluxFactors[s] > 0) {
      lm += f.fluxFactors[s] * scene.sources[s].fluxLm;
      lit.push_back(scene.sources[s].name + " at " + toShortString(f.fluxFactors[s]));
    }
  const RegulationRequest& r = f.regulation;
  std::string which = lit.size() <= 3 ? "" : lit.front() + " … " + lit.back();
  if (which.empty())
    for (const auto& l : lit) which += (which.empty() ? "" : ", ") + l;
  return "  function " + f.name + ": " + r.standard + " " + r.function + (r.category.empty() ? "" : " " + r.category) +
         (r.condition.empty() ? "" : " (" + r.condition + ")") + ", " + toShortString(lm) + " lm from " +
         std::to_string(lit.size()) + " sources (" + which + ")\n";
}

// A scene: what it holds, or its first error.
Result<std::string> describeSceneFile(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(const Scene scene, loadScene(path));
  size_t triangles = 0;
  for (const auto& p : scene.parts) triangles += p.triangles.size();
  if (json)
    return "{\"scene\":" + jsonEscape(path) + ",\"parts\":" + std::to_string(scene.parts.size()) +
           ",\"triangles\":" + std::to_string(triangles) + ",\"materials\":" + std::to_string(scene.materials.size()) +
           ",\"sources\":" + std::to_string(scene.sources.size()) +
           ",\"flux_lm\":" + std::to_string(scene.totalFluxLm()) + "}\n";
  std::string out = path + ": scene, " + std::to_string(scene.parts.size()) + " parts (" + std::to_string(triangles) +
                    " triangles), " + std::to_string(scene.materials.size()) + " materials, " +
                    std::to_string(scene.sources.size()) + " sources, " + std::to_string(scene.totalFluxLm()) +
                    " lm in all\n";
  for (const auto& p : scene.parts)
    out += "  part " + p.name + ": " + std::to_string(p.triangles.size()) + " triangles" +
           (p.closed ? ", closed" : "") + "\n";
  for (const auto& s : scene.sources)
    out += "  source " + s.name + ": " + std::to_string(s.fluxLm) + " lm, " + s.spectrumText + "\n";
  for (const auto& f : scene.functions) out += functionLine(scene, f);
  return out;
}

// .txt holds ray files (Zemax, LightTools text) as well as spectra: look at the content.
Result<std::string> describeTextFile(const std::string& path, bool json) {
  return looksLikeRayFile(path) ? describeRayFile(path, json) : describeSpectrumFile(path, json);
}

// .csv holds BSDF tables (the contract's theta_i_deg, ... columns) as well as spectra: the
// header of its first line that is not a comment says which.
Result<std::string> describeCsvFile(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string text, readWholeFile(path));
  for (std::string_view line : splitLines(text)) {
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    if (toLower(std::string(line)).starts_with("theta_i")) return describeBsdfFile(path, json);
    break;
  }
  return describeSpectrumFile(path, json);
}

struct InfoHandler {
  std::vector<std::string> extensions;  // lower case, with the dot
  Result<std::string> (*describe)(const std::string& path, bool json);
};

const std::vector<InfoHandler>& handlers() {
  static const std::vector<InfoHandler> h = {
      {{".ies", ".ldt"}, &describePhotometricFile},
      {{".ray", ".tm25ray", ".dat", ".sdf"}, &describeRayFile},
      {{".bsdf", ".xml"}, &describeBsdfFile},
      {{".spectrum", ".txt"}, &describeTextFile},
      {{".csv"}, &describeCsvFile},
      {{".yaml", ".yml"}, &describeSceneFile},
#ifdef LAMPYRIS_INFO_STEP
      {{".step", ".stp", ".p21"}, &cad::describeStep},
#endif
  };
  return h;
}

int runInfo(const std::vector<std::string>& args) {
  auto parsed = Args::parse(args, {}, {"--json"});
  if (!parsed) return fail(parsed.error());
  if (parsed->positional().size() != 1)
    return fail("info: found " + std::to_string(parsed->positional().size()) +
                " file arguments, expected one: lampyris info FILE [--json]");
  const std::string& path = parsed->positional()[0];
  const std::string ext = toLower(std::filesystem::path(path).extension().string());
  std::string known;
  for (const auto& h : handlers())
    for (const auto& e : h.extensions) {
      if (e == ext) {
        auto text = h.describe(path, parsed->has("--json"));
        if (!text) return fail(text.error());
        std::fputs(text->c_str(), stdout);
        return kExitOk;
      }
      known += (known.empty() ? "" : ", ") + e;
    }
  return fail(path + ": found extension " + (ext.empty() ? std::string("(none)") : ext) + ", expected one of " + known);
}

const CommandRegistration kInfo{
    {"info", "info FILE [--json]   what an input file holds (IES, EULUMDAT, ray file, BSDF, spectrum, STEP, scene)",
     runInfo}};

}  // namespace

}  // namespace lampyris::app
