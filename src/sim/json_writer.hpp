// json_writer.hpp (internal) -- a minimal streaming JSON writer for the bake
// sidecar: objects, arrays, strings (escaped per RFC 8259), finite numbers
// (non-finite ones are written as null, which JSON requires).
#pragma once

#include <string>
#include <vector>

namespace marea::detail {

class JsonWriter {
 public:
  JsonWriter& begin_object(const char* key = nullptr);
  JsonWriter& end_object();
  JsonWriter& begin_array(const char* key = nullptr);
  JsonWriter& end_array();
  JsonWriter& value(const char* key, const std::string& v);
  JsonWriter& value(const char* key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& value(const char* key, double v);
  JsonWriter& value(const char* key, long long v);
  JsonWriter& value(const char* key, int v) { return value(key, static_cast<long long>(v)); }
  JsonWriter& value(const char* key, bool v);
  const std::string& str() const { return out_; }

 private:
  void key_prefix(const char* key);
  void newline();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
};

std::string json_escape(const std::string& s);

}  // namespace marea::detail
