#include "cpu/coupling/checkpoint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "tests/scratch_dir.hpp"

namespace rw::coupling {
namespace {

std::string temp(const std::string& name) { return (test::scratch_root() / name).string(); }

Checkpoint sample() {
  Checkpoint cp;
  const std::vector<float> x{1.5f, -2.25f, 3.0f};
  const std::vector<double> q{0.1, 0.2};
  const std::vector<std::int32_t> tags{7, -1};
  cp.put("wake.x", std::span<const float>(x));
  cp.put("beam.q", std::span<const double>(q));
  cp.put("wake.tag", std::span<const std::int32_t>(tags));
  cp.put("time", 1.25);
  return cp;
}

TEST(Checkpoint, RoundTripIsBitExact) {
  const std::string path = temp("round.ckpt");
  sample().write(path);
  const Checkpoint cp = Checkpoint::read(path);
  EXPECT_EQ(cp.f32("wake.x"), (std::vector<float>{1.5f, -2.25f, 3.0f}));
  EXPECT_EQ(cp.f64("beam.q"), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(cp.i32("wake.tag"), (std::vector<std::int32_t>{7, -1}));
  EXPECT_EQ(cp.scalar("time"), 1.25);
  EXPECT_THROW(cp.f64("wake.x"), InputError);
  EXPECT_THROW(cp.f64("missing"), InputError);
}

TEST(Checkpoint, CorruptedOrTruncatedFilesAreRejected) {
  const std::string path = temp("bad.ckpt");
  sample().write(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  std::ofstream(path, std::ios::binary) << flipped;
  EXPECT_THROW(Checkpoint::read(path), InputError);
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  EXPECT_THROW(Checkpoint::read(path), InputError);
  std::ofstream(path, std::ios::binary) << "not a checkpoint at all";
  EXPECT_THROW(Checkpoint::read(path), InputError);
}

}  // namespace
}  // namespace rw::coupling
