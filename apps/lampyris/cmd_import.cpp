// `lampyris import FILE.step [--json] [--chordal MM] [--angular DEG] [--no-cache]`: the part
// table of a STEP file (DESIGN.md section 6).
#include <cstdio>

#include "command.h"
#include "lampyris/cad/import.h"
#include <map>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

namespace {

Result<double> numberOption(const Args& args, const std::string& flag, double fallback) {
  if (!args.has(flag)) return fallback;
  const auto v = parseDouble(args.get(flag));
  if (!v) return Error{"", 0, 0, "option " + flag + ": found '" + args.get(flag) + "', expected a number"};
  return *v;
}

// With --scene: the material each part's faces get from the scene's assign rules, and how many
// triangles each (the scene's own tessellation settings apply).
Result<std::map<std::string, std::map<std::string, size_t>>> materialsFromScene(const std::string& scenePath) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto scene, loadScene(scenePath));
  std::map<std::string, std::map<std::string, size_t>> out;
  for (const Part& p : scene.parts)
    for (uint32_t m : p.triangleMaterial) ++out[p.name][scene.materials[m]->name];
  return out;
}

std::string materialsText(const std::map<std::string, std::map<std::string, size_t>>& m, bool json) {
  if (json) {
    JsonWriter j;
    j.beginObject();
    for (const auto& [part, mats] : m) {
      j.key(part).beginObject();
      for (const auto& [name, n] : mats) j.field(name, long(n));
      j.endObject();
    }
    j.endObject();
    return j.str();
  }
  std::string t = "\nmaterials from the scene (part: material, triangles):\n";
  for (const auto& [part, mats] : m)
    for (const auto& [name, n] : mats) t += "  " + part + ": " + name + ", " + std::to_string(n) + "\n";
  return t;
}

int runImport(const std::vector<std::string>& argv) {
  auto args = Args::parse(argv, {"--chordal", "--angular", "--scene"}, {"--json", "--no-cache"});
  if (!args) return fail(args.error());
  if (args->positional().size() != 1) return fail("import: expected one STEP file, found " + std::to_string(args->positional().size()) + " arguments");
  cad::ImportOptions options;
  auto chordal = numberOption(*args, "--chordal", options.tessellation.chordalMm);
  if (!chordal) return fail(chordal.error());
  auto angular = numberOption(*args, "--angular", options.tessellation.angularDeg);
  if (!angular) return fail(angular.error());
  options.tessellation = {*chordal, *angular};
  options.useCache = !args->has("--no-cache");
  auto model = cad::importStep(args->positional()[0], options);
  if (!model) return fail(model.error());
  const bool json = args->has("--json");
  std::string out = json ? cad::formatPartJson(*model) : cad::formatPartTable(*model);
  if (args->has("--scene")) {
    auto mats = materialsFromScene(args->get("--scene"));
    if (!mats) return fail(mats.error());
    // JSON with --scene: {"parts": [the contract's list], "materials": {part: {material: triangles}}}.
    out = json ? "{\"parts\":" + out + ",\"materials\":" + materialsText(*mats, true) + "}\n" : out + materialsText(*mats, false);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return kExitOk;
}

const CommandRegistration kImport{{"import", "import FILE.step [--json] [--chordal MM] [--angular DEG] [--no-cache] [--scene SCENE]", runImport}};

}  // namespace

}  // namespace lampyris::app
