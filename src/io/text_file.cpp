// Whole-file text output.
#include "flexhex/io/text_file.hpp"

#include <fstream>

#include "flexhex/core/error.hpp"

namespace flexhex::io {

void writeTextFile(const std::filesystem::path& path, std::string_view text) {
  const std::string name = path.string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw core::Error(core::ErrorCode::kIo, "cannot open file for writing", {name, 0});
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw core::Error(core::ErrorCode::kIo, "write failed", {name, 0});
}

}  // namespace flexhex::io
