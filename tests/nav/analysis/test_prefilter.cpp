// The prefilter stage: offline denoising of a log and the sliding, delayed variant.
#include "nav/analysis/prefilter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fa = footnav::analysis;
using footnav::ImuSample;

namespace {

constexpr double kRate = 100.0;

/// Walking-like signals: a few tones per channel plus white noise of std `noise`.
std::vector<ImuSample> makeSamples(std::size_t n, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<ImuSample> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / kRate;
    s[i].t = t;
    s[i].seq = i;
    s[i].hasSeq = true;
    for (int a = 0; a < 3; ++a) {
      const double f = 0.9 + 0.3 * a;
      s[i].acc[a] = (a == 2 ? 9.8 : 0.0) + 2.0 * std::sin(2 * M_PI * f * t) +
                    0.5 * std::sin(2 * M_PI * 3 * f * t) + noise * g(rng);
      s[i].gyr[a] = 1.5 * std::cos(2 * M_PI * f * t + a) + noise * g(rng);
    }
    s[i].mag = footnav::Vec3(20.0, 0.0, -40.0 + static_cast<double>(i % 7));
  }
  return s;
}

TEST(Prefilter, OfflineDenoisesAllSixChannelsAndNothingElse) {
  footnav::io::WalkLog log;
  log.samples = makeSamples(3000, 0.1, 1);
  log.rateHz = kRate;
  const auto raw = log.samples;
  footnav::PrefilterConfig cfg;
  fa::denoiseLog(log, cfg);
  const auto opt = fa::wdenOptions(cfg);
  for (int c = 0; c < 6; ++c) {
    std::vector<double> x(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) x[i] = c < 3 ? raw[i].acc[c] : raw[i].gyr[c - 3];
    const auto want = fa::wden(x, opt).signal;
    double changed = 0.0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const double got = c < 3 ? log.samples[i].acc[c] : log.samples[i].gyr[c - 3];
      ASSERT_EQ(got, want[i]) << "channel " << c << " sample " << i;
      changed += std::abs(got - x[i]);
    }
    EXPECT_GT(changed, 0.0) << "channel " << c << " was not denoised";
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(log.samples[i].t, raw[i].t);
    EXPECT_EQ(log.samples[i].seq, raw[i].seq);
    EXPECT_EQ(log.samples[i].mag, raw[i].mag);
  }
}

TEST(Prefilter, OfflineErrorsLeaveTheDataUntouched) {
  auto s = makeSamples(50, 0.1, 2);
  const auto raw = s;
  footnav::PrefilterConfig cfg;  // db6 level 3 needs 88 samples
  EXPECT_THROW(fa::denoiseSamples(s, cfg), fa::InsufficientSamplesError);
  s = makeSamples(500, 0.1, 2);
  s[123].gyr[1] = std::nan("");
  const auto before = s;
  try {
    fa::denoiseSamples(s, cfg);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("channel gy of sample 123"), std::string::npos);
  }
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].acc, before[i].acc);
  cfg.wavelet = "haar";
  EXPECT_THROW(fa::denoiseSamples(s, cfg), std::invalid_argument);
}

TEST(Prefilter, SlidingDelayIsExactlyD) {
  footnav::PrefilterConfig cfg;  // 2.56 s at 100 Hz: B = 256, Q = 64, D = 191
  fa::SlidingDenoiser den(cfg, kRate);
  EXPECT_EQ(den.windowSamples(), 256u);
  EXPECT_EQ(den.delaySamples(), 191u);
  const auto in = makeSamples(2000, 0.1, 3);
  std::vector<ImuSample> out;
  for (std::size_t n = 0; n < in.size(); ++n) {
    const std::size_t before = out.size();
    den.push(in[n], out);
    if (n < den.delaySamples()) {
      EXPECT_EQ(out.size(), 0u) << n;
    } else {
      ASSERT_EQ(out.size(), before + 1) << n;
      EXPECT_EQ(out.back().seq, n - den.delaySamples()) << n;
      EXPECT_EQ(out.back().t, in[n - den.delaySamples()].t);
    }
  }
  den.finish(out);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].seq, i);
    EXPECT_EQ(out[i].mag, in[i].mag);
  }
  EXPECT_EQ(den.rawPassedThrough(), 0u);
}

