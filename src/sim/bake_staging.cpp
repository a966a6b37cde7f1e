// bake_staging.cpp -- staging, resume, commit and verification of bakes
// (the layout and the order of the commit are in bake_staging.hpp).
#include "bake_staging.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <set>
#include <system_error>

#include "logged_error.hpp"
#include "marea/output_file.hpp"

namespace marea {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* kStaging = ".bake-partial";
constexpr const char* kManifest = "bake.json";

std::optional<std::vector<unsigned char>> read_all(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return std::nullopt;
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) return std::nullopt;
  return bytes;
}

std::optional<ordered_json> read_json(const fs::path& p) {
  const auto bytes = read_all(p);
  if (!bytes) return std::nullopt;
  ordered_json j = ordered_json::parse(bytes->begin(), bytes->end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

std::string hex32(uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

ordered_json to_json(const BakeFile& f) {
  return ordered_json{{"name", f.name}, {"bytes", f.bytes}, {"crc32", hex32(f.crc32)}};
}

// A manifest entry read back; nullopt unless every field has its type.
std::optional<BakeFile> file_from_json(const ordered_json& j) {
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || !j.contains("bytes") ||
      !j["bytes"].is_number_unsigned() || !j.contains("crc32") || !j["crc32"].is_string())
    return std::nullopt;
  BakeFile f;
  f.name = j["name"].get<std::string>();
  f.bytes = j["bytes"].get<uint64_t>();
  const std::string crc = j["crc32"].get<std::string>();
  char* end = nullptr;
  f.crc32 = static_cast<uint32_t>(std::strtoul(crc.c_str(), &end, 16));
  // A name with a separator could point outside the directory: refuse it.
  if (crc.size() != 8 || *end != '\0' || f.name.empty() || f.name.find('/') != std::string::npos ||
      f.name.find('\\') != std::string::npos || f.name == "." || f.name == "..")
    return std::nullopt;
  return f;
}

// The file list of a bake.json; nullopt when it has none that parses.
std::optional<std::vector<BakeFile>> manifest_of(const ordered_json& j) {
  if (!j.is_object() || !j.contains("manifest") || !j["manifest"].is_array()) return std::nullopt;
  std::vector<BakeFile> files;
  for (const auto& e : j["manifest"]) {
    auto f = file_from_json(e);
    if (!f) return std::nullopt;
    files.push_back(*f);
  }
  return files;
}

bool file_matches(const fs::path& p, const BakeFile& f) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) != f.bytes || ec) return false;
  const auto bytes = read_all(p);
  return bytes && bytes->size() == f.bytes && crc32(*bytes) == f.crc32;
}

std::string frame_record_name(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame.%06d.json", frame);
  return buf;
}

}  // namespace

namespace detail {

bool is_bake_file_name(const std::string& name) {
  static const std::regex re(R"(^(height|displacement|slope|jacobian)\.c[0-9]+\.[0-9]{4,}\.(exr|npy)$)");
  return name == kManifest || std::regex_match(name, re);
}

Result<BakeStaging> BakeStaging::open(const std::string& dir, const std::string& params_text, bool overwrite,
                                      bool resume, const Logger& log,
                                      const StagingLayout& layout) {
  const StagingLayout& L = layout;
  if (dir.empty()) return logged_error(log, "bake.output_dir", std::string(L.what) + ": no output directory given");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return logged_error(log, "bake.output_dir", std::string(L.what) + ": cannot create output directory " + dir + ": " + ec.message());
  if (!fs::is_directory(dir, ec))
    return logged_error(log, "bake.output_dir", std::string(L.what) + ": output path " + dir + " is not a directory");
  BakeStaging s;
  s.dir_ = dir;
  s.staging_ = (fs::path(dir) / L.staging).string();
  s.log_ = log;
  s.layout_ = layout;
  const fs::path manifest = fs::path(dir) / L.manifest;
  // bake.json must be replaceable (not a symlink, a directory, ...) and the
  // directory writable: checked now, not after the frames.
  if (auto ok = check_output_path(manifest.string(), {}, log); !ok)
    return logged_error(log, "bake.output_dir", std::string(L.what) + ": output directory " + dir + ": " + ok.error().message);

  const bool has_staging = fs::exists(s.staging_, ec);
  if (has_staging && !fs::is_directory(s.staging_, ec))
    return logged_error(log, "bake.output_dir", std::string(L.what) + ": " + s.staging_ + " is not a directory");
  if (resume && !has_staging)
    return logged_error(log, "bake.resume", std::string(L.what) + ": nothing to resume in " + dir + " (no interrupted " + std::string(L.noun) + " there)");
  if (has_staging && !resume && !overwrite)
    return logged_error(log, "bake.not_empty",
                        std::string(L.what) + ": " + dir + " holds an interrupted " + std::string(L.noun) + " (" + std::string(L.staging) +
                            "/): --resume continues it, --overwrite starts again");

  // What DIR holds besides the staging directory.
  std::vector<std::string> present;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != L.staging) present.push_back(e.path().filename().string());
  std::sort(present.begin(), present.end());
  if (!present.empty() && !overwrite && !has_staging)
    return logged_error(log, "bake.not_empty",
                        std::string(L.what) + ": " + dir + " is not empty (it holds " + present.front() +
                            (present.size() > 1 ? " and " + std::to_string(present.size() - 1) + " more" : "") +
                            "): give an empty or new directory, or --overwrite to replace the " + std::string(L.noun) + " it holds (only the files its " +
                            std::string(L.manifest) + " lists are removed)");

