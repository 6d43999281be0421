#pragma once
// A small streaming JSON writer for the program's outputs (run.json, report.json, --json).
// Keys and strings are escaped; non-finite numbers are written as null.
#include <string>
#include <string_view>
#include <vector>

namespace lampyris {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double v);
  JsonWriter& value(long v);
  JsonWriter& value(int v) { return value(long(v)); }
  JsonWriter& value(unsigned long v) { return value(long(v)); }
  JsonWriter& value(bool b);
  JsonWriter& null();
  // key(k).value(v) in one call.
  template <typename T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }
  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void separator();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
  bool afterKey_ = false;
};

// s as a JSON string: quoted, with `"`, `\` and control characters escaped. Every JSON string
// the program writes goes through it, JsonWriter's keys and values too.
std::string jsonEscape(std::string_view s);

}  // namespace lampyris
