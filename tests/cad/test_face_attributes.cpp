// Face-level colours and layers in what `lampyris import` shows: a part whose faces share one
// colour / layer reports it as the part's; a part with several lists each with its face and
// triangle counts (`face_colors` / `face_layers`); `import --scene` says which assign rule
// matched how many faces. Expected values come from what the test wrote with OpenCASCADE's own
// STEP writer, or from the STEP text of the real CAx-IF files (tests/data/real/SOURCES.md).
#include <yaml-cpp/yaml.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <fstream>
#include <gp_Pln.hxx>
#include <map>

#include "cad_test_util.h"
#include "child_process.h"
#include "lampyris/cad/step_writer.h"

namespace lampyris::cad {
namespace {

const Rgb8 kGrey{200, 200, 200}, kRed{200, 16, 46}, kBlue{20, 60, 180};

size_t faceTotal(const std::vector<FaceAttributeCount>& counts) {
  size_t n = 0;
  for (const auto& c : counts) n += c.faces;
  return n;
}

size_t triangleTotal(const std::vector<FaceAttributeCount>& counts) {
  size_t n = 0;
  for (const auto& c : counts) n += c.triangles;
  return n;
}

// value ("none" for faces without one) → faces.
std::map<std::string, size_t> facesByValue(const std::vector<FaceAttributeCount>& counts) {
  std::map<std::string, size_t> m;
  for (const auto& c : counts) m[c.value.value_or("none")] = c.faces;
  return m;
}

// The part's entry of `import --json`.
YAML::Node jsonPart(const Model& model, const std::string& name) {
  const YAML::Node list = YAML::Load(formatPartJson(model));
  for (const auto& p : list)
    if (p["name"].as<std::string>() == name) return p;
  ADD_FAILURE() << name << " not in " << formatPartJson(model);
  return {};
}

// A one-face part (a 10 mm square plate) with its colour and layer written by OpenCASCADE's
// XCAF writer: on the part whose shape is the face (the writer then styles the face: the file
// has no colour on the product), or on the face of a one-face shell.
TEST(FaceAttributes, OneFacePartReportsItsFacesColourAndLayerAsThePartsWhereverTheyWereWritten) {
  for (const bool onFace : {true, false}) {
    SCOPED_TRACE(onFace ? "colour and layer on the face of a shell" : "colour and layer on a face-shaped part");
    const std::string dir = testing::scratchDir(onFace ? "one-face-on-face" : "one-face-on-part");
    const TopoDS_Face plate = BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), -5, 5, -5, 5).Face();
    TopoDS_Shell shell;
    BRep_Builder builder;
    builder.MakeShell(shell);
    builder.Add(shell, plate);
    StepPartSpec part{
        "Plate", onFace ? TopoDS_Shape(shell) : TopoDS_Shape(plate), std::nullopt, std::nullopt, gp_Trsf(), {}};
    if (onFace)
      part.faces.push_back({plate, "", kGrey, std::string("REFLECTOR")});
    else {
      part.color = kGrey;
      part.layer = "REFLECTOR";
    }
    const Status written = writeStepAssembly(dir + "/plate.step", "Root", {part});
    ASSERT_TRUE(written.ok()) << written.error().toString();
    auto model = importStep(dir + "/plate.step", testing::uncached(0.5, 20));
    ASSERT_TRUE(model.ok()) << model.error().toString();
    const Part* p = testing::findPart(*model, "Plate");
    ASSERT_NE(p, nullptr);
    ASSERT_EQ(p->faces.size(), 1u);
    EXPECT_EQ(reportedColor(*p).value_or("none"), "#C8C8C8");
    EXPECT_EQ(reportedLayer(*p).value_or("none"), "REFLECTOR");
    const YAML::Node j = jsonPart(*model, "Plate");
    EXPECT_EQ(j["color"].as<std::string>(""), "#C8C8C8");
    EXPECT_EQ(j["layer"].as<std::string>(""), "REFLECTOR");
    ASSERT_EQ(j["face_colors"].size(), 1u);
    EXPECT_EQ(j["face_colors"][0]["faces"].as<int>(), 1);
    EXPECT_EQ(j["face_colors"][0]["triangles"].as<size_t>(), p->triangles.size());
    EXPECT_EQ(j["face_layers"][0]["layer"].as<std::string>(""), "REFLECTOR");
  }
}

