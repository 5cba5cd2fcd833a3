#pragma once
// Internal to the hex-mesh writers (hex_mesh_writer.cpp, hex_mesh_writer_binary.cpp): where the
// bytes go, and the binary formats.

#include <iosfwd>
#include <string>
#include <vector>

#include "flexhex/io/hex_mesh_writer.hpp"

namespace flexhex::io::detail {

/// Collects output text or bytes. With a stream, the buffer is written out whenever it passes
/// kChunk bytes (poll()), so a large mesh never exists as one string; without one, everything
/// stays in the buffer (formatHexMesh).
class OutputSink {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;

  explicit OutputSink(std::ostream* stream);
  [[nodiscard]] std::string& buffer() { return buffer_; }
  /// Reserves `bytes` when collecting everything (no effect when streaming).
  void reserve(std::size_t bytes);
  /// Writes the buffer out if it is large and there is a stream.
  void poll() {
    if (stream_ != nullptr && buffer_.size() >= kChunk) flush();
  }
  /// Writes out what is left (with a stream).
  void flush();
  [[nodiscard]] std::string take() { return std::move(buffer_); }

 private:
  std::ostream* stream_;
  std::string buffer_;
};

/// Throws core::Error(kInvalidArgument) if `mesh` is too large for `format` (legacy VTK's cell
/// connectivity is 32-bit); called before any output.
void checkFormatLimits(const mesh::HexMesh& mesh, HexMeshFormat format);

/// Legacy VTK, BINARY (big-endian, as the legacy format prescribes).
void writeVtkBinary(OutputSink& out, const mesh::HexMesh& mesh,
                    const std::vector<HexCellField>& fields);

/// VTK XML UnstructuredGrid (.vtu), raw appended data, little-endian, UInt64 block headers.
void writeVtu(OutputSink& out, const mesh::HexMesh& mesh, const std::vector<HexCellField>& fields);

}  // namespace flexhex::io::detail
