// Tests of OutputFile: nothing appears at the path until Commit(), a missing directory or a
// directory as the path is an error naming it, and an uncommitted file leaves the old one.
#include "runtime/output_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

namespace fs = std::filesystem;

fs::path ScratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tltl_output_file_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t Entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(OutputFileTest, WritesOnlyOnCommit) {
  const fs::path dir = ScratchDir("commit");
  const std::string path = (dir / "out.csv").string();
  StatusOr<OutputFile> file = OutputFile::Open(path);
  ASSERT_TRUE(file.ok()) << file.status().message();
  file->stream() << "a,b\n1,2\n";
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(file->Commit().ok());
  EXPECT_EQ(Read(path), "a,b\n1,2\n");
  EXPECT_EQ(Entries(dir), 1u);  // no temporary left
  EXPECT_FALSE(file->Commit().ok());
}

TEST(OutputFileTest, UncommittedKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path dir = ScratchDir("discard");
  const std::string path = (dir / "out.csv").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old\n").ok());
  {
    StatusOr<OutputFile> file = OutputFile::Open(path);
    ASSERT_TRUE(file.ok());
    file->stream() << "half a fi";
  }
  EXPECT_EQ(Read(path), "old\n");
  EXPECT_EQ(Entries(dir), 1u);
}

// Issue 17, finding 3: a path in a missing directory is an error naming it.
TEST(OutputFileTest, MissingDirectoryIsAnError) {
  const fs::path dir = ScratchDir("missing");
  const std::string path = (dir / "missing" / "dir" / "p.txt").string();
  const StatusOr<OutputFile> file = OutputFile::Open(path);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.status().message(), "cannot write " + path + ": directory " +
                                         (dir / "missing" / "dir").string() + " does not exist");
  EXPECT_FALSE(WriteFileAtomically(path, "x").ok());
}

TEST(OutputFileTest, DirectoryAsThePathIsAnError) {
  const fs::path dir = ScratchDir("is_dir");
  const StatusOr<OutputFile> file = OutputFile::Open(dir.string());
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.status().message(), "cannot write " + dir.string() + ": is a directory");
  EXPECT_FALSE(OutputFile::Open("").ok());
}

}  // namespace
}  // namespace tltl::rt
