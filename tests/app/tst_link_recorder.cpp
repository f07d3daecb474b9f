// The recorder: both files readable up to the last flush (also after a real
// kill -9 of `footnav-cli record`), a cut-short file says how far it goes,
// disk full and an unwritable folder are said in words while streaming goes on,
// and a raw capture replays through the decoder to the same samples.
#include "app/link/raw_capture.hpp"
#include "app/link/raw_replay_source.hpp"
#include "app/link/recorder.hpp"
#include "app/link/virtual_module.hpp"
#include "nav/io/stream_decoder.hpp"
#include "nav/pipeline.hpp"

#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace footnav;
using namespace footnav::link;

namespace {

std::vector<ImuSample> someSamples(int n) {
  std::vector<ImuSample> out;
  for (int i = 0; i < n; ++i) {
    ImuSample s;
    s.t = i * 0.01;
    s.acc = Vec3(0.125 * i, -0.5, 9.8125);
    s.gyr = Vec3(0.001 * i, 0.25, -0.0625);
    s.mag = Vec3(20.5, -5.25, -44.5);
    s.seq = static_cast<std::uint64_t>(i);
    s.hasSeq = true;
    out.push_back(s);
  }
  return out;
}

void chop(const QString& path, qint64 bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadWrite));
  QVERIFY(f.resize(f.size() - bytes));
}

QByteArray bytesOf(const std::string& s) { return QByteArray(s.data(), qsizetype(s.size())); }

std::vector<ImuSample> decode(const QByteArray& bytes) {
  io::StreamDecoder dec;
  std::vector<ImuSample> out;
  dec.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                     std::size_t(bytes.size())),
           out);
  dec.finish(out);
  return out;
}

}  // namespace

class TstLinkRecorder : public QObject {
  Q_OBJECT
 private slots:
  void filesAreReadableAtEveryFlush();
  void cutShortFilesSayHowFarTheyGo();
  void killDashNineLosesAtMostTheLastSecond();
  void diskFullIsSaidAndStreamingContinues();
  void unwritableFolderIsSaidAtOnce();
  void rawCaptureReplaysToTheSameSamples();
  void outageIsAGapRecordOnTheCaptureTimeBase();
  void moduleClockIsKeptWhenItShowsTheOutage();
};

void TstLinkRecorder::filesAreReadableAtEveryFlush() {
  QTemporaryDir dir;
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = dir.filePath("walk.csv");
  cfg.rawPath = dir.filePath("walk.raw");
  cfg.sourceName = "test";
  cfg.flushIntervalMs = 50;
  QSignalSpy errors(&rec, &Recorder::errorOccurred);
  QVERIFY(rec.start(cfg));
  const auto samples = someSamples(300);
  const Metadata info{{"model", "FM9"}, {"fw", "1.4.2"}};
  for (int i = 0; i < 30; ++i) {
    rec.appendRaw(QByteArray(100, char(i)), 1000 + i);
    rec.appendSamples(std::span(samples).subspan(std::size_t(i) * 10, 10), info, 100.0);
  }
  QTest::qWait(200);  // the timer flushed; nothing is closed: as after a crash
  const LogRecovery log = recoverLog(cfg.logPath);
  QCOMPARE(log.log.samples.size(), std::size_t(300));
  QVERIFY(!log.truncatedLastLine);
  QCOMPARE(metaValue(log.log.meta, "device"), std::string("model=FM9;fw=1.4.2"));
  QCOMPARE(log.log.rateHz, 100.0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    QCOMPARE(log.log.samples[i].acc, samples[i].acc);
    QCOMPARE(log.log.samples[i].mag, samples[i].mag);
  }
  const RawCapture cap = readRawCapture(cfg.rawPath);
  QVERIFY2(cap.error.isEmpty(), qPrintable(cap.error));
  QCOMPARE(cap.records.size(), std::size_t(30));
  QVERIFY(!cap.truncated);
  QCOMPARE(cap.records[7].hostTimeUs, qint64(1007));
  QCOMPARE(cap.records[7].data, QByteArray(100, char(7)));
  QCOMPARE(metaValue(cap.header, "source"), std::string("test"));
  rec.stop();
  QCOMPARE(errors.count(), 0);
  QCOMPARE(rec.counters().samples, std::uint64_t(300));
}

