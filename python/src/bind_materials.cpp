// scene.materials[name] (the parameters of analytic materials) and scene.parts[name] (moving a
// part, or giving it another material: both make the BVH stale, rebuilt at the next run).
#include <set>

#include "bindings.h"
#include "conversions.h"
#include "errors.h"
#include "lampyris/core/transform.h"
#include "material_view.h"
#include "views.h"

namespace lampyris::python {

namespace {

void bindMaterial(py::module_& m) {
  py::class_<MaterialView> c(
      m, "Material",
      "A material of the scene. Its parameters are attributes named as the scene file's keys "
      "(mirror: reflectance; lambert: reflectance, transmittance; abg: A, B, g, specular; ggx: alpha, "
      "reflectance; dielectric: ior, alpha, absorption_per_mm, scattering_per_mm, medium_g). A "
      "spectral value reads as (wavelengths_nm, values) arrays and may be set so; a constant one "
      "as a number. Setting one rebuilds the BSDF; the next run uses it.");
  c.def_property_readonly("name", [](const MaterialView& v) { return v.material().name; });
  c.def_property_readonly("type", [](const MaterialView& v) { return v.material().type; });
  c.def_property_readonly(
      "keys", [](const MaterialView& v) { return materialKeys(v.material().type); },
      "The parameters this material's type has.");
  for (const char* key : {"reflectance", "transmittance", "A", "B", "g", "specular", "alpha", "ior",
                          "absorption_per_mm", "scattering_per_mm", "medium_g"}) {
    const std::string k = key;
    c.def_property(
        key, [k](const MaterialView& v) { return materialParameter(*v.scene, v.index, k); },
        [k](const MaterialView& v, const py::object& value) {
          py::dict d;
          d[py::str(k)] = value;
          setMaterialParameters(*v.scene, v.index, d);
        });
  }
  c.def(
      "set", [](const MaterialView& v, const py::kwargs& values) { setMaterialParameters(*v.scene, v.index, values); },
      "Sets several parameters at once, checked together (e.g. reflectance and transmittance of a diffuser).");
  c.def_property_readonly("parameters", [](const MaterialView& v) {
    py::dict d;
    for (const auto& k : materialKeys(v.material().type)) d[py::str(k)] = materialParameter(*v.scene, v.index, k);
    return d;
  });
  c.def("__repr__", [](const MaterialView& v) {
    std::string text = "Material('" + v.material().name + "', type='" + v.material().type + "'";
    for (const auto& k : materialKeys(v.material().type))
      text += ", " + k + "=" + py::repr(materialParameter(*v.scene, v.index, k)).cast<std::string>();
    return text + ")";
  });
  bindNamedViews<MaterialView>(m, "Materials",
                               "The scene's materials by name: scene.materials['aluminium'].reflectance = 0.85.");
}

std::set<std::string> materialNames(const Scene& scene, const Part& p) {
  std::set<std::string> names;
  for (uint32_t i : p.triangleMaterial) names.insert(scene.materials[i]->name);
  return names;
}

void setPartMaterial(const PartView& v, const std::string& name) {
  Scene& scene = v.scene->scene();
  Part& p = v.part();
  for (uint32_t i = 0; i < scene.materials.size(); ++i) {
    const Material& mat = *scene.materials[i];
    if (mat.name != name) continue;
    if (mat.isDielectric && !p.closed)
      raiseInputError("part '" + p.name + "': found dielectric material '" + name +
                      "' for a part that is not a closed, outward-oriented solid, expected a closed solid");
    std::fill(p.triangleMaterial.begin(), p.triangleMaterial.end(), i);
    v.scene->geometryEdited();
    v.scene->recordEdit("parts." + p.name + ".material", name);
    return;
  }
  raiseInputError("part '" + p.name + "': found material '" + name + "', expected one of the scene's materials");
}

// A rigid move: rotation (degrees about x, then y, then z) about `about` (default: the part's
// bounding-box centre), then translation.
void movePart(const PartView& v, const py::object& translate, const py::object& rotate, const py::object& about) {
  Part& p = v.part();
  const Vec3d t = translate.is_none() ? Vec3d{} : vecFromPython(translate, "part '" + p.name + "' translate_mm");
  const Vec3d r = rotate.is_none() ? Vec3d{} : vecFromPython(rotate, "part '" + p.name + "' rotate_deg");
  const Vec3d c = about.is_none() ? p.bounds().center() : vecFromPython(about, "part '" + p.name + "' about_mm");
  const Transform worldFromPart = Transform::translate(c + t) * Transform::rotateXYZDeg(r) * Transform::translate(-c);
  for (Vec3d& x : p.positions) x = worldFromPart.point(x);
  for (Vec3d& n : p.normals) n = normalize(worldFromPart.normal(n));
  v.scene->geometryEdited();
  v.scene->recordEdit("parts." + p.name + ".moved", "translate_mm " + vecText(t) + ", rotate_deg " + vecText(r) +
                                                        " about " + vecText(c) + " (and any moves before)");
}

void bindPart(py::module_& m) {
  py::class_<PartView>(m, "Part",
                       "A part of the scene: a triangle mesh in mm. Moving it or changing its material rebuilds the "
                       "BVH at the next run (the CAD is not read again).")
      .def_property_readonly("name", [](const PartView& v) { return v.part().name; })
      .def_property_readonly("triangles", [](const PartView& v) { return v.part().triangles.size(); })
      .def_property_readonly(
          "closed", [](const PartView& v) { return v.part().closed; }, "A closed, outward-oriented solid.")
      .def_property_readonly(
          "bounds_mm",
          [](const PartView& v) {
            const Bounds3d b = v.part().bounds();
            return py::make_tuple(vecToPython(b.lo), vecToPython(b.hi));
          },
          "((xmin, ymin, zmin), (xmax, ymax, zmax)), mm.")
      .def_property_readonly(
          "materials", [](const PartView& v) { return materialNames(v.scene->scene(), v.part()); },
          "Names of the materials its triangles have.")
      .def_property(
          "material",
          [](const PartView& v) -> py::object {
            const auto names = materialNames(v.scene->scene(), v.part());
            if (names.size() == 1) return py::str(*names.begin());
            return py::none();
          },
          &setPartMaterial,
          "Its material (None when its triangles have several); setting it gives every triangle that material.")
      .def("move", &movePart, py::arg("translate_mm") = py::none(), py::arg("rotate_deg") = py::none(),
           py::arg("about_mm") = py::none(),
           "Moves the part rigidly: rotates it by rotate_deg (about x, then y, then z) about about_mm (default: the "
           "centre "
           "of its bounds), then translates it by translate_mm.")
      .def("__repr__", [](const PartView& v) {
        return "Part('" + v.part().name + "', triangles=" + std::to_string(v.part().triangles.size()) + ")";
      });
  bindNamedViews<PartView>(m, "Parts", "The scene's parts by name (the first of that name).");
}

}  // namespace

void bindMaterials(py::module_& m) {
  bindMaterial(m);
  bindPart(m);
}

}  // namespace lampyris::python
