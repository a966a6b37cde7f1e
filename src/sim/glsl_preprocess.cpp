#include "glsl_preprocess.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

namespace marea::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool is_identifier(std::string_view s) {
  if (s.empty()) return false;
  const auto ok_first = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!ok_first(s.front())) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) { return ok_first(c) || (c >= '0' && c <= '9'); });
}

// Blanks out the comments of `line` (same length, so columns still match the
// raw line), carrying the open /* ... */ state across lines in `in_block`.
std::string code_part(std::string_view line, bool& in_block) {
  std::string out(line);
  for (size_t i = 0; i < out.size(); ++i) {
    if (in_block) {
      if (out[i] == '*' && i + 1 < out.size() && out[i + 1] == '/') {
        out[i] = out[i + 1] = ' ';
        ++i;
        in_block = false;
      } else {
        out[i] = ' ';
      }
    } else if (out[i] == '/' && i + 1 < out.size() && out[i + 1] == '/') {
      std::fill(out.begin() + static_cast<std::ptrdiff_t>(i), out.end(), ' ');
      break;
    } else if (out[i] == '/' && i + 1 < out.size() && out[i + 1] == '*') {
      out[i] = out[i + 1] = ' ';
      ++i;
      in_block = true;
    }
  }
  return out;
}

// "450" or "450 core", any blanks between.
bool is_version_450_core(std::string_view rest) {
  if (!rest.starts_with("450")) return false;
  rest = trim(rest.substr(3));
  return rest.empty() || rest == "core";
}

// Built with append: GCC 12 warns falsely (-Wrestrict, PR 105651) on "'" + std::string.
std::string single_quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.append("'").append(s).append("'");
  return out;
}

std::string at(const std::string& file, int line) { return file + ":" + std::to_string(line); }

// Nesting limit for #include: far beyond any real shader, it bounds the
// recursion when a generated tree of includes chains thousands of files.
constexpr size_t kMaxIncludeDepth = 32;

class Assembler {
 public:
  Assembler(const SourceReader& reader, std::vector<std::string>* touched) : reader_(reader), touched_(touched) {}

  Result<AssembledSource> run(const std::string& stage_path, const std::vector<std::string>& defines) {
    // The prelude: #version, then one #define per entry, as generated lines.
    emit("#version 450 core", -1, 1);
    int generated_line = 2;
    for (const std::string& d : defines) {
      const std::string_view def = trim(d);
      const size_t split = def.find_first_of(" \t");
      const std::string_view name = def.substr(0, split);
      const std::string_view value = split == std::string_view::npos ? std::string_view{} : trim(def.substr(split));
      if (!is_identifier(name) || def.find_first_of("\r\n") != std::string_view::npos || name.starts_with("GL_"))
        return Error{"shader.bad_define", "define " + single_quoted(d) +
                                              " is not \"NAME\" or \"NAME VALUE\" (NAME an identifier not starting "
                                              "with GL_, all on one line)"};
      std::string line = "#define ";
      line.append(name);
      if (!value.empty()) line.append(" ").append(value);
      emit(line, -1, generated_line++);
    }
    auto normalized = normalize_shader_path(stage_path);
    if (!normalized) return normalized.error();
    if (touched_) touched_->push_back(*normalized);
    if (auto r = expand(*normalized, true); !r) return r.error();
    return std::move(out_);
  }

 private:
  void emit(std::string_view line, int file, int line_number) {
    out_.text.append(line);
    out_.text.push_back('\n');
    out_.lines.push_back({file, line_number});
  }

