#pragma once
// The live views of a Scene's elements (see named_views.h).
#include "named_views.h"

namespace lampyris::python {

struct SourceView : ElementView {
  [[nodiscard]] Source& source() const { return scene->scene().sources[index]; }
  void record(const std::string& key, const std::string& value) const {
    scene->recordEdit("sources." + source().name + "." + key, value);
  }
};
struct MaterialView : ElementView {
  [[nodiscard]] Material& material() const { return *scene->scene().materials[index]; }
};
struct PartView : ElementView {
  [[nodiscard]] Part& part() const { return scene->scene().parts[index]; }
};
struct TraceView {
  std::shared_ptr<ApiScene> scene;
  [[nodiscard]] TraceSettings& settings() const { return scene->scene().trace; }
};

}  // namespace lampyris::python