  // Which present files belong to a bake: the manifest's, and the previous
  // manifest of a commit that was interrupted.
  std::set<std::string> owned;
  for (const fs::path& m : {manifest, fs::path(s.staging_) / "previous.json"}) {
    if (!fs::exists(m, ec)) continue;
    const auto j = read_json(m);
    const auto files = j ? manifest_of(*j) : std::nullopt;
    if (!files)
      return logged_error(log, "bake.not_empty",
                          std::string(L.what) + ": cannot tell which files in " + dir + " belong to its " + std::string(L.noun) + ": " + m.string() +
                              " has no readable manifest (written by an older marea?); remove them by hand");
    for (const BakeFile& f : *files) owned.insert(f.name);
  }
  if (overwrite || has_staging) {
    for (const std::string& name : present) {
      if (L.is_unit_file(name) && name != L.manifest && !owned.count(name))
        return logged_error(log, "bake.not_empty",
                            std::string(L.what) + ": the " + std::string(L.noun) + " would replace " + (fs::path(dir) / name).string() +
                                ", which no " + std::string(L.noun) + " manifest in " + dir + " lists; move it away first");
    }
  }

  const fs::path params = fs::path(s.staging_) / "params.json";
  if (has_staging && resume) {
    const auto old = read_all(params);
    if (!old || std::string(old->begin(), old->end()) != params_text)
      return logged_error(log, "bake.resume",
                          std::string(L.what) + ": the interrupted " + std::string(L.noun) + " in " + dir + " was made with other parameters (see " +
                              params.string() + "); --overwrite starts again");
    // Frames 0, 1, ... whose record and files verify (in staging, or already
    // moved into DIR by an interrupted commit).
    for (int frame = 0;; ++frame) {
      const auto j = read_json(fs::path(s.staging_) / frame_record_name(frame));
      if (!j || !j->is_object() || !j->contains("files") || !(*j)["files"].is_array() || !j->contains("hs_m") ||
          !(*j)["hs_m"].is_number() || !j->contains("mss") || !(*j)["mss"].is_number())
        break;
      FrameRecord r;
      r.frame = frame;
      r.hs_m = (*j)["hs_m"].get<double>();
      r.mss = (*j)["mss"].get<double>();
      bool ok = true;
      for (const auto& e : (*j)["files"]) {
        const auto f = file_from_json(e);
        ok = f && (file_matches(fs::path(s.staging_) / f->name, *f) || file_matches(fs::path(dir) / f->name, *f));
        if (!ok) break;
        r.files.push_back(*f);
      }
      if (!ok) break;
      s.done_.push_back(std::move(r));
    }
    log.info("bake.resume", std::string(L.what) + ": resuming " + dir + " after " + std::to_string(s.done_.size()) + " complete frames");
    return s;
  }
  if (has_staging) {
    // --overwrite of an interrupted bake: remove what it staged (its frame
    // records name its files), keep previous.json so this bake's commit
    // still removes the files of the bake before.
    for (const auto& e : fs::directory_iterator(s.staging_, ec)) {
      const std::string name = e.path().filename().string();
      if (L.is_unit_file(name) || name == "params.json" || std::regex_match(name, std::regex(R"(frame\.[0-9]+\.json)")) ||
          name.find(".tmp-") != std::string::npos)
        fs::remove(e.path(), ec);
    }
  }
  fs::create_directories(s.staging_, ec);
  if (ec) return logged_error(log, "bake.output_dir", std::string(L.what) + ": cannot create " + s.staging_ + ": " + ec.message());
  if (auto ok = write_file_atomic(params.string(), params_text, {}, log); !ok) return ok.error();
  return s;
}

