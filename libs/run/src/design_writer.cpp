// Generated parts to STEP and the scene file beside them (design_writer.h).
#include "lampyris/run/design_writer.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "lampyris/core/text.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;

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
  } else {  // the generated default (libs/scene load_generated.cpp)
    t["chordal_mm"] = 0.005;
    t["angular_deg"] = 2;
  }
  t.SetStyle(YAML::EmitterStyle::Flow);
  item["tessellation"] = t;
  item["cache"] = false;
  return item;
}

}  // namespace

std::string designFileStem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s.empty() ? "part" : s;
}

Status writeDesign(const Scene& scene, const std::string& sceneText, const fs::path& outDir, const DesignFiles& files) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) return makeError(outDir.string(), 0, "cannot create the folder: " + ec.message());
  YAML::Node root;
  try {  // the loader read this text a moment ago: it parses
    root = YAML::Load(sceneText);
  } catch (const YAML::Exception& e) {
    return makeError(scene.path, e.mark.line + 1, std::string("cannot read the scene again: ") + e.what());
  }
  repointFiles(root, scene, fs::absolute(outDir));
  std::set<std::string> stems;
  for (const GeneratedPart& part : scene.generated) {
    const std::string file = designFileStem(part.name) + ".step";
    if (!stems.insert(file).second)
      return makeError(scene.path, 0,
                       "two generated parts would both be written to '" + file + "', expected distinct names");
    LAMPYRIS_TRY(part.writeStep((outDir / file).string()));
    if (!files.replaceGenerated) continue;
    YAML::Node geometry = root["geometry"];
    geometry[part.geometryIndex] = stepItem(geometry[part.geometryIndex], part, file);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(12);  // 0.005, not 0.0050000000000000001
  out << root;
  const std::string text = (files.header.empty() ? "" : "# " + files.header + "\n") + out.c_str() + "\n";
  return writeFileAtomically((outDir / files.sceneFile).string(), text);
}

}  // namespace lampyris::app
