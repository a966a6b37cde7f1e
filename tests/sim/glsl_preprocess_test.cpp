// The GL-free half of shader management (src/sim/glsl_preprocess.*): include
// expansion and its line map, the #version and #define rules, driver log
// rewriting, path rules and the text checks. No context is needed.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sim/glsl_preprocess.hpp"

namespace marea::detail {
namespace {

// An in-memory shader tree.
struct Files {
  std::map<std::string, std::string> files;
  std::vector<std::string> reads;
  SourceReader reader() {
    return {.exists = [this](const std::string& p) { return files.count(p) > 0; },
            .read = [this](const std::string& p) -> Result<std::string> {
              reads.push_back(p);
              auto it = files.find(p);
              if (it == files.end()) return Error{"shader.file_missing", p + " missing"};
              if (auto v = validate_shader_text(it->second, p); !v) return v.error();
              return it->second;
            }};
  }
};

// Line `n` (1-based) of `text`.
std::string line_of(const std::string& text, int n) {
  size_t pos = 0;
  for (int i = 1; i < n; ++i) pos = text.find('\n', pos) + 1;
  return text.substr(pos, text.find('\n', pos) - pos);
}

TEST(GlslPreprocess, PrependsVersionThenDefinesInOrder) {
  Files fs;
  fs.files["a.frag"] = "void main() {}\n";
  auto r = assemble_glsl("a.frag", {"FOO", "BAR 2.0", "  BAZ   (1 + 2)  "}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->text, "#version 450 core\n#define FOO\n#define BAR 2.0\n#define BAZ (1 + 2)\nvoid main() {}\n");
  ASSERT_EQ(r->lines.size(), 5u);
  EXPECT_EQ(r->lines[0].file, -1);
  EXPECT_EQ(r->lines[3].file, -1);
  EXPECT_EQ(r->lines[4].file, 0);
  EXPECT_EQ(r->lines[4].line, 1);
  EXPECT_EQ(describe_line(*r, 5), "a.frag:1");
  EXPECT_EQ(describe_line(*r, 2), "<generated>:2");
}

TEST(GlslPreprocess, RejectsBadDefines) {
  Files fs;
  fs.files["a.frag"] = "void main() {}\n";
  for (const char* bad : {"", "1ABC", "A-B 1", "GL_FOO", "A\nB", "A 1\n#define B"}) {
    auto r = assemble_glsl("a.frag", {bad}, fs.reader());
    ASSERT_FALSE(r.ok()) << "accepted define '" << bad << "'";
    EXPECT_EQ(r.error().id, "shader.bad_define");
  }
}

TEST(GlslPreprocess, NestedIncludesMapEveryLineToItsFile) {
  Files fs;
  fs.files["lake/lake.frag"] = "// lake\n#include \"lake_common.glsl\"\nvoid main() {}\n";
  fs.files["lake/lake_common.glsl"] = "#include \"common/fresnel.glsl\"\nfloat lake_x;\n";
  fs.files["common/fresnel.glsl"] = "float f0;\nfloat f1;\n";
  auto r = assemble_glsl("lake/lake.frag", {"X 1"}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->files, (std::vector<std::string>{"lake/lake.frag", "lake/lake_common.glsl", "common/fresnel.glsl"}));
  // 1 #version, 2 #define, 3 "// lake", 4-5 fresnel, 6 lake_x, 7 main.
  EXPECT_EQ(line_of(r->text, 4), "float f0;");
  EXPECT_EQ(describe_line(*r, 3), "lake/lake.frag:1");
  EXPECT_EQ(describe_line(*r, 4), "common/fresnel.glsl:1");
  EXPECT_EQ(describe_line(*r, 5), "common/fresnel.glsl:2");
  EXPECT_EQ(describe_line(*r, 6), "lake/lake_common.glsl:2");
  EXPECT_EQ(describe_line(*r, 7), "lake/lake.frag:3");
  EXPECT_EQ(describe_line(*r, 8), "lake/lake.frag:4");  // one past the end ("unexpected end of file")
  EXPECT_EQ(r->lines.size(), 7u);
}

TEST(GlslPreprocess, IncludesResolveBesideTheFileFirstThenFromTheRoot) {
  Files fs;
  fs.files["a/main.frag"] = "#include \"util.glsl\"\n#include \"b/only_root.glsl\"\n";
  fs.files["a/util.glsl"] = "float beside;\n";
  fs.files["util.glsl"] = "float root;\n";
  fs.files["b/only_root.glsl"] = "float only_root;\n";
  std::vector<std::string> touched;
  auto r = assemble_glsl("a/main.frag", {}, fs.reader(), &touched);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NE(r->text.find("float beside;"), std::string::npos);
  EXPECT_EQ(r->text.find("float root;"), std::string::npos);
  EXPECT_NE(r->text.find("float only_root;"), std::string::npos);
  // Touched: the stage, each candidate looked at (a/b/only_root.glsl was absent).
  EXPECT_EQ(touched,
            (std::vector<std::string>{"a/main.frag", "a/util.glsl", "a/b/only_root.glsl", "b/only_root.glsl"}));
}

TEST(GlslPreprocess, ParentFolderIncludesStayInsideTheRoot) {
  Files fs;
  fs.files["lake/lake.frag"] = "#include \"../common/x.glsl\"\n";
  fs.files["common/x.glsl"] = "float x;\n";
  auto r = assemble_glsl("lake/lake.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->files[1], "common/x.glsl");

  fs.files["top.frag"] = "\n#include \"../outside.glsl\"\n";
  auto bad = assemble_glsl("top.frag", {}, fs.reader());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().id, "shader.bad_path");
  EXPECT_NE(bad.error().message.find("top.frag:2"), std::string::npos) << bad.error().message;
}

TEST(GlslPreprocess, MissingIncludeNamesTheSiteAndTheCandidates) {
  Files fs;
  fs.files["a/main.frag"] = "float x;\n\n  #  include   \"nope.glsl\"  // comment\n";
  std::vector<std::string> touched;
  auto r = assemble_glsl("a/main.frag", {}, fs.reader(), &touched);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "shader.include_missing");
  EXPECT_NE(r.error().message.find("a/main.frag:3"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("a/nope.glsl, nope.glsl"), std::string::npos) << r.error().message;
  // Both candidates are watched, so creating either triggers a hot reload.
  EXPECT_EQ(touched, (std::vector<std::string>{"a/main.frag", "a/nope.glsl", "nope.glsl"}));
}

TEST(GlslPreprocess, MalformedIncludes) {
  Files fs;
  for (const char* line :
       {"#include <x.glsl>", "#include x.glsl", "#include \"x.glsl", "#include \"\"", "#include \"x.glsl\" junk"}) {
    fs.files["m.frag"] = std::string(line) + "\n";
    auto r = assemble_glsl("m.frag", {}, fs.reader());
    ASSERT_FALSE(r.ok()) << line;
    EXPECT_EQ(r.error().id, "shader.include_malformed") << line << ": " << r.error().message;
    EXPECT_NE(r.error().message.find("m.frag:1"), std::string::npos);
  }
}

TEST(GlslPreprocess, CycleIsReportedWithTheWholeChain) {
  Files fs;
  fs.files["a.frag"] = "#include \"b.glsl\"\n";
  fs.files["b.glsl"] = "#include \"c.glsl\"\n";
  fs.files["c.glsl"] = "// back\n#include \"b.glsl\"\n";
  auto r = assemble_glsl("a.frag", {}, fs.reader());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "shader.include_cycle");
  EXPECT_NE(r.error().message.find("c.glsl:2: #include cycle: a.frag -> b.glsl -> c.glsl -> b.glsl"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(r.error().message.find("included from"), std::string::npos) << r.error().message;  // the chain says it

  fs.files["self.frag"] = "#include \"self.frag\"\n";
  auto self = assemble_glsl("self.frag", {}, fs.reader());
  ASSERT_FALSE(self.ok());
  EXPECT_EQ(self.error().id, "shader.include_cycle");
}

TEST(GlslPreprocess, IncludeNestingIsBounded) {
  // A chain of 40 distinct files (no cycle): refused past 32 levels.
  Files fs;
  fs.files["deep.frag"] = "#include \"d0.glsl\"\n";
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "d" + std::string.
  const auto name = [](int i) { return std::string("d").append(std::to_string(i)).append(".glsl"); };
  for (int i = 0; i < 40; ++i) fs.files[name(i)] = std::string("#include \"").append(name(i + 1)).append("\"\n");
  fs.files["d40.glsl"] = "float end;\n";
  auto r = assemble_glsl("deep.frag", {}, fs.reader());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "shader.include_too_deep");
  // deep.frag and d0..d30 are 32 open files: d30's include is refused.
  EXPECT_NE(r.error().message.find("d30.glsl:1: #include \"d31.glsl\""), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find("included from"), std::string::npos) << r.error().message;
  // 31 open files are fine.
  fs.files["d30.glsl"] = "float end;\n";
  EXPECT_TRUE(assemble_glsl("deep.frag", {}, fs.reader()).ok());
}

TEST(GlslPreprocess, EachFileIsIncludedOncePerStage) {
  Files fs;
  fs.files["d.frag"] = "#include \"l.glsl\"\n#include \"r.glsl\"\n#include \"s.glsl\"\n";
  fs.files["l.glsl"] = "#include \"s.glsl\"\n";
  fs.files["r.glsl"] = "#pragma once\n#include \"s.glsl\"\n";
  fs.files["s.glsl"] = "float shared_value;\n";
  auto r = assemble_glsl("d.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  const std::string& t = r->text;
  EXPECT_EQ(t.find("float shared_value;"), t.rfind("float shared_value;"));
  EXPECT_EQ(t.find("#pragma once"), std::string::npos);
}

TEST(GlslPreprocess, IncludesInsideCommentsAreNotExpanded) {
  Files fs;
  fs.files["c.frag"] = "// #include \"a.glsl\"\n/* start\n#include \"b.glsl\"\n end */ float x;\n";
  auto r = assemble_glsl("c.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->files.size(), 1u);
  EXPECT_EQ(describe_line(*r, 5), "c.frag:4");
}

TEST(GlslPreprocess, VersionLineRules) {
  Files fs;
  fs.files["ok.frag"] = "// header\n/* more */\n\n#version 450 core\nvoid main() {}\n";
  auto ok = assemble_glsl("ok.frag", {}, fs.reader());
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->text.find("#version"), ok->text.rfind("#version"));  // only the prelude's
  EXPECT_EQ(describe_line(*ok, 6), "ok.frag:5");                     // line numbers kept

  fs.files["plain.frag"] = "#version 450\nvoid main() {}\n";
  EXPECT_TRUE(assemble_glsl("plain.frag", {}, fs.reader()).ok());

  const std::map<std::string, std::string> bad = {
      {"late.frag", "float x;\n#version 450 core\n"},
      {"old.frag", "#version 330 core\n"},
      {"es.frag", "#version 450 es\n"},
      {"compat.frag", "#version 450 compatibility\n"},
      {"twice.frag", "#version 450\n#version 450\n"},
  };
  for (const auto& [name, text] : bad) {
    fs.files[name] = text;
    auto r = assemble_glsl(name, {}, fs.reader());
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.error().id, "shader.version_directive") << name;
  }
  fs.files["inc.frag"] = "#include \"v.glsl\"\n";
  fs.files["v.glsl"] = "#version 450\n";
  auto inc = assemble_glsl("inc.frag", {}, fs.reader());
  ASSERT_FALSE(inc.ok());
  EXPECT_EQ(inc.error().id, "shader.version_directive");
  EXPECT_NE(inc.error().message.find("v.glsl:1"), std::string::npos);
}

TEST(GlslPreprocess, CrlfAndByteOrderMarkAreAccepted) {
  Files fs;
  fs.files["w.frag"] = "\xEF\xBB\xBF#include \"x.glsl\"\r\nvoid main() {}\r\n";
  fs.files["x.glsl"] = "float x;\r\n";
  auto r = assemble_glsl("w.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->text, "#version 450 core\nfloat x;\nvoid main() {}\n");
  EXPECT_EQ(describe_line(*r, 3), "w.frag:2");
}

TEST(GlslPreprocess, ErrorsOfAnIncludedFileNameTheIncludeSite) {
  Files fs;
  fs.files["main.frag"] = "\n#include \"empty.glsl\"\n";
  fs.files["empty.glsl"] = "";
  auto r = assemble_glsl("main.frag", {}, fs.reader());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "shader.file_empty");
  EXPECT_NE(r.error().message.find("empty.glsl"), std::string::npos);
  EXPECT_NE(r.error().message.find("included from main.frag:2"), std::string::npos) << r.error().message;
}

TEST(GlslPreprocess, NestedIncludeErrorsNameTheWholeIncludePath) {
  Files fs;
  fs.files["a.frag"] = "\n\n#include \"b.glsl\"\n";
  fs.files["b.glsl"] = "#include \"c.glsl\"\n";
  fs.files["c.glsl"] = std::string("bad\0", 4);
  auto r = assemble_glsl("a.frag", {}, fs.reader());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "shader.file_not_text");
  EXPECT_NE(r.error().message.find("'c.glsl' is not text: NUL byte at line 1, byte offset 3 (included from b.glsl:1 <- "
                                   "a.frag:3)"),
            std::string::npos)
      << r.error().message;
}

TEST(GlslPreprocess, RewritesMesaNvidiaAndAmdLogs) {
  Files fs;
  fs.files["lake/lake.frag"] = "#include \"inc.glsl\"\nvoid main() { broken; }\n";
  fs.files["lake/inc.glsl"] = "float a;\nfloat b;\n";
  auto r = assemble_glsl("lake/lake.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok());
  // Assembled: 1 #version, 2 a, 3 b, 4 main.
  EXPECT_EQ(map_info_log("0:4(15): error: `broken' undeclared\n0:3(1): warning: unused\n", *r),
            "lake/lake.frag:2: error: `broken' undeclared\nlake/inc.glsl:2: warning: unused");
  EXPECT_EQ(map_info_log("0(4) : error C1008: undefined variable \"broken\"", *r),
            "lake/lake.frag:2: error C1008: undefined variable \"broken\"");
  EXPECT_EQ(map_info_log("ERROR: 0:2: 'x' : syntax error\nWARNING: 0:4: unused", *r),
            "lake/inc.glsl:1: error: 'x' : syntax error\nlake/lake.frag:2: warning: unused");
  // Lines without a location are kept; line 0 names the stage file.
  EXPECT_EQ(map_info_log("error: linking failed\r\n0:0(0): error: no main\n", *r),
            "error: linking failed\nlake/lake.frag: error: no main");
  EXPECT_EQ(map_info_log("", *r), "");
}

// Regressions from fuzz/fuzz_glsl_preprocess (docs/fuzzing.md): a line
// number past INT_MAX made std::stoi throw out of map_info_log (terminate),
// one near INT_MAX overflowed the "past the end" arithmetic, and
// std::regex_match recursed per character and overflowed the stack on a
// long log line.
TEST(GlslPreprocess, LogLinesWithHugeNumbersOrGreatLengthAreMappedSafely) {
  Files fs;
  fs.files["a.frag"] = "void main() { broken; }\n";
  auto r = assemble_glsl("a.frag", {}, fs.reader());
  ASSERT_TRUE(r.ok());
  // The fuzzer's input: an AMD-style line with a 10-digit line number.
  EXPECT_EQ(map_info_log("ERROR: 0:8888888883: bad", *r), "a.frag:2147483646: error: bad");  // saturated
  EXPECT_EQ(map_info_log("0:99999999999999999999(1): error: x", *r), "a.frag:2147483646: error: x");
  EXPECT_EQ(map_info_log("0(2147483647) : warning: y", *r), "a.frag:2147483646: warning: y");
  // 1 MiB on one line: kept as it is, no stack overflow.
  const std::string long_line = "0:2(1): error: " + std::string(1 << 20, 'x');
  const std::string mapped = map_info_log(long_line, *r);
  EXPECT_EQ(mapped.size(), long_line.size() - std::string("0:2(1)").size() + std::string("a.frag:1").size());
  EXPECT_TRUE(mapped.starts_with("a.frag:1: error: xxx"));
  const std::string unmatched(1 << 20, '0');
  EXPECT_EQ(map_info_log(unmatched, *r), unmatched);
}

TEST(GlslPreprocess, PathNormalisation) {
  EXPECT_EQ(*normalize_shader_path("a/./b/../c.glsl"), "a/c.glsl");
  EXPECT_EQ(*normalize_shader_path("a//b.frag"), "a/b.frag");
  for (const char* bad : {"", "  ", "/abs.frag", "../x.frag", "a/../../x.frag", "a\\b.frag", ".", "a/"}) {
    auto r = normalize_shader_path(bad);
    ASSERT_FALSE(r.ok()) << "accepted '" << bad << "'";
    EXPECT_EQ(r.error().id, "shader.bad_path");
  }
}

TEST(ShaderText, AcceptsUtf8CommentsAndRejectsEverythingElse) {
  EXPECT_TRUE(validate_shader_text("// Visualización de lagos — ∂h/∂t 🌊\nvoid main() {}\n", "ok").ok());
  EXPECT_TRUE(validate_shader_text("\xEF\xBB\xBF void main() {}\t\r\n\f\v", "bom").ok());

  const struct {
    std::string bytes;
    const char* id;
    const char* reason;
  } bad[] = {
      {"", "shader.file_empty", "0 bytes"},
      {" \n\t\r\n", "shader.file_empty", "only whitespace"},
      {"\xEF\xBB\xBF", "shader.file_empty", "only whitespace"},
      {std::string("a\nb\0c", 5), "shader.file_not_text", "NUL byte at line 2, byte offset 3"},
      {"x\x1b[31m", "shader.file_not_text", "control byte 0x1B at line 1"},
      {"caf\xE9\n", "shader.file_not_text", "invalid sequence at line 1, byte offset 3"},  // Latin-1
      {"\xC0\xAF", "shader.file_not_text", "invalid byte"},                                // overlong '/'
      {"\xE0\x80\xAF", "shader.file_not_text", "invalid code point"},                      // overlong, 3 bytes
      {"\xED\xA0\x80", "shader.file_not_text", "invalid code point"},                      // UTF-16 surrogate
      {"\xF4\x90\x80\x80", "shader.file_not_text", "invalid code point"},                  // above U+10FFFF
      {"ok \xE2\x82", "shader.file_not_text", "truncated sequence"},                       // cut mid-character
      {"\xE2\x28\xA1", "shader.file_not_text", "invalid sequence"},                        // bad continuation
      {std::string("\xFF\xFE/\0/\0", 6), "shader.file_not_text",
       "invalid byte at line 1, byte offset 0"},  // UTF-16 text
  };
  for (const auto& b : bad) {
    auto r = validate_shader_text(b.bytes, "f.frag");
    ASSERT_FALSE(r.ok()) << b.reason;
    EXPECT_EQ(r.error().id, b.id) << r.error().message;
    EXPECT_NE(r.error().message.find(b.reason), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("f.frag"), std::string::npos);
  }
}

}  // namespace
}  // namespace marea::detail