  Result<void> expand(const std::string& path, bool is_stage) {
    auto text = reader_.read(path);
    if (!text) return text.error();
    std::string_view src = *text;
    if (src.starts_with("\xEF\xBB\xBF")) src.remove_prefix(3);  // UTF-8 byte order mark

    const int file = static_cast<int>(out_.files.size());
    out_.files.push_back(path);
    stack_.push_back(path);
    expanded_.insert(path);

    bool in_block = false;
    bool seen_code = false;  // anything but comments and blank lines so far (for the #version rule)
    int line_number = 0;
    size_t pos = 0;
    while (pos < src.size()) {
      size_t end = src.find('\n', pos);
      if (end == std::string_view::npos) end = src.size();
      std::string_view raw = src.substr(pos, end - pos);
      pos = end + 1;
      ++line_number;
      if (raw.ends_with('\r')) raw.remove_suffix(1);

      const std::string code = code_part(raw, in_block);
      const std::string_view body = trim(code);
      if (!body.starts_with('#')) {
        emit(raw, file, line_number);
        seen_code |= !body.empty();
        continue;
      }
      // A directive: "#", optional blanks, a name.
      std::string_view rest = trim(body.substr(1));
      const size_t name_end = std::min(rest.find_first_of(" \t"), rest.size());
      const std::string_view directive = rest.substr(0, name_end);
      rest = trim(rest.substr(name_end));
      const std::string here = at(path, line_number);

      if (directive == "include") {
        // The path is taken from the raw line (a "//" inside it is not a comment).
        const size_t hash = code.find('#');
        const size_t open = raw.find('"', hash);
        const size_t close = open == std::string_view::npos ? open : raw.find('"', open + 1);
        if (open == std::string_view::npos || close == std::string_view::npos || close == open + 1 ||
            !trim(std::string_view(code).substr(close + 1)).empty())
          return Error{"shader.include_malformed",
                       here + ": malformed #include (expected #include \"relative/path.glsl\"): " + std::string(raw)};
        const std::string_view target = raw.substr(open + 1, close - open - 1);
        auto included = include(path, target, here);
        if (!included) return included.error();
        seen_code = true;
        continue;
      }
      if (directive == "version") {
        const bool accepted = is_version_450_core(rest);
        if (!is_stage || seen_code || !accepted)
          return Error{"shader.version_directive",
                       here + ": '#" + std::string(body.substr(1)) +
                           "': the library prepends '#version 450 core'; a stage file may only start with "
                           "'#version 450 [core]' (before any other code), an include may not have one"};
        emit("", file, line_number);  // dropped: the prelude has it
        seen_code = true;
        continue;
      }
      if (directive == "pragma" && rest == "once") {
        emit("", file, line_number);  // every file is included once anyway
        continue;
      }
      emit(raw, file, line_number);
      seen_code = true;
    }
    stack_.pop_back();
    return {};
  }

  Result<void> include(const std::string& from, std::string_view target, const std::string& here) {
    // Candidates: beside the including file, then from the shaders root.
    // A candidate that would leave the root (a "../" too many from the
    // folder, or from the root itself) is skipped; if none is left, that is the error.
    std::vector<std::string> candidates;
    std::optional<Error> path_error;
    const std::string folder = std::filesystem::path(from).parent_path().generic_string();
    for (const std::string& raw :
         {folder.empty() ? std::string() : folder + "/" + std::string(target), std::string(target)}) {
      if (raw.empty()) continue;
      auto n = normalize_shader_path(raw);
      if (!n) {
        path_error = n.error();
        continue;
      }
      if (std::find(candidates.begin(), candidates.end(), *n) == candidates.end()) candidates.push_back(*n);
    }
    if (candidates.empty())
      return Error{"shader.bad_path", here + ": #include \"" + std::string(target) +
                                          "\": " + (path_error ? path_error->message : std::string("no usable path"))};
    std::string found;
    for (const std::string& c : candidates) {
      if (touched_) touched_->push_back(c);
      if (reader_.exists(c)) {
        found = c;
        break;
      }
    }
    if (found.empty()) {
      std::string looked;
      for (const std::string& c : candidates) looked += (looked.empty() ? "" : ", ") + c;
      return Error{"shader.include_missing",
                   here + ": #include \"" + std::string(target) + "\": no such file (looked for " + looked + ")"};
    }
    if (std::find(stack_.begin(), stack_.end(), found) != stack_.end()) {
      std::string chain;
      for (const std::string& s : stack_) chain += s + " -> ";
      return Error{"shader.include_cycle", here + ": #include cycle: " + chain + found};
    }
    if (expanded_.count(found)) return {};  // already included once in this stage
    if (stack_.size() >= kMaxIncludeDepth)
      return Error{"shader.include_too_deep", here + ": #include \"" + std::string(target) +
                                                  "\": includes nest deeper than " + std::to_string(kMaxIncludeDepth) +
                                                  " files"};
    auto r = expand(found, false);
    if (!r) {
      Error e = r.error();
      // Name where the failing include came from, innermost first:
      // "(included from b.glsl:2 <- a.frag:3)". A cycle's message already
      // holds the chain, and a too-deep one would only repeat it.
      if (e.id != "shader.include_cycle" && e.id != "shader.include_too_deep" &&
          e.message.find(here) == std::string::npos) {
        if (e.message.ends_with(")") && e.message.find(" (included from ") != std::string::npos)
          e.message.insert(e.message.size() - 1, " <- " + here);
        else
          e.message += " (included from " + here + ")";
      }
      return e;
    }
    return {};
  }

