// The window's worker on a live link (issue 13): an OpenShoe module in
// lossless mode on a real pseudo-terminal, through the worker's LinkSession.
// The worker tells the module to start on connect, acknowledges every package
// (a retransmission too, delivered once), puts the samples in the walk and the
// run host's track in the run, shows the session's counters line, and tells
// the module to stop when it disconnects.
#include "app/link/virtual_module.hpp"
#include "app/worker.hpp"
#include "nav/io/openshoe.hpp"
#include "nav/sim/simulator.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <string>

using namespace footnav;
using namespace footnav::app;
namespace os = footnav::io::openshoe;

namespace {

std::string toString(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

/// The walk as an OpenShoe module sends it: one raw-IMU package a sample,
/// ts on the 64 MHz AVR32 clock (wrapping at 2^32), pkg# wrapping at 2^16.
std::string openShoeStream(const io::WalkLog& walk) {
  std::string out;
  for (std::size_t i = 0; i < walk.samples.size(); ++i) {
    const ImuSample& s = walk.samples[i];
    const auto ts = static_cast<std::uint32_t>(std::llround(s.t * 64.0e6) & 0xFFFFFFFFLL);
    out += toString(os::buildPackage(static_cast<std::uint16_t>(i), os::rawImuPayload(ts, s)));
  }
  return out;
}

/// Largest horizontal distance from the first point.
template <class Points, class XY>
double reach(const Points& points, std::size_t n, XY xy) {
  const auto [x0, y0] = xy(points[0]);
  double best = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [x, y] = xy(points[i]);
    best = std::max(best, std::hypot(x - x0, y - y0));
  }
  return best;
}

}  // namespace

class TstWorkerLive : public QObject {
  Q_OBJECT
 private slots:
  void openShoeLosslessOverAPty();
};