// A 10 mm box (6 faces) with no part colour: one face red on layer CHROME, one blue on layer
// LENS, four without colour or layer. The part has several of each: `color` and `layer` are
// null and the lists count 1 + 1 + 4 faces whose triangles add up to the part's.
Status writeStyledBox(const std::string& path) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer e(box, TopAbs_FACE); e.More(); e.Next()) faces.push_back(TopoDS::Face(e.Current()));
  StepPartSpec part{"Housing", box, std::nullopt, std::nullopt, gp_Trsf(), {}};
  part.faces.push_back({faces[0], "", kRed, std::string("CHROME")});
  part.faces.push_back({faces[1], "", kBlue, std::string("LENS")});
  return writeStepAssembly(path, "Root", {part});
}

TEST(FaceAttributes, APartWithSeveralFaceColoursAndLayersListsEachWithItsCounts) {
  const std::string dir = testing::scratchDir("styled-box");
  ASSERT_TRUE(writeStyledBox(dir + "/box.step").ok());
  auto model = importStep(dir + "/box.step", testing::uncached(0.5, 20));
  ASSERT_TRUE(model.ok()) << model.error().toString();
  const Part* p = testing::findPart(*model, "Housing");
  ASSERT_NE(p, nullptr);
  EXPECT_FALSE(reportedColor(*p).has_value());
  EXPECT_FALSE(reportedLayer(*p).has_value());
  const auto colors = faceColors(*p), layers = faceLayers(*p);
  EXPECT_EQ(facesByValue(colors), (std::map<std::string, size_t>{{"#C8102E", 1}, {"#143CB4", 1}, {"none", 4}}));
  EXPECT_EQ(facesByValue(layers), (std::map<std::string, size_t>{{"CHROME", 1}, {"LENS", 1}, {"none", 4}}));
  EXPECT_EQ(triangleTotal(colors), p->triangles.size());
  EXPECT_EQ(triangleTotal(layers), p->triangles.size());
  const YAML::Node j = jsonPart(*model, "Housing");
  EXPECT_TRUE(j["color"].IsNull());
  EXPECT_TRUE(j["layer"].IsNull());
  EXPECT_EQ(j["face_colors"].size(), 3u);
  EXPECT_EQ(j["face_layers"].size(), 3u);
  const std::string table = formatPartTable(*model);
  EXPECT_NE(table.find("several"), std::string::npos) << table;
  EXPECT_NE(table.find("face colours: "), std::string::npos) << table;
  EXPECT_NE(table.find("CHROME (1 face, "), std::string::npos) << table;
}

// Real CAD from the CAx-IF rounds, read by eye in the STEP text:
// - io1-cm-214.stp (CoCreate): STYLED_ITEM #9140 colours the solid COLOUR_RGB(1,1,0); two
//   OVER_RIDING_STYLED_ITEMs (#9150, #9160) colour ADVANCED_FACEs #1900 and #6510 (1,0,0).
//   29 ADVANCED_FACEs in all: 27 yellow, 2 red.
// - trj8_c2-pe-203.stp (Pro/ENGINEER): one face; STYLED_ITEM #49 colours it with the
//   pre-defined colour 'blue'; PRESENTATION_LAYER_ASSIGNMENT #52 puts its shell #50 on layer
//   '06___PRT_ALL_SURFS'. The part itself has neither: both are the face's.
TEST(FaceAttributes, RealCaxIfFilesWithColoursOnFaces) {
  auto io1 = importStep(testing::realStepDir() + "/io1-cm-214.stp", testing::uncached(0.5, 20));
  ASSERT_TRUE(io1.ok()) << io1.error().toString();
  ASSERT_EQ(io1->parts.size(), 1u);
  const Part& housing = io1->parts[0];
  const auto colors = faceColors(housing);
  EXPECT_EQ(facesByValue(colors), (std::map<std::string, size_t>{{"#FFFF00", 27}, {"#FF0000", 2}}))
      << formatPartTable(*io1);
  EXPECT_EQ(faceTotal(colors), housing.faces.size());
  EXPECT_EQ(triangleTotal(colors), housing.triangles.size());

  auto c2 = importStep(testing::realStepDir() + "/trj8_c2-pe-203.stp", testing::uncached(0.5, 20));
  ASSERT_TRUE(c2.ok()) << c2.error().toString();
  ASSERT_EQ(c2->parts.size(), 1u);
  const Part& sheet = c2->parts[0];
  ASSERT_EQ(sheet.faces.size(), 1u);
  EXPECT_EQ(reportedColor(sheet).value_or("none"), "#0000FF") << formatPartTable(*c2);
  EXPECT_EQ(reportedLayer(sheet).value_or("none"), "06___PRT_ALL_SURFS") << formatPartTable(*c2);
}