  const SourceReader& reader_;
  std::vector<std::string>* touched_;
  AssembledSource out_;
  std::vector<std::string> stack_;
  std::set<std::string> expanded_;
};

}  // namespace

Result<std::string> normalize_shader_path(std::string_view path) {
  if (trim(path).empty()) return Error{"shader.bad_path", "empty shader path"};
  if (path.find('\\') != std::string_view::npos)
    return Error{"shader.bad_path", single_quoted(path) + ": use '/' as the separator in shader paths"};
  const std::filesystem::path p(path);
  if (p.is_absolute() || path.front() == '/')
    return Error{"shader.bad_path", single_quoted(path) + ": shader paths are relative to the shaders root"};
  const std::string n = p.lexically_normal().generic_string();
  if (n == ".." || n.starts_with("../") || n == "." || n.empty() || n.back() == '/')
    return Error{"shader.bad_path", single_quoted(path) + ": the path leaves the shaders root or names no file"};
  return n;
}

Result<AssembledSource> assemble_glsl(const std::string& stage_path, const std::vector<std::string>& defines,
                                      const SourceReader& reader, std::vector<std::string>* touched) {
  return Assembler(reader, touched).run(stage_path, defines);
}

std::string describe_line(const AssembledSource& source, int line) {
  if (source.lines.empty()) return source.files.empty() ? "<shader>" : source.files[0];
  if (line < 1) return source.files.empty() ? "<shader>" : source.files[0];
  // Drivers sometimes point one past the end ("unexpected end of file").
  // 64-bit: a log may claim any line up to INT_MAX, past the end by as much.
  const size_t index = std::min(static_cast<size_t>(line - 1), source.lines.size() - 1);
  const LineOrigin& o = source.lines[index];
  const long long origin = o.line + (static_cast<long long>(line) - 1 - static_cast<long long>(index));
  if (o.file < 0) return "<generated>:" + std::to_string(origin);
  return source.files[static_cast<size_t>(o.file)] + ":" + std::to_string(origin);
}

namespace {

// A tiny cursor over one log line for the three driver formats below.
// (Hand-written rather than std::regex: libstdc++'s regex matcher recurses
// per character and overflows the stack on a long line, and std::stoi threw
// on a line number past INT_MAX; both found by fuzz/fuzz_glsl_preprocess.)
struct LogCursor {
  std::string_view s;
  size_t i = 0;
  void blanks() {
    while (i < s.size() && is_space(s[i])) ++i;
  }
  bool lit(std::string_view t) {
    if (s.substr(i).starts_with(t)) {
      i += t.size();
      return true;
    }
    return false;
  }
  // One or more digits; the value saturates at INT_MAX (describe_line clamps).
  bool number(int* out = nullptr) {
    const size_t start = i;
    long long v = 0;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) v = std::min<long long>(v * 10 + (s[i] - '0'), INT_MAX);
    if (out) *out = static_cast<int>(v);
    return i > start;
  }
  std::string_view rest() {
    blanks();
    return s.substr(i);
  }
};

