#include "hrlnav/core/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace hrlnav {
namespace {

/// Everything written to `file` so far.
std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

TEST(ProgressLine, PlainLogGetsOneFinalLineWithCountsAndNoEta) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressLine progress("job", 4, "items", log);
    for (int i = 0; i < 4; ++i) progress.advance();
    progress.finish();
    progress.finish();  // idempotent; the destructor adds nothing either
  }
  const std::string text = contents(log);
  std::fclose(log);
  EXPECT_EQ(text.find('\r'), std::string::npos) << "a file is not a terminal";
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("[job] 4/4 items"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA 0 s"), std::string::npos) << text;
}

TEST(ProgressLine, AJobEndingShortOfItsTotalSaysStoppedNotEtaZero) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressLine progress("job", 10, "epochs", log);
    for (int i = 0; i < 4; ++i) progress.advance();
    progress.finish();  // an interrupted run
  }
  const std::string text = contents(log);
  std::fclose(log);
  EXPECT_NE(text.find("[job] 4/10 epochs"), std::string::npos) << text;
  EXPECT_NE(text.find("stopped\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("ETA"), std::string::npos) << text;
}

TEST(ProgressLine, FinishDoesNotRepeatALineAlreadyPrinted) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressLine progress("job", 3, "epochs", log, 0.0);  // every advance prints
    for (int i = 0; i < 3; ++i) progress.advance();
  }
  const std::string text = contents(log);
  std::fclose(log);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
  EXPECT_EQ(text.find("3/3 epochs"), text.rfind("3/3 epochs")) << text;
}

TEST(ProgressLine, ItemsDoneBeforeAResumeCountButDoNotSpeedUpTheRate) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressLine progress("resumed", 100, "epochs", log, 0.0);
    progress.resume_from(60);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    progress.advance();
  }
  const std::string text = contents(log);
  std::fclose(log);
  EXPECT_NE(text.find("61/100 epochs"), std::string::npos) << text;
  // One epoch in >= 50 ms: at most 20 epochs/s, not the 1220/s that counting the 60 would give.
  const std::size_t at = text.find("epochs  ");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_LE(std::stod(text.substr(at + 8)), 20.0) << text;
}

TEST(ProgressLine, AdvanceIsThreadSafeAndCountsEveryItem) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressLine progress("par", 2000, "steps", log);
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t) {
      workers.emplace_back([&] {
        for (int i = 0; i < 500; ++i) progress.advance();
      });
    }
    for (auto& w : workers) w.join();
  }
  const std::string text = contents(log);
  std::fclose(log);
  EXPECT_NE(text.find("2000/2000 steps"), std::string::npos) << text;
}

}  // namespace
}  // namespace hrlnav