// `lampyris import --scene`: which rule matched how many faces of each part, in the scene's
// rule order, the faces' triangles with them.
TEST(FaceAttributes, ImportWithSceneSaysWhichRuleMatchedHowManyFaces) {
  const std::string dir = testing::scratchDir("import-scene-rules");
  ASSERT_TRUE(writeStyledBox(dir + "/box.step").ok());
  std::ofstream(dir + "/scene.yaml")
      << "version: 1\n"
         "geometry:\n"
         "  - step: box.step\n"
         "    tessellation: {chordal_mm: 0.5, angular_deg: 20}\n"
         "    cache: false\n"
         "    assign:\n"
         "      - {color: \"#c8102e\", material: chrome}\n"  // line 7
         "      - {layer: LENS, material: glass}\n"          // line 8
         "      - {default: black}\n"                        // line 9
         "materials:\n"
         "  chrome: {type: mirror, reflectance: 0.6}\n"
         "  glass: {type: lambert, reflectance: 0.1}\n"
         "  black: {type: absorber}\n"
         "sources:\n"
         "  - {position: [5, 5, 20], axis: [0, 0, -1], flux_lm: 1, distribution: lambertian,"
         " spectrum: {peak_nm: 600, fwhm_nm: 20}}\n";
  const auto r = testing::runChild(
      {LAMPYRIS_CLI, "import", dir + "/box.step", "--json", "--no-cache", "--scene", dir + "/scene.yaml"}, 120, dir);
  ASSERT_EQ(r.exitCode, 0) << r.toString();
  const YAML::Node doc = YAML::Load(r.out);
  const YAML::Node rules = doc["rules"]["Root/Housing"];
  ASSERT_TRUE(rules.IsSequence()) << r.out;
  ASSERT_EQ(rules.size(), 3u) << r.out;
  const std::tuple<int, const char*, const char*, int> expected[] = {
      {7, "color #c8102e", "chrome", 1}, {8, "layer 'LENS'", "glass", 1}, {9, "default", "black", 4}};
  size_t triangles = 0;
  for (size_t i = 0; i < 3; ++i) {
    const auto& [line, rule, material, faces] = expected[i];
    EXPECT_EQ(rules[i]["line"].as<int>(), line);
    EXPECT_EQ(rules[i]["rule"].as<std::string>(), rule);
    EXPECT_EQ(rules[i]["material"].as<std::string>(), material);
    EXPECT_EQ(rules[i]["faces"].as<int>(), faces);
    triangles += rules[i]["triangles"].as<size_t>();
  }
  size_t materialTriangles = 0;
  for (const auto& m : doc["materials"]["Root/Housing"]) materialTriangles += m.second.as<size_t>();
  EXPECT_EQ(triangles, materialTriangles);

  const auto text =
      testing::runChild({LAMPYRIS_CLI, "import", dir + "/box.step", "--scene", dir + "/scene.yaml"}, 120, dir);
  ASSERT_EQ(text.exitCode, 0) << text.toString();
  EXPECT_NE(text.out.find("Root/Housing: default (line 9) -> black, 4 faces, "), std::string::npos) << text.out;

  // A scene whose step items read another file: refused, naming both.
  const auto other =
      testing::runChild({LAMPYRIS_CLI, "import", testing::sampleLampPath(), "--scene", dir + "/scene.yaml"}, 120, dir);
  EXPECT_EQ(other.exitCode, 2) << other.toString();
  EXPECT_NE(other.err.find("found no 'step:' item reading " + testing::sampleLampPath()), std::string::npos)
      << other.err;
}

}  // namespace
}  // namespace lampyris::cad
