// Impulse rejection: a one-sample glitch between still samples is replaced,
// motion is not touched, and nothing is lost or reordered.
#include "nav/analysis/impulse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace footnav::analysis {
namespace {

ImuSample still(int i) {
  ImuSample s;
  s.t = i * 0.01;
  s.seq = static_cast<std::uint64_t>(i);
  s.hasSeq = true;
  s.acc = Vec3(0.01 * std::sin(i), -0.02, kStandardGravity);
  s.gyr = Vec3(0.001, -0.002, 0.001 * std::cos(i));
  return s;
}

std::vector<ImuSample> run(ImpulseFilter& f, const std::vector<ImuSample>& in) {
  std::vector<ImuSample> out;
  for (const ImuSample& s : in) f.push(s, out);
  f.finish(out);
  return out;
}

TEST(Impulse, ASpikeBetweenStillSamplesIsReplaced) {
  std::vector<ImuSample> in;
  for (int i = 0; i < 100; ++i) in.push_back(still(i));
  in[40].acc += Vec3(30.0, 0.0, 0.0);  // accelerometer glitch
  in[70].gyr += Vec3(0.0, 3.0, 0.0);   // gyroscope glitch
  ImpulseFilter f(ImpulseConfig{}, kStandardGravity);
  const auto out = run(f, in);
  ASSERT_EQ(out.size(), in.size());
  EXPECT_EQ(f.replaced(), 2u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].t, in[i].t);
    EXPECT_EQ(out[i].seq, in[i].seq);
  }
  EXPECT_TRUE(out[40].acc.isApprox(0.5 * (in[39].acc + in[41].acc)));
  EXPECT_TRUE(out[70].gyr.isApprox(0.5 * (in[69].gyr + in[71].gyr)));
  EXPECT_EQ(out[41].acc, in[41].acc);
}

TEST(Impulse, MotionIsLeftAlone) {
  // A heel strike: the samples around the peak are not still, so it stays.
  std::vector<ImuSample> in;
  for (int i = 0; i < 60; ++i) in.push_back(still(i));
  for (int i = 20; i < 30; ++i) in[i].acc.x() += 8.0 * std::sin((i - 20) * 0.3);
  in[25].acc += Vec3(0.0, 0.0, 25.0);
  // Two glitched samples in a row are not one impulse either.
  in[45].acc.x() += 30.0;
  in[46].acc.x() += 30.0;
  ImpulseFilter f(ImpulseConfig{}, kStandardGravity);
  const auto out = run(f, in);
  ASSERT_EQ(out.size(), in.size());
  EXPECT_EQ(f.replaced(), 0u);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].acc, in[i].acc) << i;
}

TEST(Impulse, DisabledPassesEverySampleThrough) {
  std::vector<ImuSample> in;
  for (int i = 0; i < 10; ++i) in.push_back(still(i));
  in[5].acc.x() += 30.0;
  ImpulseConfig cfg;
  cfg.enabled = false;
  ImpulseFilter f(cfg, kStandardGravity);
  const auto out = run(f, in);
  ASSERT_EQ(out.size(), in.size());
  EXPECT_EQ(out[5].acc, in[5].acc);
  EXPECT_EQ(f.replaced(), 0u);
}

}  // namespace
}  // namespace footnav::analysis
