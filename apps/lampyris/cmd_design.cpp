// `lampyris design SCENE --out DIR`: the scene's generated parts (geometry `generate:` items,
// DESIGN.md §8) written as STEP, DIR/<name>.step each, and DIR/scene.yaml, the scene with each
// `generate:` item replaced by a `step:` item of its file and every other file it names pointed
// at from DIR. The written scene traces as the original does: the same shapes, tessellated alike.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;

// The part's name as a file name: letters, digits, '-', '_' and '.' kept, the rest '_'.
std::string fileStem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s.empty() ? "part" : s;
}

// Every scalar that names a file (the loader marked where) now names it from `outDir`.
void repointFiles(YAML::Node node, const Scene& scene, const fs::path& outDir) {
  if (node.IsScalar()) {
    for (const FileReference& f : scene.fileReferences)
      if (f.line == node.Mark().line && f.column == node.Mark().column) {
        std::error_code ec;
        const fs::path rel = fs::relative(fs::absolute(f.resolved), outDir, ec);
        node = ec || rel.empty() ? fs::absolute(f.resolved).string() : rel.string();
        return;
      }
    return;
  }
  if (node.IsSequence())
    for (size_t i = 0; i < node.size(); ++i) repointFiles(node[i], scene, outDir);
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it) repointFiles(it->second, scene, outDir);
}

// The `step:` item that takes a generated item's place: its file, its material on every face, its
// tessellation (the generated default when the item gave none, so the mesh is the same).
YAML::Node stepItem(const YAML::Node& generated, const GeneratedPart& part, const std::string& file) {
  YAML::Node item;
  item["name"] = part.name;
  item["step"] = file;
  YAML::Node rule;
  rule["default"] = part.material;
  rule.SetStyle(YAML::EmitterStyle::Flow);
  item["assign"].push_back(rule);
  YAML::Node t;
  if (generated["tessellation"]) {
    t = YAML::Clone(generated["tessellation"]);
  } else {  // the generated default (load_generated.cpp)
    t["chordal_mm"] = 0.005;
    t["angular_deg"] = 2;
  }
  t.SetStyle(YAML::EmitterStyle::Flow);
  item["tessellation"] = t;
  item["cache"] = false;
  return item;
}

Status writeDesign(const Scene& scene, const fs::path& outDir) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) return makeError(outDir.string(), 0, "cannot create the folder: " + ec.message());
  YAML::Node root;
  try {  // the loader read it a moment ago: only a file changed since can fail here
    root = YAML::LoadFile(scene.path);
  } catch (const YAML::Exception& e) {
    return makeError(scene.path, e.mark.line + 1, std::string("cannot read the scene again: ") + e.what());
  }
  repointFiles(root, scene, fs::absolute(outDir));
  std::set<std::string> stems;
  for (const GeneratedPart& part : scene.generated) {
    const std::string file = fileStem(part.name) + ".step";
    if (!stems.insert(file).second)
      return makeError(scene.path, 0,
                       "two generated parts would both be written to '" + file + "', expected distinct names");
    LAMPYRIS_TRY(part.writeStep((outDir / file).string()));
    YAML::Node geometry = root["geometry"];
    geometry[part.geometryIndex] = stepItem(geometry[part.geometryIndex], part, file);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(12);  // 0.005, not 0.0050000000000000001
  out << root;
  const std::string text = "# Written by `lampyris design` from " + fs::absolute(scene.path).string() +
                           ": each generated part is now a STEP file beside this one.\n" + out.c_str() + "\n";
  return writeFileAtomically((outDir / "scene.yaml").string(), text);
}

int runDesign(const std::vector<std::string>& argv) {
  auto args = Args::parse(argv, {"--out"}, {});
  if (!args) return fail(args.error());
  if (args->positional().size() != 1 || !args->has("--out"))
    return fail("design: expected a scene and --out DIR, found " + std::to_string(args->positional().size()) +
                " scene arguments" + (args->has("--out") ? "" : " and no --out"));
  auto scene = loadScene(args->positional()[0]);
  if (!scene) return fail(scene.error());
  if (scene->generated.empty())
    return fail(makeError(scene->path, 0, "found no 'generate:' geometry item, expected at least one to design"));
  if (Status s = writeDesign(*scene, args->get("--out")); !s) return fail(s.error());
  for (const GeneratedPart& p : scene->generated)
    std::printf("%s (%s): %s\n", p.name.c_str(), p.kind.c_str(),
                (fs::path(args->get("--out")) / (fileStem(p.name) + ".step")).string().c_str());
  return kExitOk;
}

const CommandRegistration kDesign{{"design", "design SCENE --out DIR", runDesign}};

}  // namespace

}  // namespace lampyris::app