void TstLinkRecorder::cutShortFilesSayHowFarTheyGo() {
  QTemporaryDir dir;
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = dir.filePath("walk.csv");
  cfg.rawPath = dir.filePath("walk.raw");
  QVERIFY(rec.start(cfg));
  const auto samples = someSamples(50);
  for (int i = 0; i < 10; ++i) rec.appendRaw(QByteArray(64, 'x'), i);
  rec.appendSamples(samples, {}, 100.0);
  rec.stop();

  chop(cfg.rawPath, 5);  // the last record loses its tail
  RawCaptureReader reader;
  QVERIFY(reader.open(cfg.rawPath));
  int n = 0;
  while (reader.next()) ++n;
  QCOMPARE(n, 9);
  QVERIFY(reader.truncated());
  QCOMPARE(reader.fileBytes() - reader.goodBytes(), qint64(12 + 64 - 5));
  QVERIFY2(reader.summary().contains("truncated"), qPrintable(reader.summary()));

  chop(cfg.logPath, 7);  // the last row loses its end (and its newline)
  const LogRecovery log = recoverLog(cfg.logPath);
  QVERIFY(log.truncatedLastLine);
  QCOMPARE(log.log.samples.size(), std::size_t(49));
  QVERIFY2(log.summary.contains("cut short"), qPrintable(log.summary));

  QFile junk(dir.filePath("junk.raw"));
  QVERIFY(junk.open(QIODevice::WriteOnly));
  junk.write("not a capture");
  junk.close();
  RawCaptureReader bad;
  QVERIFY(!bad.open(junk.fileName()));
  QVERIFY(bad.error().contains("FNRAW1"));
}

void TstLinkRecorder::killDashNineLosesAtMostTheLastSecond() {
  QTemporaryDir dir;
  PtyServer pty;
  std::string err;
  QVERIFY2(pty.open(&err), err.c_str());
  VirtualModuleConfig vcfg;
  VirtualModule module(VirtualModule::simulatedWalk("paper", 100.0, 3), vcfg);
  QProcess rec;
  rec.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  rec.start(qEnvironmentVariable("FOOTNAV_CLI", FOOTNAV_CLI),
            {"record", "--port", QString::fromStdString(pty.slavePath()), "--out",
             dir.filePath("k.csv"), "--raw", dir.filePath("k.raw")});
  QVERIFY(rec.waitForStarted());
  QTRY_VERIFY_WITH_TIMEOUT(pty.readerConnected(), 5000);
  std::string out;
  module.connectionStarted(out);
  module.produce(5.0, out);  // 500 samples
  while (!out.empty()) {
    QVERIFY(pty.writeSome(out));
    QTest::qWait(2);
  }
  QTest::qWait(1500);  // more than a flush interval and a sync
  rec.kill();          // SIGKILL: no chance to close anything
  QVERIFY(rec.waitForFinished());
  const LogRecovery log = recoverLog(dir.filePath("k.csv"));
  QCOMPARE(log.log.samples.size(), std::size_t(500));
  const RawCapture cap = readRawCapture(dir.filePath("k.raw"));
  QVERIFY2(cap.error.isEmpty(), qPrintable(cap.error));
  QVERIFY(!cap.truncated);
  QCOMPARE(decode(cap.bytes()).size(), std::size_t(500));
}

void TstLinkRecorder::diskFullIsSaidAndStreamingContinues() {
  QTemporaryDir dir;
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = "/dev/full";  // every write: ENOSPC
  cfg.rawPath = dir.filePath("ok.raw");
  cfg.flushIntervalMs = 20;
  QSignalSpy errors(&rec, &Recorder::errorOccurred);
  QVERIFY(rec.start(cfg));
  const auto samples = someSamples(100);
  rec.appendSamples(samples, {}, 100.0);
  rec.appendRaw("abc", 1);
  QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, 1000);
  QVERIFY2(errors.at(0).at(0).toString().contains("disk is full"),
           qPrintable(errors.at(0).at(0).toString()));
  for (int i = 0; i < 5; ++i) {  // streaming goes on; the error is not repeated
    rec.appendSamples(samples, {}, 100.0);
    rec.appendRaw("def", 2 + i);
    QTest::qWait(30);
  }
  QCOMPARE(errors.count(), 1);
  QCOMPARE(rec.counters().samples, std::uint64_t(600));
  rec.stop();
  QVERIFY(rec.counters().logBytesDropped > 0);
  QCOMPARE(readRawCapture(cfg.rawPath).records.size(), std::size_t(6));
}

