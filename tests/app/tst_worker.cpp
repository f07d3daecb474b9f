// The worker in its thread: loading (footnav CSV, foreign layouts, FNRAW1
// captures) with progress, bad files as notices, re-runs that make a new Run
// for the same samples, and the replay playhead.
#include "app/link/raw_capture.hpp"
#include "app/worker.hpp"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace footnav;
using namespace footnav::app;

namespace {
const QString kData = QStringLiteral(FOOTNAV_TEST_DATA);

struct Loaded {
  std::shared_ptr<Walk> walk;
  std::shared_ptr<Run> run;
  WorkerStatus last;
  int statuses = 0;
  bool ok = false;
  QString message;
  QList<Notice> notices;
};

bool load(WorkerHost& host, const QString& path, Loaded& out) {
  Worker* w = host.worker();
  QObject ctx;
  QObject::connect(w, &Worker::walkStarted, &ctx, [&](std::shared_ptr<Walk> p) { out.walk = p; });
  QObject::connect(w, &Worker::runStarted, &ctx, [&](std::shared_ptr<Run> r) { out.run = r; });
  QObject::connect(w, &Worker::statusChanged, &ctx, [&](const WorkerStatus& s) {
    out.last = s;
    ++out.statuses;
  });
  QObject::connect(w, &Worker::notice, &ctx, [&](const Notice& n) { out.notices << n; });
  // Received in this (the main) thread through a queued connection: a
  // QSignalSpy on the worker-thread object would append in the worker thread
  // while this thread reads it (a data race TSan reports).
  bool finished = false;
  QObject::connect(w, &Worker::loadFinished, &ctx, [&](bool ok, const QString& message) {
    out.ok = ok;
    out.message = message;
    finished = true;
  });
  LoadRequest req;
  req.path = path;
  host.openFile(req);
  if (!QTest::qWaitFor([&] { return finished; }, 60000)) return false;
  QTest::qWait(50);  // the status published after the load
  return true;
}
}  // namespace

class TstWorker : public QObject {
  Q_OBJECT
 private slots:
  void loadsUcrWithTruthAndAlignsTheHeading();
  void loadsARawCapture();
  void badFileIsANoticeAndTheWorkerCarriesOn();
  void rerunMakesANewRunForTheSameSamples();
  void replayPlaysPausesAndSeeks();
};

void TstWorker::loadsUcrWithTruthAndAlignsTheHeading() {
  WorkerHost host;
  Loaded l;
  QVERIFY(load(host, kData + "/ucr-constrained-zupt-fgo/imuMeasRight.csv", l));
  QVERIFY2(l.ok, qPrintable(l.message));
  QVERIFY(l.walk && l.run);
  QVERIFY(l.walk->samples.size() > 7000);
  QVERIFY(!l.walk->truth.empty());
  QVERIFY(l.run->complete.load());
  QVERIFY(l.run->epochs.size() > 7000);
  QVERIFY(l.run->errors.size() > 7000);
  const RunSummary s = l.run->summary();
  QCOMPARE(s.aligned, QStringLiteral("heading@1m"));
  for (const auto& m : s.est) QVERIFY(m.valid && m.east.rmseM > 0 && m.distanceM > 10);
  QCOMPARE(l.last.mode, WorkerStatus::Mode::Replay);
  QVERIFY(l.statuses >= 2);  // progress, then the replay status
  QVERIFY(l.last.stanceFraction > 0.2 && l.last.stanceFraction < 0.8);
}

void TstWorker::loadsARawCapture() {
  QFile bin(kData + "/vectors/basic.bin");
  QVERIFY(bin.open(QIODevice::ReadOnly));
  const QByteArray bytes = bin.readAll();
  QTemporaryDir dir;
  const QString path = dir.filePath("capture.fnraw");
  QFile out(path);
  QVERIFY(out.open(QIODevice::WriteOnly));
  out.write(link::rawFileHeader({{"source", "test"}}));
  for (qsizetype i = 0; i < bytes.size(); i += 777)
    out.write(link::rawRecord(i, bytes.mid(i, 777)));
  out.close();
  WorkerHost host;
  Loaded l;
  QVERIFY(load(host, path, l));
  QVERIFY2(l.ok, qPrintable(l.message));
  QCOMPARE(l.walk->samples.size(), std::size_t(1000));  // basic.bin holds 1000 frames
  QVERIFY(std::abs(l.walk->rateHz - 100.0) < 1.0);
}

void TstWorker::badFileIsANoticeAndTheWorkerCarriesOn() {
  WorkerHost host;
  Loaded bad;
  QVERIFY(load(host, "/nonexistent/walk.csv", bad));
  QVERIFY(!bad.ok);
  QVERIFY(bad.message.contains("walk.csv"));
  QVERIFY(!bad.notices.isEmpty());
  QCOMPARE(bad.notices.first().level, Notice::Level::Error);
  Loaded good;
  QVERIFY(load(host, kData + "/xio-gait-tracking/short_walk.csv", good));
  QVERIFY2(good.ok, qPrintable(good.message));
  QVERIFY(good.run->epochs.size() > 1000);
}

void TstWorker::rerunMakesANewRunForTheSameSamples() {
  WorkerHost host;
  Loaded l;
  QVERIFY(load(host, kData + "/xio-gait-tracking/short_walk.csv", l));
  const std::size_t samples = l.walk->samples.size();
  const std::size_t stancesBefore = l.run->stances.size();
  std::shared_ptr<Run> next;
  QObject ctx;
  connect(host.worker(), &Worker::runStarted, &ctx, [&](std::shared_ptr<Run> r) { next = r; });
  bool finished = false;
  bool ok = false;
  connect(host.worker(), &Worker::rerunFinished, &ctx, [&](bool k, const QString&) {
    ok = k;
    finished = true;
  });
  PipelineConfig cfg;
  cfg.detector.gyroMax = 0.05;  // a much stricter stance test
  host.rerun(cfg);
  QVERIFY(QTest::qWaitFor([&] { return finished; }, 60000));
  QVERIFY(ok);
  QVERIFY(next && next != l.run);
  QCOMPARE(l.walk->samples.size(), samples);
  QCOMPARE(l.walk->run(), next);
  QCOMPARE(next->config().detector.gyroMax, 0.05);
  QVERIFY(next->epochs.size() > 1000);
  QVERIFY(next->stances.size() != stancesBefore);
}

void TstWorker::replayPlaysPausesAndSeeks() {
  WorkerHost host;
  Loaded l;
  QVERIFY(load(host, kData + "/xio-gait-tracking/short_walk.csv", l));
  WorkerStatus st;
  QObject ctx;
  connect(host.worker(), &Worker::statusChanged, &ctx, [&](const WorkerStatus& s) { st = s; });
  const quint64 g = host.seek(l.last.walkStart + 2.0);
  QTRY_VERIFY(st.seekGeneration == g);
  QCOMPARE(st.playhead, l.last.walkStart + 2.0);
  host.setSpeed(4.0);
  host.play();
  QTRY_VERIFY(st.playing);
  QTRY_VERIFY_WITH_TIMEOUT(st.playhead > l.last.walkStart + 3.0, 3000);
  host.pause();
  QTRY_VERIFY(!st.playing);
  const double paused = st.playhead;
  QTest::qWait(200);
  QCOMPARE(st.playhead, paused);
  host.setSpeed(ReplaySource::kMaxSpeed);  // as fast as possible: straight to the end
  host.play();
  QTRY_COMPARE(st.playhead, l.last.walkEnd);
}

QTEST_GUILESS_MAIN(TstWorker)
#include "tst_worker.moc"