// Mesa "0:12(3): msg", NVIDIA "0(12) : msg": the line number and the message.
bool match_mesa_or_nvidia(std::string_view line, int& number, std::string_view& message) {
  for (const bool nvidia : {false, true}) {
    LogCursor c{line};
    c.blanks();
    if (!c.number()) continue;
    bool ok = false;
    if (!nvidia)
      ok = c.lit(":") && c.number(&number) && c.lit("(") && c.number() && c.lit("):");
    else if (c.lit("(") && c.number(&number) && c.lit(")")) {
      c.blanks();
      ok = c.lit(":");
    }
    if (!ok) continue;
    message = c.rest();
    return true;
  }
  return false;
}

// AMD/Intel on Windows "ERROR: 0:12: msg" / "WARNING: 0:12: msg".
bool match_amd(std::string_view line, bool& error, int& number, std::string_view& message) {
  LogCursor c{line};
  c.blanks();
  error = c.lit("ERROR:");
  if (!error && !c.lit("WARNING:")) return false;
  c.blanks();
  if (!(c.number() && c.lit(":") && c.number(&number) && c.lit(":"))) return false;
  message = c.rest();
  return true;
}

}  // namespace

std::string map_info_log(std::string_view log, const AssembledSource& source) {
  std::string out;
  size_t pos = 0;
  while (pos < log.size()) {
    size_t end = log.find('\n', pos);
    if (end == std::string_view::npos) end = log.size();
    std::string_view line = log.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    int number = 0;
    bool error = false;
    std::string_view message;
    if (match_mesa_or_nvidia(line, number, message)) {
      out.append(describe_line(source, number)).append(": ").append(message);
    } else if (match_amd(line, error, number, message)) {
      out.append(describe_line(source, number)).append(error ? ": error: " : ": warning: ").append(message);
    } else {
      out.append(line);
    }
    out += '\n';
  }
  if (!out.empty()) out.pop_back();
  return out;
}

Result<void> validate_shader_text(std::string_view bytes, std::string_view name) {
  if (bytes.empty()) return Error{"shader.file_empty", single_quoted(name) + " is empty (0 bytes)"};
  std::string_view s = bytes;
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  int line = 1;
  const auto where = [&](size_t i) {
    return " at line " + std::to_string(line) + ", byte offset " + std::to_string(i + (bytes.size() - s.size()));
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == 0) return Error{"shader.file_not_text", single_quoted(name) + " is not text: NUL byte" + where(i)};
    if (c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      return Error{"shader.file_not_text", single_quoted(name) + " is not text: control byte " + hex + where(i)};
    }
    if (c < 0x80) continue;
    // UTF-8 (RFC 3629): lead byte, continuation count, no overlongs, no
    // surrogates, nothing above U+10FFFF.
    int extra = 0;
    unsigned cp = 0;
    if (c >= 0xC2 && c <= 0xDF)
      extra = 1, cp = c & 0x1Fu;
    else if (c >= 0xE0 && c <= 0xEF)
      extra = 2, cp = c & 0x0Fu;
    else if (c >= 0xF0 && c <= 0xF4)
      extra = 3, cp = c & 0x07u;
    else
      return Error{"shader.file_not_text", single_quoted(name) + " is not UTF-8 text: invalid byte" + where(i)};
    for (int k = 1; k <= extra; ++k) {
      if (i + static_cast<size_t>(k) >= s.size())
        return Error{"shader.file_not_text", single_quoted(name) + " is not UTF-8 text: truncated sequence" + where(i)};
      const auto cc = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if ((cc & 0xC0u) != 0x80u)
        return Error{"shader.file_not_text", single_quoted(name) + " is not UTF-8 text: invalid sequence" + where(i)};
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    const bool overlong = (extra == 2 && cp < 0x800) || (extra == 3 && cp < 0x10000);
    if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
      return Error{"shader.file_not_text", single_quoted(name) + " is not UTF-8 text: invalid code point" + where(i)};
    i += static_cast<size_t>(extra);
  }
  if (trim(s).empty())
    return Error{"shader.file_empty",
                 single_quoted(name) + " contains only whitespace (" + std::to_string(bytes.size()) + " bytes)"};
  return {};
}

}  // namespace marea::detail