/// RMS over the interior [margin, n - margin) of (a - b) on every channel.
double interiorRms(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b,
                   std::size_t margin) {
  double s = 0.0;
  std::size_t cnt = 0;
  for (std::size_t i = margin; i + margin < a.size(); ++i) {
    s += (a[i].acc - b[i].acc).squaredNorm() + (a[i].gyr - b[i].gyr).squaredNorm();
    cnt += 6;
  }
  return std::sqrt(s / static_cast<double>(cnt));
}

TEST(Prefilter, SlidingAgreesWithOfflineInTheInterior) {
  // Documented tolerance (docs/analysis.md): in the interior the sliding output differs
  // from the offline one by less than 0.3 of the noise std (measured 0.19) (both remove most of the
  // noise, RMS error to the clean signal well below the noise).
  const double noise = 0.1;
  const auto in = makeSamples(12000, noise, 4);
  const auto clean = makeSamples(12000, 0.0, 4);
  footnav::PrefilterConfig cfg;
  auto offline = in;
  fa::denoiseSamples(offline, cfg);
  fa::SlidingDenoiser den(cfg, kRate);
  std::vector<ImuSample> live;
  for (const auto& s : in) den.push(s, live);
  den.finish(live);
  ASSERT_EQ(live.size(), in.size());
  const std::size_t margin = den.windowSamples();
  const double diff = interiorRms(live, offline, margin);
  const double errOffline = interiorRms(offline, clean, margin);
  const double errLive = interiorRms(live, clean, margin);
  const double errRaw = interiorRms(in, clean, margin);
  EXPECT_LT(diff, 0.3 * noise) << "offline err " << errOffline << " live err " << errLive;
  EXPECT_LT(errLive, 0.8 * errRaw);
  EXPECT_LT(errOffline, 0.8 * errRaw);
  RecordProperty("interior_rms_diff_over_noise", std::to_string(diff / noise));
  RecordProperty("live_err_over_raw", std::to_string(errLive / errRaw));
  RecordProperty("offline_err_over_raw", std::to_string(errOffline / errRaw));
}

TEST(Prefilter, SlidingEdgeCases) {
  footnav::PrefilterConfig cfg;
  cfg.blockSeconds = 1.0;  // 100 samples: first window 75 < 88 for db6 level 3
  EXPECT_THROW(fa::SlidingDenoiser(cfg, kRate), fa::InsufficientSamplesError);
  cfg.blockSeconds = 2.56;
  EXPECT_THROW(fa::SlidingDenoiser(cfg, 0.0), std::invalid_argument);
  // UCR's 60 Hz with the default block still works (Q = 38, first window 114).
  EXPECT_NO_THROW(fa::SlidingDenoiser(cfg, 60.0));
  // A stream shorter than the level needs is released unfiltered, and counted.
  fa::SlidingDenoiser den(cfg, kRate);
  const auto in = makeSamples(40, 0.1, 5);
  std::vector<ImuSample> out;
  for (const auto& s : in) den.push(s, out);
  EXPECT_TRUE(out.empty());
  den.finish(out);
  ASSERT_EQ(out.size(), 40u);
  EXPECT_EQ(den.rawPassedThrough(), 40u);
  EXPECT_EQ(out[7].acc, in[7].acc);
  // A stream between the first window and a full one: denoised tail from the last window.
  fa::SlidingDenoiser den2(cfg, kRate);
  const auto in2 = makeSamples(230, 0.1, 6);
  out.clear();
  for (const auto& s : in2) den2.push(s, out);
  EXPECT_EQ(out.size(), 230u - 191u);
  den2.finish(out);
  ASSERT_EQ(out.size(), 230u);
  EXPECT_EQ(den2.rawPassedThrough(), 0u);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].seq, i);
  EXPECT_NE(out[229].acc, in2[229].acc);
}

}  // namespace
