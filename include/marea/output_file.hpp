// marea/output_file.hpp -- the one writer of every output file (PNG, EXR,
// NPY, JSON, CSV, screenshots): checked, durable and atomic.
//
// What it does: writes the bytes to a temporary file beside the target
// (".<name>.tmp-<pid>-<n>", in the same directory so the rename cannot cross
// a file system), checks every write, fsyncs, closes, then renames it over
// the target and fsyncs the directory. On any failure the target is left as
// it was, the temporary is removed, and the Error names the path and the
// operating system's reason: "cannot write 'x.png': No space left on device".
// A reader therefore sees either the old file whole or the new file whole.
//
// What it does NOT do: it never writes through a symbolic link at the target
// unless OutputOptions::follow_symlinks is set (then the link's final target
// is replaced and the link kept); it never replaces a directory, device,
// FIFO or socket; it never deletes a file it did not create. "-" (standard
// output) is refused: give a file name. A process killed mid-write leaves
// the old target whole and may leave its hidden temporary behind.
// Missing parent directories are created.
//
// Usage:
//   // Before a long job, so it fails at once and not at the end:
//   if (auto ok = marea::check_output_path(out, {}, log); !ok) return 2;
//   ... render ...
//   if (auto ok = marea::write_file_atomic(out, png_bytes, {}, log); !ok) return 1;
//
// Thread safety: both functions may be called from any thread; two writers
// of the same target race like two renames (the last one wins, whole).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea {

struct OutputOptions {
  // Write to the file a symbolic link at the target points to (the link
  // stays). Off: a symlink at the target is an "output.bad_path" error.
  bool follow_symlinks = false;
};

// Checks, before any work is done, that `path` names something this writer
// may replace and that its directory takes new files: creates the missing
// parent directories, then creates and removes a probe temporary there (a
// file of its own, with the temporary's naming). Catches read-only and
// missing directories, a directory or device at the path, a symlink.
// @errors "output.bad_path" (empty, "-", a directory, a symlink, not a
//         regular file), "output.not_writable" (the directory cannot be
//         created or written; the message carries the OS's reason).
Result<void> check_output_path(const std::string& path, const OutputOptions& options = {}, const Logger& log = {});

// Replaces `path` by `bytes`, atomically (see the top of this header).
// An existing target's permission bits are kept; a new file gets 0666 less
// the umask, like any created file.
// @errors "output.bad_path", "output.not_writable", "output.write_failed"
//         ("cannot write '<path>': <OS reason>").
Result<void> write_file_atomic(const std::string& path, std::span<const unsigned char> bytes,
                               const OutputOptions& options = {}, const Logger& log = {});
Result<void> write_file_atomic(const std::string& path, std::string_view text, const OutputOptions& options = {},
                               const Logger& log = {});

// CRC-32 (IEEE 802.3, the polynomial of zip and PNG) of `bytes`, for
// manifests that let a reader tell a whole file from a torn one.
uint32_t crc32(std::span<const unsigned char> bytes, uint32_t crc = 0);

}  // namespace marea