void TstWorkerLive::openShoeLosslessOverAPty() {
  sim::SimConfig cfg;
  cfg.route = "paper";  // one lap, about 21 s at 100 Hz
  cfg.rateHz = 100.0;
  cfg.seed = 1;
  const sim::SimResult sim = sim::simulate(cfg);
  const std::size_t n = sim.log.samples.size();
  QVERIFY(n > 1000);

  link::PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  WorkerHost host;  // the window's factory: a SerialSource with the spec's host commands
  WorkerStatus last;
  std::shared_ptr<Walk> walk;
  std::shared_ptr<Run> run;
  QList<Notice> notices;
  QObject ctx;
  connect(host.worker(), &Worker::statusChanged, &ctx, [&](const WorkerStatus& s) { last = s; });
  connect(host.worker(), &Worker::walkStarted, &ctx, [&](std::shared_ptr<Walk> w) { walk = w; });
  connect(host.worker(), &Worker::runStarted, &ctx, [&](std::shared_ptr<Run> r) { run = r; });
  connect(host.worker(), &Worker::notice, &ctx, [&](const Notice& x) { notices << x; });

  SourceSpec spec;  // what the connection bar makes of "OpenShoe, lossless"
  spec.kind = SourceSpec::Kind::Serial;
  spec.port = QString::fromStdString(pty.slavePath());
  spec.protocol = link::LinkProtocol::OpenShoe;
  spec.openShoeLossless = true;
  spec.startRateHz = 0;
  host.startLive(spec);
  QTRY_VERIFY_WITH_TIMEOUT(pty.readerConnected(), 5000);
  QTRY_VERIFY_WITH_TIMEOUT(last.mode == WorkerStatus::Mode::Live && last.connected, 5000);

  // On connect: 0x40, raw IMU at every tick, lossless (0x10 | divider 1).
  const std::string start = toString(os::startRawImuCommand(1, true));
  std::string fromHost;
  QTRY_VERIFY_WITH_TIMEOUT((pty.readAvailable(fromHost), fromHost.size() >= start.size()), 5000);
  QCOMPARE(fromHost.substr(0, start.size()), start);
  fromHost.erase(0, start.size());

  // The stream, with package 100 sent twice (a module that missed the ACK resends it).
  std::string stream = openShoeStream(sim.log);
  const std::size_t pkg = stream.size() / n;
  stream.insert(101 * pkg, stream.substr(100 * pkg, pkg));
  for (int i = 0; i < 20000 && !stream.empty(); ++i) {
    QVERIFY(pty.writeSome(stream));
    pty.readAvailable(fromHost);  // the ACKs, so the pty never fills
    if (!stream.empty()) QTest::qWait(2);
  }
  QVERIFY(stream.empty());
  QTRY_VERIFY_WITH_TIMEOUT(last.samples == n, 20000);
  const std::size_t acks = (n + 1) * os::ackCommand(0).size();
  QTRY_VERIFY_WITH_TIMEOUT((pty.readAvailable(fromHost), fromHost.size() >= acks), 10000);
  // Every package acknowledged in order, the retransmission too.
  std::string expected;
  for (std::size_t i = 0; i < n; ++i) {
    expected += toString(os::ackCommand(static_cast<std::uint16_t>(i)));
    if (i == 100) expected += toString(os::ackCommand(100));
  }
  QCOMPARE(fromHost.substr(0, acks), expected);
  fromHost.erase(0, acks);

  // The status carries the session's counters line, as footnav-cli prints it.
  QTRY_VERIFY_WITH_TIMEOUT(last.countersLine.contains(QStringLiteral("acks_sent=%1").arg(n + 1)),
                           5000);
  QVERIFY2(last.countersLine.startsWith(QStringLiteral("protocol=openshoe bytes=%1 packages=%2 "
                                                       "samples=%3 steps=0 checksum_errors=0")
                                            .arg((n + 1) * pkg)
                                            .arg(n + 1)  // good packages, the repeat too
                                            .arg(n)),
           qPrintable(last.countersLine));
  QVERIFY2(last.countersLine.contains(" duplicate_packages=1 "), qPrintable(last.countersLine));
  QVERIFY2(last.countersLine.contains(" lost_samples=0 "), qPrintable(last.countersLine));
  QCOMPARE(last.counters.framesOk, std::uint64_t(n + 1));
  QCOMPARE(last.counters.lostSamples, std::uint64_t(0));
  QCOMPARE(last.counters.crcErrors, std::uint64_t(0));

  host.stopLive();
  QTRY_VERIFY_WITH_TIMEOUT(last.mode == WorkerStatus::Mode::Replay, 10000);
  // On disconnect: 0x22, all output off.
  const std::string stop = toString(os::stopOutputCommand());
  QTRY_VERIFY_WITH_TIMEOUT((pty.readAvailable(fromHost), fromHost.size() >= stop.size()), 5000);
  QCOMPARE(fromHost, stop);
  QVERIFY(last.countersLine.startsWith(QStringLiteral("protocol=openshoe ")));

  // The walk holds the samples as sent (single precision on the wire), once each.
  QVERIFY(walk != nullptr);
  QCOMPARE(walk->samples.size(), n);
  for (std::size_t i : {std::size_t(0), std::size_t(100), std::size_t(101), n / 2, n - 1}) {
    const ImuSample& s = sim.log.samples[i];
    const SampleRec& r = walk->samples[i];
    QVERIFY(std::abs(r.t - (s.t - sim.log.samples[0].t)) < 1e-6);
    for (int k = 0; k < 3; ++k) {
      QVERIFY(std::abs(r.acc[k] - s.acc[k]) <= 1e-6 * std::max(1.0, std::abs(s.acc[k])));
      QVERIFY(std::abs(r.gyr[k] - s.gyr[k]) <= 1e-6 * std::max(1.0, std::abs(s.gyr[k])));
    }
  }
  QVERIFY(std::abs(walk->rateHz - 100.0) < 0.5);  // found from the spacing: OpenShoe announces none

  // The run host processed the track: one epoch a sample, stances found, and
  // the OEKF's walk as large as the route and back near its start.
  QVERIFY(run != nullptr);
  QTRY_VERIFY_WITH_TIMEOUT(run->complete.load(), 10000);
  const std::size_t ne = run->epochs.size();
  QVERIFY2(ne + 200 >= n && ne <= n, qPrintable(QString::number(ne)));
  QVERIFY(run->stances.size() > 10);
  const auto truthXY = [](const TruthPoint& p) { return std::pair(p.p.x(), p.p.y()); };
  const auto oekfXY = [](const EpochRec& e) {
    return std::pair(double(e.est[2].p[0]), double(e.est[2].p[1]));
  };
  const double truthReach = reach(sim.truth, sim.truth.size(), truthXY);
  const double trackReach = reach(run->epochs, ne, oekfXY);
  QVERIFY2(truthReach > 2.0, qPrintable(QString::number(truthReach)));
  QVERIFY2(std::abs(trackReach - truthReach) < 0.1 * truthReach,
           qPrintable(QStringLiteral("track %1 m, truth %2 m").arg(trackReach).arg(truthReach)));
  const auto apart = [](std::pair<double, double> a, std::pair<double, double> b) {
    return std::hypot(a.first - b.first, a.second - b.second);
  };
  const double truthEnds = apart(truthXY(sim.truth.front()), truthXY(sim.truth.back()));
  const double trackEnds = apart(oekfXY(run->epochs[0]), oekfXY(run->epochs[ne - 1]));
  QVERIFY2(std::abs(trackEnds - truthEnds) < 0.3,
           qPrintable(QStringLiteral("ends %1 m apart, truth %2 m").arg(trackEnds).arg(truthEnds)));
  for (const Notice& x : notices) {  // a clean stream: no bad-data banner
    QVERIFY2(x.kind != Notice::Kind::BadData, qPrintable(x.text));
  }
}

QTEST_GUILESS_MAIN(TstWorkerLive)
#include "tst_worker_live.moc"