void TstLinkRecorder::unwritableFolderIsSaidAtOnce() {
  QTemporaryDir dir;
  QFile plain(dir.filePath("plain"));
  QVERIFY(plain.open(QIODevice::WriteOnly));
  plain.close();
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = dir.filePath("plain/sub/walk.csv");  // a folder that cannot exist
  cfg.rawPath = dir.filePath("walk.raw");
  QSignalSpy errors(&rec, &Recorder::errorOccurred);
  QVERIFY(!rec.start(cfg));
  QCOMPARE(errors.count(), 1);
  QVERIFY2(errors.at(0).at(0).toString().contains("Streaming continues"),
           qPrintable(errors.at(0).at(0).toString()));
  rec.appendRaw("still here", 5);
  rec.appendSamples(someSamples(3), {}, 100.0);
  rec.stop();
  QCOMPARE(readRawCapture(cfg.rawPath).records.size(), std::size_t(1));

  if (::geteuid() != 0) {  // root writes anywhere
    QVERIFY(QDir(dir.path()).mkdir("ro"));
    QVERIFY(::chmod(qPrintable(dir.filePath("ro")), 0555) == 0);
    Recorder ro;
    QSignalSpy roErrors(&ro, &Recorder::errorOccurred);
    RecorderConfig c2;
    c2.logPath = dir.filePath("ro/walk.csv");
    QVERIFY(!ro.start(c2));
    QVERIFY(roErrors.at(0).at(0).toString().contains("not writable"));
  }
}

void TstLinkRecorder::rawCaptureReplaysToTheSameSamples() {
  QTemporaryDir dir;
  VirtualModuleConfig vcfg;
  vcfg.faults = VirtualFaults::parse("garbage=0.02,badcrc=0.02");
  VirtualModule module(VirtualModule::simulatedWalk("paper", 100.0, 5), vcfg);
  std::string bytes;
  module.connectionStarted(bytes);
  module.produce(3.0, bytes);
  Recorder rec;
  RecorderConfig cfg;
  cfg.rawPath = dir.filePath("r.raw");
  QVERIFY(rec.start(cfg));
  const QByteArray all = bytesOf(bytes);
  for (qsizetype at = 0, i = 0; at < all.size(); at += 333, ++i)
    rec.appendRaw(all.mid(at, 333), i * 20000);
  rec.stop();
  const auto expected = decode(all);

  RawReplaySource replay(cfg.rawPath, 0.0);
  QByteArray got;
  connect(&replay, &ByteSource::bytesArrived, [&](const QByteArray& d, qint64) { got += d; });
  QSignalSpy done(&replay, &ByteSource::finished);
  QVERIFY(replay.open());
  QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 5000);
  QCOMPARE(got, all);
  const auto replayed = decode(got);
  QCOMPARE(replayed.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) QCOMPARE(replayed[i].acc, expected[i].acc);

  RawReplaySource paced(cfg.rawPath, 4.0);  // recorded span 0.9 s: about 0.23 s at 4x
  QSignalSpy pacedDone(&paced, &ByteSource::finished);
  QElapsedTimer clock;
  clock.start();
  QVERIFY(paced.open());
  QTRY_COMPARE_WITH_TIMEOUT(pacedDone.count(), 1, 5000);
  QVERIFY2(clock.elapsed() >= 180, "a paced replay keeps the recorded pace");
}

namespace {
/// Samples of a module whose clock started `t0` s before the recording.
std::vector<ImuSample> moduleSamples(int n, double t0, std::uint64_t seq0) {
  std::vector<ImuSample> out = someSamples(n);
  for (ImuSample& s : out) {
    s.t += t0;
    s.seq += seq0;
    s.acc = Vec3(0.0, 0.0, 9.81);  // still: the pipeline sees stance everywhere
    s.gyr = Vec3::Zero();
  }
  return out;
}

struct OutageRun {
  io::WalkLog log;
  RecorderCounters counters;
  QByteArray text;  ///< the log file
  RawCapture capture;
  qint64 startUs = 0;  ///< the capture's monotonic_us_at_start
};

/// Records `before`, an outage (down at `downS`, up at `upS`) and `after`;
/// the batches' last bytes arrive at `beforeS` and `afterS` (s from the start).
OutageRun recordOutage(const std::vector<ImuSample>& before, const std::vector<ImuSample>& after,
                       double beforeS, double downS, double upS, double afterS) {
  QTemporaryDir dir;
  Recorder rec;
  RecorderConfig cfg;
  cfg.logPath = dir.filePath("walk.csv");
  cfg.rawPath = dir.filePath("walk.fnraw");
  OutageRun r;
  if (!rec.start(cfg)) return r;
  r.startUs = std::stoll(metaValue(readRawCapture(cfg.rawPath).header, "monotonic_us_at_start"));
  auto at = [&](double s) { return r.startUs + static_cast<qint64>(std::llround(s * 1e6)); };
  rec.appendSamples(before, {}, 100.0, at(beforeS));
  rec.connectionChanged(false, QStringLiteral("unplugged"), at(downS));
  rec.connectionChanged(true, QStringLiteral("plugged in"), at(upS));
  rec.appendSamples(after, {}, 100.0, at(afterS));
  rec.stop();
  r.counters = rec.counters();
  r.log = io::readLog(cfg.logPath.toStdString());
  QFile f(cfg.logPath);
  if (f.open(QIODevice::ReadOnly)) r.text = f.readAll();
  r.capture = readRawCapture(cfg.rawPath);
  return r;
}
}  // namespace

