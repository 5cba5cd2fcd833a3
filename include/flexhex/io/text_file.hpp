#pragma once
/// Writing a whole text file at once, with the I/O errors every writer reports the same way.

#include <filesystem>
#include <string_view>

namespace flexhex::io {

/// Replaces `path` with `text`. Throws core::Error(kIo) naming the path if the file cannot be
/// opened or written.
void writeTextFile(const std::filesystem::path& path, std::string_view text);

}  // namespace flexhex::io
