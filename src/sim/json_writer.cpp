// json_writer.cpp -- see json_writer.hpp.
#include "json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace marea::detail {

std::string json_escape(const std::string& s) {
  std::string o = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\r':
        o += "\\r";
        break;
      case '\t':
        o += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          o += buf;
        } else {
          o += ch;
        }
    }
  }
  return o + "\"";
}

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::key_prefix(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    newline();
  }
  if (key) {
    out_ += json_escape(key);
    out_ += ": ";
  }
}

JsonWriter& JsonWriter::begin_object(const char* key) {
  key_prefix(key);
  out_ += "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "}";
  if (first_.empty()) out_ += "\n";
  return *this;
}
JsonWriter& JsonWriter::begin_array(const char* key) {
  key_prefix(key);
  out_ += "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "]";
  return *this;
}
JsonWriter& JsonWriter::value(const char* key, const std::string& v) {
  key_prefix(key);
  out_ += json_escape(v);
  return *this;
}
JsonWriter& JsonWriter::value(const char* key, double v) {
  key_prefix(key);
  if (!std::isfinite(v)) {
    out_ += "null";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    out_ += buf;
  }
  return *this;
}
JsonWriter& JsonWriter::value(const char* key, long long v) {
  key_prefix(key);
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::value(const char* key, bool v) {
  key_prefix(key);
  out_ += v ? "true" : "false";
  return *this;
}

}  // namespace marea::detail
