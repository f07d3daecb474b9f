// The Walk store: compact records, chunks that never move while a reader
// reads, conversions, the heading@1m alignment and the Table 4 summary.
#include "app/reference.hpp"
#include "app/run_host.hpp"
#include "app/walk.hpp"

#include <QTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace footnav;
using namespace footnav::app;

class TstWalk : public QObject {
  Q_OBJECT
 private slots:
  void recordsAreCompact();
  void readerSeesEverySlotWhileTheWriterAppends();
  void slotsNeverMove();
  void aFullStoreCountsWhatItRefuses();
  void conversionsKeepSamplesExact();
  void headingAlignmentRotatesTheFirstMetreOntoTheTruth();
  void summaryMatchesHandComputedMetrics();
};

void TstWalk::recordsAreCompact() {
  // The one-hour budget (docs/window.md): 48 B per sample, 176 B per epoch
  // (168 before the detector's adapted threshold).
  QCOMPARE(sizeof(SampleRec), std::size_t(80));
  QCOMPARE(sizeof(EpochRec), std::size_t(176));
  QVERIFY(sizeof(EpochRec) * 4 < sizeof(NavEpoch));
}

void TstWalk::readerSeesEverySlotWhileTheWriterAppends() {
  ChunkedStore<std::uint64_t, 10, 4096> store;
  constexpr std::uint64_t kCount = 2'000'000;
  std::atomic<bool> bad{false};
  std::thread reader([&] {
    std::size_t checked = 0;
    while (checked < kCount) {
      const std::size_t n = store.size();
      for (; checked < n; ++checked) {
        if (store[checked] != checked * 7 + 1) bad = true;
      }
    }
  });
  for (std::uint64_t i = 0; i < kCount; ++i) QVERIFY(store.append(i * 7 + 1));
  reader.join();
  QVERIFY(!bad.load());
  QCOMPARE(store.size(), std::size_t(kCount));
}

void TstWalk::slotsNeverMove() {
  ChunkedStore<double, 4, 8> store;  // 16 per chunk, 128 in all
  store.append(1.5);
  const double* first = &store[0];
  for (int i = 1; i < 128; ++i) QVERIFY(store.append(i));
  QCOMPARE(&store[0], first);
  QVERIFY(!store.append(0.0));  // full: refused, not overwritten
  QCOMPARE(store.size(), std::size_t(128));
  QCOMPARE(store.lowerBound(store.size(), 10.0, [](double v) { return v; }), std::size_t(10));
}

void TstWalk::aFullStoreCountsWhatItRefuses() {
  ChunkedStore<int, 2, 2> store;  // 2 chunks of 4: room for 8
  int kept = 0;
  for (int i = 0; i < 11; ++i) kept += store.append(i) ? 1 : 0;
  QCOMPARE(kept, 8);
  QCOMPARE(store.size(), std::size_t(8));
  QCOMPARE(store.dropped(), std::uint64_t(3));  // issue 13: never a silent drop
  QCOMPARE(store[7], 7);
}

void TstWalk::conversionsKeepSamplesExact() {
  ImuSample s;
  s.t = 3599.99;
  s.acc = Vec3(0.123456, -9.80665, 1e-3);
  s.gyr = Vec3(0.5, -0.25, 3.0);
  const ImuSample back = toSample(toRecord(s));
  QCOMPARE(back.t, s.t);
  // Exact: the pipeline must see what `footnav-cli process` sees (issue 13).
  QCOMPARE(back.acc, s.acc);
  QCOMPARE(back.gyr, s.gyr);
  QVERIFY(!back.hasMag());
  // z-y-x angles of a known rotation.
  const Quat q = Eigen::AngleAxisd(30 * kDegToRad, Vec3::UnitZ()) *
                 Eigen::AngleAxisd(10 * kDegToRad, Vec3::UnitY()) *
                 Eigen::AngleAxisd(-5 * kDegToRad, Vec3::UnitX());
  const auto rpy = rpyDeg(q);
  QVERIFY(std::abs(rpy[0] + 5) < 1e-4 && std::abs(rpy[1] - 10) < 1e-4 &&
          std::abs(rpy[2] - 30) < 1e-4);
  EstRec r;
  r.setVelocity(Vec3(1.234, -0.5, 40.0));
  QVERIFY(std::abs(r.velocity().x() - 1.234) < 1e-9);
  QCOMPARE(r.velocity().z(), 32.767);  // clamped, never wrapped
}

void TstWalk::headingAlignmentRotatesTheFirstMetreOntoTheTruth() {
  // Truth walks north; every estimator walks east: all are turned by +90 deg.
  std::vector<TruthPoint> truth;
  for (int k = 0; k <= 40; ++k) truth.push_back({0.1 * k, Vec3(0, 2.5 + 0.1 * k, 0), kNaN});
  HeadingAligner aligner(true, &truth);  // the run host's (app/run_host.hpp)
  std::vector<NavEpoch> out;
  for (int k = 0; k <= 40; ++k) {
    NavEpoch e;
    e.t = 0.1 * k;
    for (auto& est : e.est) {
      est.p = Vec3(0.1 * k, 2.5, 0.0);
      est.v = Vec3(1.0, 0.0, 0.0);
      est.q = Quat::Identity();
    }
    aligner.push(e, out);
  }
  aligner.finish(out);
  QVERIFY(aligner.applied());
  QCOMPARE(out.size(), std::size_t(41));
  for (const auto& est : out.back().est) {
    QVERIFY(std::abs(est.p.x()) < 1e-9);
    QVERIFY(std::abs(est.p.y() - 6.5) < 1e-9);
    QVERIFY(std::abs(est.v.y() - 1.0) < 1e-9);
    QVERIFY(std::abs(rpyDeg(est.q)[2] - 90.0f) < 1e-3);
  }
}

void TstWalk::summaryMatchesHandComputedMetrics() {
  Walk walk(Walk::Origin::File, QStringLiteral("synthetic"));
  for (int k = 0; k <= 100; ++k) walk.truth.push_back({0.01 * k, Vec3(0.01 * k, 0, 0), kNaN});
  Run run(PipelineConfig{});
  TruthInterpolator interp(&walk.truth);
  for (int k = 0; k <= 100; ++k) {
    EpochRec e;
    e.t = 0.01 * k;
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      // Estimator i is off by (i+1) cm east, always.
      e.est[i].p = {static_cast<float>(0.01 * k + 0.01 * double(i + 1)), 0.0f, 0.0f};
    }
    run.epochs.append(e);
    run.errors.append(*errorAt(e, interp));
  }
  const RunSummary s = summarize(walk, run, false);
  QCOMPARE(s.reference, QStringLiteral("truth"));
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    const EstimatorMetrics& m = s.est[i];
    QVERIFY(m.valid);
    const double off = 0.01 * double(i + 1);
    QVERIFY(std::abs(m.east.rmseM - off) < 1e-6);
    QVERIFY(std::abs(m.east.minM - off) < 1e-6 && std::abs(m.east.maxM - off) < 1e-6);
    QVERIFY(std::abs(m.north.rmseM) < 1e-9);
    QVERIFY(std::abs(m.finalM - off) < 1e-6);
    QVERIFY(std::abs(m.cep50M - off) < 1e-6);
    QVERIFY(std::abs(m.distanceM - 1.0) < 1e-5);
    QVERIFY(std::abs(m.east.residualPct + m.east.confidencePct - 100.0) < 1e-9);
  }
}

QTEST_GUILESS_MAIN(TstWalk)
#include "tst_walk.moc"
