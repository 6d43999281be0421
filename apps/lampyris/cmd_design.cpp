// `lampyris design SCENE --out DIR`: the scene's generated parts (geometry `generate:` items,
// DESIGN.md §8) written as STEP, DIR/<name>.step each, and DIR/scene.yaml, the scene with each
// `generate:` item replaced by a `step:` item of its file and every other file it names pointed
// at from DIR. The written scene traces as the original does: the same shapes, tessellated alike.
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/run/design_writer.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;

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
  auto text = readWholeFile(scene->path);
  if (!text) return fail(text.error());
  const DesignFiles files{"scene.yaml", true,
                          "Written by `lampyris design` from " + fs::absolute(scene->path).string() +
                              ": each generated part is now a STEP file beside this one."};
  if (Status s = writeDesign(*scene, *text, args->get("--out"), files); !s) return fail(s.error());
  for (const GeneratedPart& p : scene->generated)
    std::printf("%s (%s): %s\n", p.name.c_str(), p.kind.c_str(),
                (fs::path(args->get("--out")) / (designFileStem(p.name) + ".step")).string().c_str());
  return kExitOk;
}

const CommandRegistration kDesign{{"design", "design SCENE --out DIR", runDesign}};

}  // namespace

}  // namespace lampyris::app
