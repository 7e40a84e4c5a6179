#include "hrlnav/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hrlnav_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReadsBack) {
  write_file_atomically(dir_ / "sub" / "a.txt", "hello");
  EXPECT_EQ(read_file(dir_ / "sub" / "a.txt"), "hello");
}

TEST_F(AtomicFileTest, FailedWriteLeavesOldFileAndNoTemporary) {
  write_file_atomically(dir_ / "a.txt", "old");
  EXPECT_THROW(write_atomically(dir_ / "a.txt",
                                [](const fs::path& tmp) {
                                  write_file_atomically(tmp, "half");
                                  throw std::runtime_error("interrupted");
                                }),
               std::runtime_error);
  EXPECT_EQ(read_file(dir_ / "a.txt"), "old");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

}  // namespace
}  // namespace hrlnav
