// Model files from outside are checked before they are trusted: damaged bytes, cut
// records and forged headers are InputErrors naming the file, never a crash, a huge
// allocation or silently wrong weights.
#include "hrlnav/learn/policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <torch/serialize.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/random.hpp"
#include "hrlnav/learn/archive_io.hpp"
#include "hrlnav/learn/sac.hpp"
#include "support/expect_input_error.hpp"

namespace hrlnav::learn {
namespace {

namespace fs = std::filesystem;

class PolicyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hrlnav_policy_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    SacConfig config;
    config.network = {4, 16, 16};
    Sac sac({32, 3}, 2, config, 1);
    good_ = dir_ / "policy.pt";
    sac.save_policy(good_, {{"kind", "test"}});
    std::ifstream in(good_, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(in), {});
    fingerprint_ = Policy::load(good_).fingerprint();
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  /// A policy file with the good one's weights and `header` changed by `edit`.
  fs::path forged(const std::string& name, const std::function<void(nlohmann::json&)>& edit) const {
    torch::serialize::InputArchive in;
    open_archive(in, good_, torch::kCPU);
    nlohmann::json head = read_json(in, "header", good_.string());
    edit(head);
    torch::serialize::OutputArchive out;
    write_json(out, "header", head);
    write_json(out, "info", read_json(in, "info", good_.string()));
    torch::serialize::InputArchive actor;
    in.read("actor", actor);
    torch::serialize::OutputArchive actor_out;
    for (const std::string& key : actor.keys()) {
      torch::Tensor t;
      actor.read(key, t);
      actor_out.write(key, t);
    }
    out.write("actor", actor_out);
    const fs::path p = dir_ / name;
    save_archive_atomically(out, p);
    return p;
  }

  fs::path dir_, good_;
  std::string bytes_;
  std::string fingerprint_;
};

TEST_F(PolicyFileTest, EveryDamagedByteIsCaughtOrHarmless) {
  // Flip bytes all over the file: each load either fails with an InputError naming the
  // file or (a byte in zip padding) gives exactly the original weights.
  Rng rng(7);
  int refused = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::string damaged = bytes_;
    const auto at = static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(damaged.size())));
    damaged[std::min(at, damaged.size() - 1)] ^= static_cast<char>(1 << (trial % 8));
    const fs::path p = write("flipped.pt", damaged);
    try {
      EXPECT_EQ(Policy::load(p).fingerprint(), fingerprint_) << "byte " << at << " changed the weights";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), p.string()) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 100);  // tensor data fills most of the file
}

TEST_F(PolicyFileTest, CutOrTruncatedRecordsAreRefused) {
  const std::size_t middle = bytes_.size() / 3;
  for (const std::size_t cut : {std::size_t{4}, std::size_t{4096}}) {
    const fs::path p = write("cut.pt", bytes_.substr(0, middle) + bytes_.substr(middle + cut));
    testing::expect_input_error([&] { (void)Policy::load(p); }, p.string(), "file", std::to_string(cut) + " bytes cut");
  }
  for (const std::size_t keep : {bytes_.size() - 4, bytes_.size() / 2, std::size_t{10}}) {
    const fs::path p = write("short.pt", bytes_.substr(0, keep));
    testing::expect_input_error([&] { (void)Policy::load(p); }, p.string(), "file",
                                std::to_string(keep) + " bytes kept");
  }
}

TEST_F(PolicyFileTest, ForgedHeadersAreRefusedBeforeAnythingIsAllocated) {
  const auto expect_refused = [&](const std::string& field, const nlohmann::json& value) {
    const fs::path p = forged(field + ".pt", [&](nlohmann::json& h) { h[field] = value; });
    testing::expect_input_error([&] { (void)Policy::load(p); }, p.string(), field == "hidden" ? "header" : field,
                                field + " = " + value.dump());
  };
  expect_refused("signal_length", 2'000'000'000);
  expect_refused("encoder_hidden", 2'000'000'000);
  expect_refused("action_dim", -1);
  expect_refused("channels", "many");
  expect_refused("log_std_min", 5.0);  // above log_std_max
  // Each within its bound, together far more weights than the file holds.
  expect_refused("hidden", 60'000);
  // The untouched copy still loads: the forging itself is sound.
  EXPECT_EQ(Policy::load(forged("same.pt", [](nlohmann::json&) {})).fingerprint(), fingerprint_);
}

TEST_F(PolicyFileTest, DevicesAndFoldersAreNotModels) {
  testing::expect_input_error([] { (void)Policy::load("/dev/zero"); }, "/dev/zero", "file", "/dev/zero");
  testing::expect_input_error([&] { (void)Policy::load(dir_); }, dir_.string(), "file", "a folder");
}

TEST_F(PolicyFileTest, ABfloat16EncoderActsAsTheFloat32OneToWithinItsRounding) {
  const Policy exact = Policy::load(good_);
  const Policy rounded = Policy::load(good_, torch::kCPU, Precision::bfloat16);
  EXPECT_EQ(rounded.fingerprint(), fingerprint_);  // the weights as saved, not as rounded
  torch::manual_seed(3);
  const torch::Tensor signal = torch::rand({16, 32}), features = torch::rand({16, 3});
  const torch::Tensor a = exact.act(signal, features), b = rounded.act(signal, features);
  ASSERT_EQ(b.sizes(), a.sizes());
  EXPECT_EQ(b.scalar_type(), torch::kFloat);
  EXPECT_FALSE(torch::equal(a, b));  // it did run in bfloat16
  // Relative, as the initial actions are small: a broken path is off by ~100 %.
  EXPECT_LT((a - b).norm().item<double>() / a.norm().item<double>(), 5e-2);
}

}  // namespace
}  // namespace hrlnav::learn
