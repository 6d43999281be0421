// `lampyris import FILE.step [--json] [--chordal MM] [--angular DEG] [--no-cache] [--scene SCENE]`:
// the part table of a STEP file (docs/cli.md); with --scene, what the scene's assign rules make
// of it: the material of each part's triangles and which rule matched how many faces.
#include <cstdio>
#include <filesystem>
#include <map>

#include "command.h"
#include "lampyris/cad/import.h"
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

// What the scene makes of the STEP file (its own tessellation settings apply): the material of
// each part's triangles (part → material → triangles), and the assign rules that matched.
struct SceneAssignment {
  std::map<std::string, std::map<std::string, size_t>> materials;
  std::vector<AssignRuleUse> rules;  // of the scene's `step:` items that read the file
};

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

Result<SceneAssignment> assignmentFromScene(const std::string& scenePath, const std::string& stepPath) {
  LAMPYRIS_ASSIGN_OR_RETURN(const Scene scene, loadScene(scenePath));
  SceneAssignment out;
  for (const Part& p : scene.parts)
    for (uint32_t m : p.triangleMaterial) ++out.materials[p.name][scene.materials[m]->name];
  bool readsFile = false;
  for (const AssignRuleUse& u : scene.assignRuleUses) {
    if (!sameFile(u.stepFile, stepPath)) continue;
    readsFile = true;
    out.rules.push_back(u);
  }
  if (!readsFile)
    return Error{scenePath, 0, 0,
                 "found no 'step:' item reading " + stepPath +
                     " (or none of its faces), expected the scene whose assign rules apply to it"};
  return out;
}

std::string assignmentJson(const SceneAssignment& a) {
  JsonWriter j;
  j.beginObject().key("materials").beginObject();
  for (const auto& [part, mats] : a.materials) {
    j.key(part).beginObject();
    for (const auto& [name, n] : mats) j.field(name, long(n));
    j.endObject();
  }
  j.endObject().key("rules").beginObject();  // part → the rules that matched its faces, in rule order
  for (size_t i = 0; i < a.rules.size(); ++i) {
    if (i == 0 || a.rules[i].part != a.rules[i - 1].part) j.key(a.rules[i].part).beginArray();
    const AssignRuleUse& u = a.rules[i];
    j.beginObject().field("line", long(u.ruleLine)).field("rule", u.rule).field("material", u.material);
    j.field("faces", long(u.faces)).field("triangles", long(u.triangles)).endObject();
    if (i + 1 == a.rules.size() || a.rules[i + 1].part != u.part) j.endArray();
  }
  j.endObject().endObject();
  return j.str();
}

std::string assignmentText(const SceneAssignment& a) {
  std::string t = "\nmaterials from the scene (part: material, triangles):\n";
  for (const auto& [part, mats] : a.materials)
    for (const auto& [name, n] : mats) t += "  " + part + ": " + name + ", " + std::to_string(n) + "\n";
  t += "\nassign rules that matched (part: rule at its line -> material, faces, triangles):\n";
  for (const AssignRuleUse& u : a.rules)
    t += "  " + u.part + ": " + u.rule + " (line " + std::to_string(u.ruleLine) + ") -> " + u.material + ", " +
         std::to_string(u.faces) + (u.faces == 1 ? " face, " : " faces, ") + std::to_string(u.triangles) +
         " triangles\n";
  return t;
}

int runImport(const std::vector<std::string>& argv) {
  auto args = Args::parse(argv, {"--chordal", "--angular", "--scene"}, {"--json", "--no-cache"});
  if (!args) return fail(args.error());
  if (args->positional().size() != 1)
    return fail("import: expected one STEP file, found " + std::to_string(args->positional().size()) + " arguments");
  cad::ImportOptions options;
  auto chordal = numberOption(*args, "--chordal", options.tessellation.chordalMm);
  if (!chordal) return fail(chordal.error());
  auto angular = numberOption(*args, "--angular", options.tessellation.angularDeg);
  if (!angular) return fail(angular.error());
  options.tessellation = {*chordal, *angular};
  options.useCache = !args->has("--no-cache");
  const std::string step = args->positional()[0];
  auto model = cad::importStep(step, options);
  if (!model) return fail(model.error());
  const bool json = args->has("--json");
  std::string out = json ? cad::formatPartJson(*model) : cad::formatPartTable(*model);
  if (args->has("--scene")) {
    auto assignment = assignmentFromScene(args->get("--scene"), step);
    if (!assignment) return fail(assignment.error());
    // JSON with --scene: {"parts": [the contract's list], "materials": {...}, "rules": {...}}.
    out = json ? "{\"parts\":" + out + "," + assignmentJson(*assignment).substr(1) + "\n"
               : out + assignmentText(*assignment);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return kExitOk;
}

const CommandRegistration kImport{
    {"import", "import FILE.step [--json] [--chordal MM] [--angular DEG] [--no-cache] [--scene SCENE]", runImport}};

}  // namespace

}  // namespace lampyris::app
