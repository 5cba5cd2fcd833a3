// Whole-file output through a temporary file and a rename (text_file.hpp).
#include "flexhex/io/text_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

#include "flexhex/core/error.hpp"

namespace flexhex::io {
namespace {

namespace fs = std::filesystem;
using core::Error;
using core::ErrorCode;

std::string errnoText(int err) {
  return std::error_code(err, std::generic_category()).message();
}

/// Creates a new, empty file beside `target` with O_EXCL (so it is ours alone) and mode 0666
/// minus the umask (the mode a plain ofstream would give the target). Returns its path.
fs::path createTempBeside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string base = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid());
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path temp = dir / (base + "-" + std::to_string(counter.fetch_add(1)));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temp;
    }
    if (errno != EEXIST) {
      throw Error(ErrorCode::kIo,
                  "cannot create a file in " + (dir.empty() ? std::string(".") : dir.string()) +
                      ": " + errnoText(errno),
                  {target.string(), 0});
    }
  }
  throw Error(ErrorCode::kIo, "cannot find a free temporary file name", {target.string(), 0});
}

/// fsync through a fresh descriptor (an ofstream does not expose its own): the data must be on
/// disk before the rename makes it the target, or a crash could leave an empty target.
bool syncFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

AtomicFile::AtomicFile(const fs::path& target) : target_(target) {
  std::error_code ec;
  // Replace what a symbolic link points to, not the link.
  if (fs::is_symlink(fs::symlink_status(target_, ec))) {
    const fs::path resolved = fs::weakly_canonical(target_, ec);
    if (!ec) target_ = resolved;
  }
  const fs::file_status st = fs::status(target_, ec);
  if (fs::is_directory(st)) throw Error(ErrorCode::kIo, "is a directory", {target.string(), 0});
  direct_ = fs::exists(st) && !fs::is_regular_file(st);
  temp_ = direct_ ? target_ : createTempBeside(target_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    if (!direct_) fs::remove(temp_, ec);
    throw Error(ErrorCode::kIo, "cannot open file for writing", {target.string(), 0});
  }
}

AtomicFile::~AtomicFile() {
  if (done_ || direct_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temp_, ec);  // best effort: never throw from a destructor
}

void AtomicFile::commit() {
  const std::string name = target_.string();
  errno = 0;  // so that a failure below reports its own cause, not a stale one
  out_.flush();
  out_.close();
  done_ = true;
  const int err = errno;
  const std::string why = err != 0 ? ": " + errnoText(err) : std::string();
  if (direct_) {
    if (!out_) throw Error(ErrorCode::kIo, "write failed" + why, {name, 0});
    return;
  }
  std::error_code ec;
  if (!out_ || !syncFile(temp_)) {
    fs::remove(temp_, ec);
    throw Error(ErrorCode::kIo, "write failed" + why + " (the previous file, if any, is kept)",
                {name, 0});
  }
  fs::rename(temp_, target_, ec);
  if (ec) {
    const std::string message = "cannot replace the file: " + ec.message();
    fs::remove(temp_, ec);
    throw Error(ErrorCode::kIo, message, {name, 0});
  }
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  write(file.stream());
  file.commit();
}

void writeTextFile(const fs::path& path, std::string_view text) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

}  // namespace flexhex::io
