#pragma once
// A read-only mapping from names to live views of a scene's sources, materials or parts
// (scene.sources["led1"]): indexing by name, len, iteration over names, keys/values/items.
// A view holds the scene and an index, so it stays valid and sees every later edit.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "api_scene.h"

namespace lampyris::python {

namespace py = pybind11;

struct ElementView {
  std::shared_ptr<ApiScene> scene;
  size_t index = 0;
};

template <typename View>
struct NamedViews {
  std::shared_ptr<ApiScene> scene;
  std::function<std::vector<std::string>(Scene&)> names;

  [[nodiscard]] View at(const std::string& name) const {
    const std::vector<std::string> all = names(scene->scene());
    for (size_t i = 0; i < all.size(); ++i)
      if (all[i] == name) return View{{scene, i}};
    std::string list;
    for (const auto& n : all) list += (list.empty() ? "" : ", ") + n;
    throw py::key_error("found no '" + name + "', expected one of " + list);
  }
};

template <typename View>
void bindNamedViews(py::module_& m, const char* pythonName, const char* doc) {
  using Views = NamedViews<View>;
  py::class_<Views>(m, pythonName, doc)
      .def("__getitem__", &Views::at, py::arg("name"))
      .def("__len__", [](const Views& v) { return v.names(v.scene->scene()).size(); })
      .def("__contains__",
           [](const Views& v, const std::string& n) {
             const auto all = v.names(v.scene->scene());
             return std::find(all.begin(), all.end(), n) != all.end();
           })
      .def("__iter__", [](const Views& v) { return py::iter(py::cast(v.names(v.scene->scene()))); })
      .def("keys", [](const Views& v) { return v.names(v.scene->scene()); })
      .def("values",
           [](const Views& v) {
             std::vector<View> out;
             for (size_t i = 0; i < v.names(v.scene->scene()).size(); ++i) out.push_back(View{{v.scene, i}});
             return out;
           })
      .def("items",
           [](const Views& v) {
             std::vector<std::pair<std::string, View>> out;
             const auto all = v.names(v.scene->scene());
             for (size_t i = 0; i < all.size(); ++i) out.emplace_back(all[i], View{{v.scene, i}});
             return out;
           })
      .def("__repr__", [pythonName](const Views& v) {
        std::string list;
        for (const auto& n : v.names(v.scene->scene())) list += (list.empty() ? "'" : ", '") + n + "'";
        return std::string(pythonName) + "([" + list + "])";
      });
}

}  // namespace lampyris::python
