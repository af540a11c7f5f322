#include "fetrans/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "fetrans/core/errors.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

namespace fs = std::filesystem;

// Files in `dir` other than `keep`: a failed write must not leave its temporary file behind.
int other_files(const fs::path& dir, const fs::path& keep) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path() != keep;
  return n;
}

TEST(AtomicFile, WritesAndReplaces) {
  const auto dir = testing::fresh_temp_dir("atomic-write");
  const auto path = (dir / "a.txt").string();
  write_file_atomically(path, std::string_view("first"));
  EXPECT_EQ(read_file(path), "first");
  write_file_atomically(path, [](std::string& out) { out += "second, longer"; });
  EXPECT_EQ(read_file(path), "second, longer");
  EXPECT_EQ(other_files(dir, path), 0);
}

TEST(AtomicFile, ProducerFailureKeepsThePreviousFile) {
  const auto dir = testing::fresh_temp_dir("atomic-fail");
  const auto path = (dir / "a.txt").string();
  write_file_atomically(path, std::string_view("good"));
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::string& out) {
                                       out += "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_file(path), "good");
  EXPECT_EQ(other_files(dir, path), 0);
}

TEST(AtomicFile, RenameFailureKeepsThePreviousFileAndRemovesTheTemporary) {
  const auto dir = testing::fresh_temp_dir("atomic-rename");
  // The target is a non-empty directory: rename() refuses, after the temporary was written.
  const auto target = dir / "target";
  fs::create_directories(target / "inside");
  try {
    write_file_atomically(target.string(), std::string_view("data"));
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), target.string());
    EXPECT_NE(std::string(e.what()).find("cannot replace"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(other_files(dir, target), 0);
}

TEST(AtomicFile, MissingFolderAndMissingFileNameThePath) {
  const auto dir = testing::fresh_temp_dir("atomic-missing");
  const auto path = (dir / "no" / "such" / "a.txt").string();
  try {
    write_file_atomically(path, std::string_view("x"));
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), path);
  }
  try {
    read_file(path);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, ReadsBinaryBytes) {
  const auto dir = testing::fresh_temp_dir("atomic-binary");
  const auto path = (dir / "b.bin").string();
  std::string bytes(70000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  write_file_atomically(path, bytes);
  EXPECT_EQ(read_file(path), bytes);
}

}  // namespace
}  // namespace fetrans
