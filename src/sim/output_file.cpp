// output_file.cpp -- marea::write_file_atomic and check_output_path (see
// marea/output_file.hpp): temporary beside the target, checked writes,
// fsync, rename, fsync of the directory -- the habit of SQLite and git.
#include "marea/output_file.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#ifdef _WIN32
#include <io.h>
#include <windows.h>
#else
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include "logged_error.hpp"

namespace marea {

namespace fs = std::filesystem;

namespace {

std::string named(const fs::path& p) { return "'" + p.string() + "'"; }

// What the writer will replace: the target itself, or with follow_symlinks
// the file the link chain ends at.
struct Target {
  fs::path file;       // the path renamed over
  fs::path dir;        // its directory (exists after resolve())
  bool exists = false;
  unsigned mode = 0;   // permission bits of the existing file
};

Result<Target> resolve(const std::string& path, const OutputOptions& options, const Logger& log) {
  if (path.empty()) return detail::logged_error(log, "output.bad_path", "no output path given");
  if (path == "-")
    return detail::logged_error(log, "output.bad_path",
                                "output '-' (standard output) is not supported: give a file name");
  Target t;
  t.file = fs::path(path);
  std::error_code ec;
  for (int hops = 0;; ++hops) {
    const fs::file_status st = fs::symlink_status(t.file, ec);
    if (ec && st.type() != fs::file_type::not_found)
      return detail::logged_error(log, "output.not_writable", "cannot write " + named(t.file) + ": " + ec.message());
    if (st.type() == fs::file_type::not_found) break;
    if (st.type() == fs::file_type::symlink) {
      if (!options.follow_symlinks)
        return detail::logged_error(log, "output.bad_path",
                                    "cannot write " + named(path) +
                                        ": it is a symbolic link (refusing to write through it unless asked to "
                                        "follow links)");
      if (hops >= 40)
        return detail::logged_error(log, "output.bad_path", "cannot write " + named(path) + ": too many links");
      const fs::path next = fs::read_symlink(t.file, ec);
      if (ec)
        return detail::logged_error(log, "output.not_writable", "cannot write " + named(path) + ": " + ec.message());
      t.file = next.is_absolute() ? next : t.file.parent_path() / next;
      continue;
    }
    if (st.type() == fs::file_type::directory)
      return detail::logged_error(log, "output.bad_path", "cannot write " + named(t.file) + ": it is a directory");
    if (st.type() != fs::file_type::regular)
      return detail::logged_error(log, "output.bad_path",
                                  "cannot write " + named(t.file) +
                                      ": it is not a regular file (a device, FIFO or socket is never replaced)");
    t.exists = true;
    t.mode = static_cast<unsigned>(st.permissions()) & 07777u;
    break;
  }
  t.dir = t.file.has_parent_path() ? t.file.parent_path() : fs::path(".");
  if (!fs::exists(t.dir, ec)) {
    fs::create_directories(t.dir, ec);
    if (ec)
      return detail::logged_error(log, "output.not_writable",
                                  "cannot write " + named(t.file) + ": cannot create directory " + named(t.dir) +
                                      ": " + ec.message());
  }
  if (!fs::is_directory(t.dir, ec))
    return detail::logged_error(log, "output.bad_path",
                                "cannot write " + named(t.file) + ": " + named(t.dir) + " is not a directory");
  return t;
}

fs::path temporary_for(const Target& t) {
  static std::atomic<unsigned> counter{0};
#ifdef _WIN32
  const long pid = static_cast<long>(GetCurrentProcessId());
#else
  const long pid = static_cast<long>(getpid());
#endif
  return t.dir / ("." + t.file.filename().string() + ".tmp-" + std::to_string(pid) + "-" +
                  std::to_string(counter.fetch_add(1)));
}

std::string os_reason(int err) { return std::strerror(err); }

#ifdef _WIN32
// Windows: stdio with a commit to disk, then MoveFileEx replacing the
// target (atomic on NTFS for files of one volume).
int write_and_rename(const Target& t, const fs::path& tmp, std::span<const unsigned char> bytes, bool rename,
                     bool& created) {
  std::FILE* f = std::fopen(tmp.string().c_str(), "wbx");
  if (!f) return errno ? errno : EIO;
  created = true;
  int err = 0;
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) err = errno ? errno : EIO;
  if (!err && std::fflush(f) != 0) err = errno ? errno : EIO;
  if (!err && _commit(_fileno(f)) != 0) err = errno ? errno : EIO;
  if (std::fclose(f) != 0 && !err) err = errno ? errno : EIO;
  if (!err && rename &&
      !MoveFileExA(tmp.string().c_str(), t.file.string().c_str(), MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH))
    err = EACCES;
  return err;
}
#else
// POSIX: returns 0 or the errno of the first failing step; `created` says
// whether the temporary was made (the caller removes it on failure).
int write_and_rename(const Target& t, const fs::path& tmp, std::span<const unsigned char> bytes, bool rename,
                     bool& created) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  created = true;
  int err = 0;
  if (t.exists && ::fchmod(fd, static_cast<mode_t>(t.mode)) != 0) err = errno;
  size_t done = 0;
  while (!err && done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
    } else if (n == 0) {
      err = EIO;  // no progress: treat as an I/O error rather than spin
    } else {
      done += static_cast<size_t>(n);
    }
  }
  if (!err && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (!err && rename) {
    if (::rename(tmp.c_str(), t.file.c_str()) != 0) {
      err = errno;
    } else {
      // Make the rename itself durable; a directory that cannot be synced
      // (some file systems refuse) does not undo a completed write.
      const int dfd = ::open(t.dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
      }
    }
  }
  return err;
}
#endif

}  // namespace

Result<void> check_output_path(const std::string& path, const OutputOptions& options, const Logger& log) {
  auto t = resolve(path, options, log);
  if (!t) return t.error();
  const fs::path probe = temporary_for(*t);
  bool created = false;
  const int err = write_and_rename(*t, probe, {}, /*rename=*/false, created);
  std::error_code ec;
  if (created) fs::remove(probe, ec);  // ours: created with O_EXCL just above
  if (err)
    return detail::logged_error(log, "output.not_writable",
                                "cannot write " + named(t->file) + ": " + os_reason(err));
  return {};
}

Result<void> write_file_atomic(const std::string& path, std::span<const unsigned char> bytes,
                               const OutputOptions& options, const Logger& log) {
  auto t = resolve(path, options, log);
  if (!t) return t.error();
  const fs::path tmp = temporary_for(*t);
  bool created = false;
  const int err = write_and_rename(*t, tmp, bytes, /*rename=*/true, created);
  if (err) {
    std::error_code ec;
    if (created) fs::remove(tmp, ec);  // only a temporary this call made
    return detail::logged_error(log, "output.write_failed", "cannot write " + named(t->file) + ": " + os_reason(err));
  }
  return {};
}

Result<void> write_file_atomic(const std::string& path, std::string_view text, const OutputOptions& options,
                               const Logger& log) {
  return write_file_atomic(
      path, std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(text.data()), text.size()), options,
      log);
}

uint32_t crc32(std::span<const unsigned char> bytes, uint32_t crc) {
  // Table of the reflected polynomial 0xEDB88320, built once.
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (unsigned char b : bytes) crc = table[(crc ^ b) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

}  // namespace marea
