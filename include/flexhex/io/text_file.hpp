#pragma once
/// Safe file output: every file flexhex writes goes to a temporary file in the target's folder
/// first and is renamed over the target only once it is complete, so a failed or interrupted
/// write (full disk, a writer that throws, a killed process) never destroys the previous file.
/// I/O errors are reported the same way by every writer: core::Error(kIo) naming the path.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace flexhex::io {

/// A file being replaced: write to stream(), then commit(). Until commit() the target is
/// untouched; destroying an uncommitted AtomicFile (an exception, an early return) removes the
/// temporary file. A target that exists but is not a regular file (/dev/null, a FIFO) is
/// written directly, since it cannot be replaced by a rename. A symbolic link is followed: the
/// file it points to is replaced, the link stays.
class AtomicFile {
 public:
  /// Creates the temporary file beside `target` (named ".<name>.tmp-<pid>-<n>"). Throws
  /// core::Error(kIo) if the folder does not exist or is not writable.
  explicit AtomicFile(const std::filesystem::path& target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return out_; }
  /// The file being written (the temporary, or the target itself if it is not a regular file).
  [[nodiscard]] const std::filesystem::path& writingPath() const { return temp_; }
  /// Flushes, syncs and renames the temporary over the target. Throws core::Error(kIo) (and
  /// removes the temporary) if any write failed.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  std::ofstream out_;
  bool direct_ = false;  ///< writing the target itself (not a regular file)
  bool done_ = false;
};

/// Replaces `path` with what `write` puts into the stream, through an AtomicFile: if `write`
/// throws, the previous file is kept and the exception propagates.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// Replaces `path` with `text` (atomically, as above). Throws core::Error(kIo) naming the path
/// if the file cannot be written.
void writeTextFile(const std::filesystem::path& path, std::string_view text);

}  // namespace flexhex::io
