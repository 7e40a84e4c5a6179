#include "hrlnav/core/file_reading.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hrlnav/core/error.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

class FileReadingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hrlnav_reading_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The message of the InputError that read_file throws for `path` (fails the test if none).
  static std::string read_error(const fs::path& path, std::size_t max_bytes = kMaxTextFileBytes) {
    try {
      (void)read_file(path, max_bytes);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string());
      return e.what();
    }
    ADD_FAILURE() << path << " was read";
    return "";
  }

  fs::path dir_;
};

TEST_F(FileReadingTest, ReadsARegularFileWhole) {
  std::ofstream(dir_ / "a.yaml") << "hello\nworld";
  EXPECT_EQ(read_file(dir_ / "a.yaml"), "hello\nworld");
  EXPECT_EQ(check_regular_file(dir_ / "a.yaml", 100), 11U);
}

TEST_F(FileReadingTest, MissingFileIsNamed) {
  EXPECT_NE(read_error(dir_ / "nope.yaml").find("does not exist"), std::string::npos);
}

TEST_F(FileReadingTest, DirectoryIsRefused) { EXPECT_NE(read_error(dir_).find("is a directory"), std::string::npos); }

TEST_F(FileReadingTest, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(read_error(fifo).find("FIFO"), std::string::npos);
}

TEST_F(FileReadingTest, EndlessDeviceIsRefusedBeforeReading) {
  EXPECT_NE(read_error("/dev/zero").find("is a device"), std::string::npos);
}

TEST_F(FileReadingTest, SymbolicLinkLoopIsNamed) {
  fs::create_symlink(dir_ / "b.pgm", dir_ / "a.pgm");
  fs::create_symlink(dir_ / "a.pgm", dir_ / "b.pgm");
  EXPECT_NE(read_error(dir_ / "a.pgm").find("symbolic-link loop"), std::string::npos);
}

TEST_F(FileReadingTest, FileOverTheLimitIsRefusedWithBothSizes) {
  std::ofstream(dir_ / "big.csv") << std::string(1001, 'x');
  const std::string message = read_error(dir_ / "big.csv", 1000);
  EXPECT_NE(message.find("1001 bytes"), std::string::npos) << message;
  EXPECT_NE(message.find("limit of 1000"), std::string::npos) << message;
  EXPECT_EQ(read_file(dir_ / "big.csv", 1001).size(), 1001U);
}

}  // namespace
}  // namespace hrlnav