// Issue 15: an unplug of ~8 s while the module's clock and seq stood still
// (t ran on without a break and "lost 0"): the log has a `# gap:` line, t
// jumps by the outage's host time, the reader counts the outage's samples,
// the pipeline's gap handling sees the gap, and t is on the capture's time
// base (the recording started 59.74 s into the module's clock; t starts at
// the first sample's arrival, not at 59.74).
void TstLinkRecorder::outageIsAGapRecordOnTheCaptureTimeBase() {
  const auto before = moduleSamples(100, 59.74, 5974);
  const auto after = moduleSamples(100, 59.74 + 1.0, 5974 + 100);  // paused: no jump
  // The last sample before arrived at 1.5 s; unplugged at 1.6 s, back at 9.6 s.
  const OutageRun run = recordOutage(before, after, 1.5, 1.6, 9.6, 10.6);
  QCOMPARE(run.counters.gaps, std::uint64_t(1));
  const io::WalkLog& log = run.log;
  QCOMPARE(log.samples.size(), std::size_t(200));
  QCOMPARE(log.stats.recordedGaps, std::size_t(1));
  // One time base: the last sample before the outage at its arrival (1.5 s).
  QVERIFY2(std::abs(log.samples[99].t - 1.5) < 1e-6,
           qPrintable(QString::number(log.samples[99].t)));
  QVERIFY(std::abs(log.samples[0].t - 0.51) < 1e-6);
  // Across the outage: the host's 8.11 s (10.6 s less the batch's 0.99 s, less 1.5 s).
  const double jump = log.samples[100].t - log.samples[99].t;
  QVERIFY2(std::abs(jump - 8.11) < 1e-6, qPrintable(QString::number(jump, 'f', 6)));
  QCOMPARE(log.stats.gaps, std::size_t(1));
  QCOMPARE(log.stats.lostSamples, std::size_t(810));  // seq ran on: the record's count
  QCOMPARE(run.counters.gapLostSamples, std::uint64_t(810));
  QVERIFY2(run.text.contains("# gap: from_s=1.500000, to_s=9.610000, lost_samples=810, "
                             "t_offset_s=-51.130000, cause=unplugged\n"),
           run.text.left(600).constData());
  QVERIFY(run.text.contains("# t_offset_s: -59.230000\n"));
  // The capture has the outage's events at the same times.
  QStringList events;
  for (const RawRecord& r : run.capture.records) {
    if (r.event) {
      events << QStringLiteral("%1 %2")
                    .arg(double(r.hostTimeUs - run.startUs) * 1e-6, 0, 'f', 1)
                    .arg(QString::fromUtf8(r.data));
    }
  }
  QCOMPARE(events, QStringList({QStringLiteral("1.6 disconnected: unplugged"),
                                QStringLiteral("9.6 connected: plugged in")}));
  // The navigation's gap handling sees it.
  Pipeline pipe(PipelineConfig{}, StartPose{}, 100.0);
  std::vector<NavEpoch> out;
  pipe.push(std::span<const ImuSample>(log.samples), out);
  pipe.finish(out);
  QCOMPARE(pipe.counters().gaps, std::size_t(1));
  QVERIFY(pipe.counters().gapSeconds > 8.0);
}

// The virtual module's unplug: its clock and seq run on while the cable is
// out. The module's times are kept exactly (one offset for the whole file),
// the gap line is still written, and its count is the seq jump.
void TstLinkRecorder::moduleClockIsKeptWhenItShowsTheOutage() {
  const auto before = moduleSamples(100, 0.0, 0);
  const auto after = moduleSamples(100, 3.0, 300);  // 2 s of samples missing
  const OutageRun run = recordOutage(before, after, 1.0, 1.1, 2.9, 4.0);
  const io::WalkLog& log = run.log;
  QCOMPARE(log.samples.size(), std::size_t(200));
  const double offset = std::stod(metaValue(log.meta, "t_offset_s"));
  QVERIFY(std::abs(offset - 0.01) < 1e-6);
  for (std::size_t i = 0; i < 100; ++i) {
    QVERIFY(std::abs(log.samples[i].t - offset - before[i].t) < 1e-6);
    QVERIFY(std::abs(log.samples[100 + i].t - offset - after[i].t) < 1e-6);
  }
  QVERIFY(!run.text.contains("t_offset_s="));  // the module's clock is kept: no new offset
  QCOMPARE(log.stats.recordedGaps, std::size_t(1));
  QCOMPARE(log.stats.lostSamples, std::size_t(200));
  QCOMPARE(run.counters.gapLostSamples, std::uint64_t(200));
}

QTEST_GUILESS_MAIN(TstLinkRecorder)
#include "tst_link_recorder.moc"
