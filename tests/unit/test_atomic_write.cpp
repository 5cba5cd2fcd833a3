// Output files are replaced through a temporary file (io/text_file.hpp): a failed write never
// destroys the previous file and leaves no temporary behind. (Tests run as root in CI, so a
// read-only folder is no failure; a missing folder and a writer that throws midway are.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flexhex/core/error.hpp"
#include "flexhex/generate/shapes.hpp"
#include "flexhex/io/hexex_writer.hpp"
#include "flexhex/io/text_file.hpp"
#include "flexhex/io/vtk_writer.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = flexhex::io;
using flexhex::core::Error;
using flexhex::core::ErrorCode;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("flexhex_atomic_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  /// Files in the folder other than `keep` (temporaries left behind).
  [[nodiscard]] std::size_t othersThan(const fs::path& keep) const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(path)) n += e.path() != keep;
    return n;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicWrite, ReplacesTheFileWhenTheWriteSucceeds) {
  TempDir dir;
  const fs::path target = dir.path / "out.txt";
  io::writeTextFile(target, "old\n");
  io::writeTextFile(target, "new\n");
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_EQ(dir.othersThan(target), 0u);
}

TEST(AtomicWrite, AWriterThatThrowsMidwayKeepsThePreviousFile) {
  TempDir dir;
  const fs::path target = dir.path / "out.txt";
  io::writeTextFile(target, "previous contents\n");
  EXPECT_THROW(io::writeFileAtomically(target,
                                       [](std::ostream& out) {
                                         out << "half of a new fi";
                                         throw std::runtime_error("writer failed midway");
                                       }),
               std::runtime_error);
  EXPECT_EQ(slurp(target), "previous contents\n");
  EXPECT_EQ(dir.othersThan(target), 0u) << "a temporary file was left behind";

  // An AtomicFile destroyed without commit() behaves the same.
  {
    io::AtomicFile file(target);
    file.stream() << "never committed";
    EXPECT_TRUE(fs::exists(file.writingPath()));
    EXPECT_NE(file.writingPath(), target);
    EXPECT_EQ(file.writingPath().parent_path(), target.parent_path());
  }
  EXPECT_EQ(slurp(target), "previous contents\n");
  EXPECT_EQ(dir.othersThan(target), 0u);
}

TEST(AtomicWrite, AMissingFolderIsAnIoErrorNamingThePath) {
  TempDir dir;
  const fs::path target = dir.path / "missing" / "out.vtk";
  try {
    io::writeTextFile(target, "x");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_EQ(e.where().file, target.string());
  }
  EXPECT_FALSE(fs::exists(dir.path / "missing"));
}

TEST(AtomicWrite, FailedWritersKeepThePreviousFile) {
  TempDir dir;
  // The VTK writer validates while it writes nothing yet; a bad grid must not touch the file.
  const fs::path vtk = dir.path / "grid.vtk";
  io::writeTextFile(vtk, "previous\n");
  io::VtkGrid grid;
  grid.points.push_back({0, 0, 0});
  grid.addCell(io::VtkCellType::kVertex, {7});  // missing point
  EXPECT_THROW(io::writeVtk(grid, vtk), Error);
  EXPECT_EQ(slurp(vtk), "previous\n");

  // The .hexex writer (used by `generate`) on a good map replaces the file completely.
  const fs::path hexex = dir.path / "box.hexex";
  io::writeTextFile(hexex, "previous\n");
  io::writeHexex(flexhex::generate::box({}), hexex);
  EXPECT_NE(slurp(hexex), "previous\n");
  EXPECT_EQ(dir.othersThan(hexex), 1u);  // grid.vtk, no temporaries
}

TEST(AtomicWrite, DevicesAreWrittenDirectlyNotReplaced) {
  // /dev/null cannot be renamed over (and must not be, even as root).
  EXPECT_NO_THROW(io::writeTextFile("/dev/null", "discarded"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(AtomicWrite, AFullDeviceIsAnIoError) {
  // /dev/full fails every write with ENOSPC: what a full disk does to a regular file.
  const std::string text(1 << 20, 'x');
  try {
    io::writeTextFile("/dev/full", text);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(e.message().find("write failed"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, ASymlinkKeepsPointingToTheReplacedFile) {
  TempDir dir;
  const fs::path real = dir.path / "real.txt", link = dir.path / "link.txt";
  io::writeTextFile(real, "old");
  fs::create_symlink(real, link);
  io::writeTextFile(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(real), "new");
}

}  // namespace
