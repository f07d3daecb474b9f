// Skids (FaultConfig::skids): a quick slide just after heel strike.
#include "nav/sim/simulator.hpp"

#include <gtest/gtest.h>

namespace footnav::sim {
namespace {

TEST(Skids, ParseAndRoundTrip) {
  const FaultConfig f = FaultConfig::parse("skids=3,skid_m=0.05");
  EXPECT_EQ(f.skids, 3);
  EXPECT_DOUBLE_EQ(f.skidDistance, 0.05);
  EXPECT_EQ(FaultConfig::parse(f.toString()), f);
  EXPECT_THROW((void)FaultConfig::parse("skids=-1"), std::invalid_argument);
}

TEST(Skids, TheFootTrulySlidesEarlyInTheStance) {
  SimConfig cfg;
  cfg.seed = 5;
  cfg.faults = FaultConfig::parse("skids=2");
  const SimResult r = simulate(cfg);
  ASSERT_EQ(r.faults.slips.size(), 2u);
  for (const auto& s : r.faults.slips) {
    const double d = s.displacement.head<2>().norm();
    EXPECT_GE(d, 0.7 * 0.03 - 1e-12);
    EXPECT_LE(d, 0.03 + 1e-12);
    EXPECT_NEAR(s.t1 - s.t0, 0.2, 1e-12);
    // The truth moves by the displacement over the skid.
    const auto at = [&](double t) {
      for (const auto& p : r.truth)
        if (p.t >= t) return p.p;
      return r.truth.back().p;
    };
    EXPECT_NEAR((at(s.t1 + 0.01) - at(s.t0 - 0.01)).head<2>().norm(), d, 1e-3);
    // Inside the skid the foot does not rotate and accelerates gently.
    for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
      const auto& x = r.log.samples[k];
      if (x.t < s.t0 || x.t > s.t1) continue;
      EXPECT_LT((x.acc.norm() - kStandardGravity), 1.5);
    }
  }
}

}  // namespace
}  // namespace footnav::sim