Result<BakeFile> BakeStaging::write(const std::string& name, const std::vector<unsigned char>& bytes) const {
  if (auto ok = write_file_atomic((fs::path(staging_) / name).string(), bytes, {}, log_); !ok) return ok.error();
  return BakeFile{name, bytes.size(), crc32(bytes)};
}

Result<void> BakeStaging::frame_done(const FrameRecord& r) {
  ordered_json j{{"frame", r.frame}, {"hs_m", r.hs_m}, {"mss", r.mss}, {"files", ordered_json::array()}};
  for (const BakeFile& f : r.files) j["files"].push_back(to_json(f));
  if (auto ok = write_file_atomic((fs::path(staging_) / frame_record_name(r.frame)).string(), j.dump(1), {}, log_);
      !ok)
    return ok.error();
  done_.push_back(r);
  return {};
}

Result<void> BakeStaging::commit(const std::vector<BakeFile>& files, ordered_json manifest_json) const {
  const StagingLayout& L = layout_;
  manifest_json["complete"] = true;
  manifest_json["manifest"] = ordered_json::array();
  for (const BakeFile& f : files) manifest_json["manifest"].push_back(to_json(f));
  std::error_code ec;
  const fs::path out(dir_), stage(staging_);
  const fs::path manifest = out / L.manifest, previous = stage / "previous.json";
  auto fail = [&](const std::string& what) {
    return logged_error(log_, "bake.write_failed", std::string(L.what) + ": commit into " + dir_ + ": " + what);
  };
  // 1. The bake being replaced stops claiming completeness.
  if (fs::exists(manifest, ec) && !fs::exists(previous, ec)) {
    fs::rename(manifest, previous, ec);
    if (ec) return fail("cannot move " + manifest.string() + " aside: " + ec.message());
  } else if (fs::exists(manifest, ec)) {
    fs::remove(manifest, ec);  // previous.json already holds the older list
  }
  // 2. Its files that this bake does not replace.
  std::set<std::string> replaced;
  for (const BakeFile& f : files) replaced.insert(f.name);
  if (fs::exists(previous, ec)) {
    const auto j = read_json(previous);
    const auto old = j ? manifest_of(*j) : std::nullopt;
    if (!old) return fail(previous.string() + " is unreadable");
    for (const BakeFile& f : *old)
      if (!replaced.count(f.name)) fs::remove(out / f.name, ec);
  }
  // 3. The staged files into place (or already there from an interrupted commit).
  for (const BakeFile& f : files) {
    const fs::path from = stage / f.name, to = out / f.name;
    if (fs::exists(from, ec)) {
      fs::rename(from, to, ec);
      if (ec) return fail("cannot move " + from.string() + " to " + to.string() + ": " + ec.message());
    } else if (!file_matches(to, f)) {
      return fail(f.name + " is neither staged nor in place");
    }
  }
  // 4. The commit point.
  if (auto ok = write_file_atomic(manifest.string(), manifest_json.dump(2) + "\n", {}, log_); !ok) return ok.error();
  // 5. The staging directory, whose every entry is ours.
  fs::remove_all(stage, ec);
  if (ec) log_.warning("bake.cleanup", std::string(L.what) + ": cannot remove " + stage.string() + ": " + ec.message());
  return {};
}

}  // namespace detail

Result<std::vector<BakeFile>> verify_bake(const std::string& dir, const Logger& log) {
  const fs::path manifest = fs::path(dir) / kManifest;
  const auto j = read_json(manifest);
  if (!j) return detail::logged_error(log, "bake.incomplete", "bake " + dir + ": no readable " + manifest.string());
  const auto files = manifest_of(*j);
  if (!files || !j->contains("complete") || (*j)["complete"] != true)
    return detail::logged_error(log, "bake.incomplete", "bake " + dir + ": " + manifest.string() + " has no manifest");
  for (const BakeFile& f : *files) {
    if (!file_matches(fs::path(dir) / f.name, f))
      return detail::logged_error(log, "bake.incomplete",
                                  "bake " + dir + ": " + f.name + " is missing or differs from its manifest entry (" +
                                      std::to_string(f.bytes) + " bytes, CRC-32 " + hex32(f.crc32) + ")");
  }
  return *files;
}

}  // namespace marea
