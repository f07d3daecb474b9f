#include "app/worker.hpp"

#include "app/batch_handoff.hpp"

#include "app/reference.hpp"
#include "app/run_host.hpp"
#include "app/walk_file.hpp"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QMetaObject>

#include <algorithm>
#include <cmath>
#include <exception>
#include <span>

namespace footnav::app {

namespace {
constexpr int kStatusIntervalMs = 33;                 // ~30 Hz (architecture.md "Worker")
constexpr int kSummaryIntervalMs = 1000;              // Table 4 summary during a live walk
constexpr double kStanceWindowS = 10.0;               // stance fraction of the last 10 s
constexpr double kLowStanceFraction = 0.02;           // "near zero"
constexpr double kLowStanceSeconds = kStanceWindowS;  // for this long before warning

qint64 steadyUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

ReceiverCounters toCounters(const io::DecoderCounters& c) {
  ReceiverCounters r;
  r.bytes = c.bytes;
  r.framesOk = c.framesOk;
  r.crcErrors = c.crcErrors;
  r.lostSamples = c.lostSamples;
  r.rejectedSamples = c.rejectedSamples;
  r.badTextLines = c.badTextLines;
  r.bytesSkipped = c.bytesSkipped;
  return r;
}
}  // namespace

// ---------------------------------------------------------------------------
// Processor: one run of the run host (app/run_host.hpp, the same as
// `footnav-cli process` and `live`) and the sink that turns its epochs into
// the window's records (errors against the truth, stance intervals).

class Worker::Processor {
 public:
  Processor(const Walk& walk, std::shared_ptr<Run> run, const MapSetup& map)
      : m_walk(walk),
        m_run(std::move(run)),
        m_host(runSetupFor(walk, m_run->config()),
               [this](const std::vector<NavEpoch>& b) { consume(b); }),
        m_truth(&walk.truth, walk.truthPeriod),
        m_map(MapStage::make(map, walk, m_run)) {}

  /// A stored walk, whole (a file, its re-run): RunHost::runRecorded over the
  /// store. `progress(i)` is asked every block; false stops early.
  bool runStored(std::size_t count, const std::function<bool(std::size_t)>& progress) {
    return m_host.runRecorded(count, storeFetch(m_walk), m_walk.rateHz, m_walk.hasMag,
                              [&progress](std::size_t i, std::size_t) { return progress(i); });
  }

  /// A stream (live, or the re-run of a walk that was live): samples as they come.
  void push(std::span<const ImuSample> s, double announcedRateHz) {
    m_host.push(s, announcedRateHz);
  }
  void pushStored(std::size_t count, double rateHz) {
    m_host.pushStored(count, storeFetch(m_walk), rateHz);
  }

  /// The end of the walk (file) or of the stream.
  void finish(double announcedRateHz = 0.0) {
    m_host.finish(announcedRateHz);
    if (m_map) m_map->finish(m_walk.origin() == Walk::Origin::File);  // map estimator (issue 14)
    if (m_inStance) closeStance(m_run->epochs.size() - 1);
    updateSummary();
    m_run->complete.store(true);
  }

  [[nodiscard]] bool started() const { return m_host.started(); }
  [[nodiscard]] double rateHz() const { return m_host.rateHz(); }
  [[nodiscard]] const StartPose& start() const { return m_host.start(); }
  [[nodiscard]] RunCounters counters() const { return m_host.counters(); }

  void updateSummary() {
    m_run->setAlignment(m_host.alignment());
    m_run->setSummary(summarize(m_walk, *m_run, m_host.headingAligned()));
  }

 private:
  void consume(const std::vector<NavEpoch>& out) {
    if (m_map) m_map->push(out);  // map estimator (issue 14): the epochs the CLI's collector sees
    for (const NavEpoch& e : out) {
      const EpochRec r = toRecord(e);
      if (!m_run->epochs.append(r)) continue;  // counted (dropped()), shown by the worker
      const std::size_t index = m_run->epochs.size() - 1;
      if (!m_walk.truth.empty()) {
        if (const auto err = errorAt(r, m_truth)) m_run->errors.append(*err);
      }
      trackStance(r, index);
    }
  }

  void trackStance(const EpochRec& r, std::size_t index) {
    const bool stance = r.has(kFlagStance);
    if (stance && !m_inStance) {
      m_inStance = true;
      m_stanceStart = index;
    } else if (!stance && m_inStance) {
      closeStance(index - 1);
    }
  }

  void closeStance(std::size_t last) {
    m_inStance = false;
    StanceRec s;
    s.first = static_cast<std::uint32_t>(m_stanceStart);
    s.last = static_cast<std::uint32_t>(last);
    s.t0 = m_run->epochs[m_stanceStart].t;
    s.t1 = m_run->epochs[last].t;
    m_run->stances.append(s);
  }

  const Walk& m_walk;
  std::shared_ptr<Run> m_run;
  RunHost m_host;
  TruthInterpolator m_truth;
  std::unique_ptr<MapStage> m_map;  ///< map estimator (issue 14); null when off
  bool m_inStance = false;
  std::size_t m_stanceStart = 0;
};

// ---------------------------------------------------------------------------

Worker::Worker(SourceFactory factory, QObject* parent)
    : QObject(parent), m_factory(std::move(factory)), m_statusTimer(this) {
  registerWorkerTypes();
  m_hostClock.start();
  m_statusTimer.setInterval(kStatusIntervalMs);
  m_statusTimer.setTimerType(Qt::PreciseTimer);
  connect(&m_statusTimer, &QTimer::timeout, this, &Worker::publishStatus);
}

Worker::~Worker() { shutdown(); }

void Worker::shutdown() {
  m_statusTimer.stop();
  stopRecording();
  closeSource();
}

void Worker::setConfig(const PipelineConfig& cfg) { m_config = cfg; }

void Worker::closeSource() {
  if (!m_source) return;
  if (m_session) m_session->stopStream();  // a module told to start on connect (OpenShoe)
  // The worker's own close is no hang-up: nothing more to say, count or record.
  m_source->disconnect();
  m_source->close();
  m_session.reset();
  m_source.reset();
}

void Worker::startRun(const PipelineConfig& cfg) {
  m_run = std::make_shared<Run>(cfg);
  ++m_runGeneration;
  m_walk->setRun(m_run);
  m_processor.reset();
  m_noticedNav = RunCounters{};
  emit runStarted(m_run);
}

// ----- Files ---------------------------------------------------------------

void Worker::publishLoadProgress(double fraction, const QString& stage, bool force) {
  if (!force && m_progressClock.isValid() && m_progressClock.elapsed() < kStatusIntervalMs) return;
  m_progressClock.restart();
  m_status.mode = WorkerStatus::Mode::Loading;
  m_status.loadFraction = fraction;
  m_status.loadStage = stage;
  m_status.samples = m_walk ? m_walk->samples.size() : 0;
  m_status.epochs = m_run ? m_run->epochs.size() : 0;
  emit statusChanged(m_status);
}

void Worker::openFile(const LoadRequest& req) {
  m_cancel.store(false);
  m_progressClock.invalidate();
  const QString name = QFileInfo(req.path).fileName();
  // A failed open leaves the previous state whole (walk, run, live link,
  // status): nothing is torn down until the new walk is read.
  const WorkerStatus before = m_status;
  const bool wasTimed = m_statusTimer.isActive();
  m_statusTimer.stop();
  WorkerStatus loading;
  loading.sourceName = name;
  m_status = loading;
  publishLoadProgress(0.0, tr("Reading"), true);

  QElapsedTimer clock;
  clock.start();
  WalkFile file;
  QString failure;
  try {
    WalkFileRequest wr;
    wr.path = req.path.toStdString();
    wr.read.format = req.format;
    wr.read.skipBadRows = true;  // skipped rows are counted and reported below, never silent
    wr.truthPath = req.truthPath.toStdString();
    wr.checkpointsPath = req.checkpointsPath.toStdString();
    wr.findReferences = req.findReferences;
    wr.truthFoot = req.foot;
    file = loadWalkFile(wr);
    if (file.log.samples.empty()) failure = tr("%1 holds no samples.").arg(name);
  } catch (const std::exception& e) {
    failure = tr("Could not open %1: %2").arg(name, QString::fromStdString(e.what()));
  }
  if (!failure.isEmpty()) {
    m_status = before;
    if (wasTimed) m_statusTimer.start();
    emit statusChanged(m_status);
    emit notice({Notice::Level::Error, Notice::Kind::Load, failure});
    emit loadFinished(false, failure);
    return;
  }
  stopRecording();
  closeSource();
  m_walk.reset();
  m_run.reset();
  m_processor.reset();
  io::WalkLog& log = file.log;

  auto walk = std::make_shared<Walk>(Walk::Origin::File, name);
  walk->source = req.path.toStdString();
  walk->meta = log.meta;
  walk->rateHz = nominalRateHz(log.rateHz, log.samples);
  walk->hasMag = log.hasMag;
  walk->truth = std::move(file.truth);
  walk->checkpoints = std::move(file.checkpoints);
  walk->start = startPose(runSetupFor(*walk, m_config), walk->hasMag);
  for (const std::string& n : file.notices) {
    emit notice({Notice::Level::Warning, Notice::Kind::Load, QString::fromStdString(n)});
  }
  m_status.clippedSamples = log.stats.clippedSamples;
  m_status.device = link::xImu3Summary(log.meta, log.rateHz);
  ReceiverCounters counters;
  counters.lostSamples = log.stats.lostSamples;
  counters.badTextLines = log.stats.badRows;
  counters.crcErrors = log.stats.streamDamaged;  // a capture's damaged records, as live
  walk->setCounters(counters);
  // Samples go compact first, then the reader's copy is freed (memory budget).
  for (const ImuSample& s : log.samples) walk->samples.append(toRecord(s));
  const io::LogStats stats = log.stats;
  walk->logStats = stats;
  log = io::WalkLog{};
  if (const std::string skipped = skippedRowsSentence(stats); !skipped.empty()) {
    emit notice({Notice::Level::Warning, Notice::Kind::BadData,
                 tr("%1: %2.").arg(name, QString::fromStdString(skipped))});
  }
  m_walk = walk;
  emit walkStarted(m_walk);
  startRun(m_config);
  const double readS = double(clock.nsecsElapsed()) * 1e-9;
  clock.restart();
  const bool ok = processStored(m_walk->samples.size(), 0.05, 1.0, tr("Processing"));
  const double processS = double(clock.nsecsElapsed()) * 1e-9;
  const double t0 = m_walk->samples[0].t;
  const double t1 = m_walk->samples[m_walk->samples.size() - 1].t;
  m_replay.reset(t0, t1);
  m_status.mode = WorkerStatus::Mode::Replay;
  m_status.loadFraction = 1.0;
  publishStatus();
  m_statusTimer.start();
  const QString msg = ok ? tr("%1 (%2): %3 samples, %4 s (read in %5 s, processed in %6 s)")
                               .arg(name, QString::fromStdString(file.kind))
                               .arg(m_walk->samples.size())
                               .arg(t1 - t0, 0, 'f', 1)
                               .arg(readS, 0, 'f', 2)
                               .arg(processS, 0, 'f', 2)
                         : tr("%1: processing cancelled").arg(name);
  emit loadFinished(ok, msg);
}

bool Worker::processStored(std::size_t count, double from, double to, const QString& stage) {
  m_processor = std::make_unique<Processor>(*m_walk, m_run, m_mapSetup);
  if (m_walk->origin() == Walk::Origin::Live) {
    // A walk that was live runs again as a stream, as it ran (the pipeline's
    // own prefilter; the rate it found), so a re-run with the same
    // parameters gives the same epochs.
    publishLoadProgress(from, stage, true);
    m_processor->pushStored(count, m_walk->rateHz);
    return true;
  }
  const bool done = m_processor->runStored(count, [&](std::size_t i) {
    if (m_cancel.load()) return false;
    publishLoadProgress(from + (to - from) * double(i) / double(count), stage);
    return true;
  });
  if (!done) return false;
  m_processor->finish();
  return true;
}

void Worker::rerun(const PipelineConfig& cfg) {
  m_config = cfg;
  if (!m_walk || m_walk->samples.empty()) {
    emit rerunFinished(false, tr("There is no walk to re-run."));
    return;
  }
  m_cancel.store(false);
  const WorkerStatus::Mode mode = m_status.mode;
  startRun(cfg);
  const bool ok = processStored(m_walk->samples.size(), 0.0, 1.0, tr("Re-running"));
  // A live walk whose link is closed is complete; one still streaming goes on.
  if (m_walk->origin() == Walk::Origin::Live && !m_source) m_processor->finish(m_walk->rateHz);
  m_status.mode = mode;
  publishStatus();
  emit rerunFinished(ok, ok ? tr("Re-run done.") : tr("Re-run cancelled."));
}

// ----- Live ----------------------------------------------------------------

void Worker::startLive(const SourceSpec& spec) {
  stopRecording();
  closeSource();
  m_spec = spec;
  m_status = WorkerStatus{};
  m_rateWindow.clear();
  m_lastBad = 0;
  m_lastBadCheckMs = 0;
  m_lastBadNoticeMs = -1;
  m_linkTime.start(steadyUs());  // issue 15: outages count as lost samples
  m_outageLost = 0;
  if (spec.kind == SourceSpec::Kind::Demo && spec.protocol == link::LinkProtocol::OpenShoe) {
    m_spec.protocol = link::LinkProtocol::Fnb1;  // the virtual module speaks FNB1 and x-IMU3
    emit notice({Notice::Level::Info, Notice::Kind::General,
                 tr("The demo's virtual module speaks FNB1 and x-IMU3, not OpenShoe: it streams "
                    "FNB1.")});
  }
  m_run.reset();
  m_processor.reset();
  try {
    m_source = m_factory(m_spec);
  } catch (const std::exception& e) {
    m_source.reset();
    emit notice({Notice::Level::Error, Notice::Kind::General, QString::fromStdString(e.what())});
  }
  if (!m_source) {
    m_status.mode = WorkerStatus::Mode::Idle;
    emit statusChanged(m_status);
    return;
  }
  auto walk = std::make_shared<Walk>(Walk::Origin::Live, m_source->description());
  if (spec.kind == SourceSpec::Kind::Demo) {
    // The virtual module walks the paper's route: its truth is the simulator's.
    const sim::SimResult sim = sim::simulate(demoSimConfig(spec.demoRateHz));
    walk->truth = sim.truth;
    for (const Checkpoint& c : sim.route) {  // the office's labelled points: start, end
      if (!c.label.empty()) walk->checkpoints.push_back(c);
    }
    walk->hasMag = sim.log.hasMag;
    const std::size_t n = sim.log.samples.size();
    if (spec.demoLoop && n > 1) {
      // One pass lasts its samples' span plus one period (VirtualModule: sample n of
      // loop k is due at t_n + k * duration).
      walk->truthPeriod = sim.log.samples[n - 1].t - sim.log.samples[0].t + 1.0 / sim.log.rateHz;
    }
    walk->start = startPose(runSetupFor(*walk, m_config), walk->hasMag);
  }
  walk->source = m_source->description().toStdString();
  m_walk = walk;
  // The link as footnav-cli live has it (app/link/link_session.hpp): the
  // protocol, OpenShoe's acknowledgements, the x-IMU3 conversation, the recording.
  m_session =
      std::make_unique<link::LinkSession>(m_source.get(), m_spec.encoding, m_recorder.get());
  m_session->configure(m_spec, true);
  m_session->setSampleSink([this](std::span<const ImuSample> b) { onSamples(b); });
  connect(m_session.get(), &link::LinkSession::problem, this, [this](const QString& s) {
    emit notice({Notice::Level::Warning, Notice::Kind::General, s});
  });
  m_status.mode = WorkerStatus::Mode::Live;
  m_status.sourceName = m_source->description();
  connect(m_source.get(), &link::ByteSource::connectionChanged, this, &Worker::onConnection);
  connect(m_source.get(), &link::ByteSource::errorOccurred, this, &Worker::onSourceError);
  emit walkStarted(m_walk);
  m_statusTimer.start();
  if (!m_source->open()) {
    m_status.connected = false;
  } else {
    m_status.connected = m_source->isOpen();
  }
  publishStatus();
}

void Worker::reconnect() {
  if (!m_source) {
    if (m_walk && m_walk->origin() == Walk::Origin::Live) startLive(m_spec);
    return;
  }
  if (!m_source->isOpen()) m_source->open();
  m_status.connected = m_source->isOpen();
  publishStatus();
}

void Worker::stopLive() {
  if (!m_source) return;
  finishLiveWalk();
  closeSource();
}

void Worker::finishLiveWalk() {
  if (!m_walk || m_walk->origin() != Walk::Origin::Live || !m_session) return;
  m_session->finish();                      // a last text line, through onSamples; the recording
  takeLinkCounters(m_session->counters());  // as the link ends
  if (m_processor) {
    const double announced = m_session->announcedRateHz();
    m_processor->finish(announced);
    if (m_walk->rateHz <= 0) {
      m_walk->rateHz = m_processor->rateHz();
      m_walk->start = m_processor->start();
    }
    m_processor.reset();
  }
  m_status.connected = false;
  const std::size_t n = m_walk->samples.size();
  if (n > 0) {
    m_replay.reset(m_walk->samples[0].t, m_walk->samples[n - 1].t);
    m_status.mode = WorkerStatus::Mode::Replay;
  } else {
    m_status.mode = WorkerStatus::Mode::Idle;
  }
  publishStatus();
}

void Worker::onSamples(std::span<const ImuSample> batch) {
  if (!m_walk || batch.empty()) return;
  const qint64 hostTimeUs = m_session->arrivalUs();
  const double announced = m_session->announcedRateHz();
  if (const auto gap = m_linkTime.take(batch, hostTimeUs, announced); gap && gap->reanchored)
    m_outageLost += gap->lost;  // the module's clock and seq did not show it
  for (const ImuSample& s : batch) m_walk->samples.append(toRecord(s));
  m_walk->lastArrivalUs.store(hostTimeUs > 0 ? hostTimeUs : steadyUs());
  if (!m_processor) {
    startRun(m_config);
    m_processor = std::make_unique<Processor>(*m_walk, m_run, m_mapSetup);
  }
  // The run host holds the first samples until the rate is known (announced
  // by the module, else from their spacing), as `footnav-cli live` does.
  m_processor->push(batch, announced);
  if (m_processor->started() && m_walk->rateHz <= 0) {
    m_walk->rateHz = m_processor->rateHz();
    m_walk->start = m_processor->start();
  }
}

void Worker::onConnection(bool connected, const QString& message) {
  m_status.connected = connected;
  // The session (connected first) has asked an x-IMU3 again and told the recording.
  if (!connected) m_linkTime.disconnected(steadyUs(), message);
  if (connected) {
    emit notice({Notice::Level::Info, Notice::Kind::Reconnected, message});
  } else {
    emit notice({Notice::Level::Error, Notice::Kind::Disconnected, message});
  }
  publishStatus();
}

void Worker::onSourceError(const QString& message) {
  emit notice({Notice::Level::Error, Notice::Kind::General, message});
}

// ----- Replay --------------------------------------------------------------

void Worker::play() {
  if (m_status.mode != WorkerStatus::Mode::Replay) return;
  m_replay.play();
  publishStatus();
}

void Worker::pause() {
  m_replay.pause();
  publishStatus();
}

void Worker::setSpeed(double speed) {
  m_replay.setSpeed(speed);
  publishStatus();
}

void Worker::seek(double t, quint64 generation) {
  m_replay.seek(t);
  m_status.seekGeneration = generation;
  publishStatus();
}

// ----- Recording -----------------------------------------------------------

void Worker::startRecording(const QString& basePath) {
  stopRecording();
  link::RecorderConfig cfg;
  QString base = basePath;
  if (base.endsWith(QLatin1String(".csv"))) base.chop(4);
  cfg.logPath = base + QStringLiteral(".csv");
  cfg.rawPath = base + QStringLiteral(".fnraw");
  cfg.sourceName = m_source ? m_source->description() : QString();
  m_recorder = std::make_unique<link::Recorder>();
  connect(m_recorder.get(), &link::Recorder::errorOccurred, this, [this](const QString& text) {
    emit notice({Notice::Level::Error, Notice::Kind::Recording, text});
  });
  m_recorder->start(cfg);  // a file that fails is said by errorOccurred; the other carries on
  if (m_session) m_session->setRecorder(m_recorder.get());
  m_recordingClock.start();
  m_status.recordingPath = cfg.logPath;
  publishStatus();
}

void Worker::stopRecording() {
  if (!m_recorder) return;
  if (m_session) m_session->setRecorder(nullptr);
  m_recorder->stop();
  m_recorder.reset();
  m_status.recording = false;
}

// ----- Status --------------------------------------------------------------

void Worker::takeLinkCounters(const io::DecoderCounters& c) {
  ReceiverCounters rc = toCounters(c);
  rc.lostSamples += m_outageLost;
  m_walk->setCounters(rc);
  m_status.countersLine = m_session->countersLine();
  m_status.clippedSamples = c.clippedSamples;
  if (const io::StreamDecoder& d = m_session->decoder(); d.xImu3() != nullptr) {
    m_status.device = link::xImu3Summary(d.deviceInfo(), d.announcedRateHz());
  }
}

void Worker::updateLiveStats() {
  const qint64 now = m_hostClock.elapsed();
  const quint64 n = m_walk ? m_walk->samples.size() : 0;
  m_rateWindow.emplace_back(now, n);
  while (m_rateWindow.size() > 2 && now - m_rateWindow.front().first > 1000) {
    m_rateWindow.pop_front();
  }
  const auto& [t0, n0] = m_rateWindow.front();
  m_status.rateHz = now > t0 ? 1000.0 * double(n - n0) / double(now - t0) : 0.0;
  if (m_session && m_walk) {
    const io::DecoderCounters c = m_session->counters();
    takeLinkCounters(c);
    // Bad data: one banner when errors keep coming, at most every 10 s.
    const quint64 bad = c.crcErrors + c.badTextLines + c.rejectedSamples;
    if (bad > m_lastBad + 10 && (m_lastBadNoticeMs < 0 || now - m_lastBadNoticeMs > 10000)) {
      m_lastBadNoticeMs = now;
      emit notice({Notice::Level::Warning, Notice::Kind::BadData,
                   tr("Bad data on the link: %1 CRC errors, %2 unparsable lines, %3 rejected "
                      "samples so far. Check the baud rate and the encoding.")
                       .arg(c.crcErrors)
                       .arg(c.badTextLines)
                       .arg(c.rejectedSamples)});
    }
    if (now - m_lastBadCheckMs >= 1000) {
      m_lastBad = bad;
      m_lastBadCheckMs = now;
    }
  }
  if (m_processor && now - m_lastSummaryMs > kSummaryIntervalMs) {
    m_lastSummaryMs = now;
    m_processor->updateSummary();
  }
}

namespace {
/// Stance fraction of the epochs in [tEnd - window, tEnd] (window <= 0: all).
double stanceFraction(const Run& run, std::size_t n, double window) {
  if (n == 0) return 0.0;
  const double tEnd = run.epochs[n - 1].t;
  const std::size_t i0 =
      window > 0 ? run.epochs.lowerBound(n, tEnd - window, [](const EpochRec& e) { return e.t; })
                 : 0;
  std::size_t stance = 0;
  for (std::size_t i = i0; i < n; ++i) stance += run.epochs[i].has(kFlagStance) ? 1 : 0;
  return n > i0 ? double(stance) / double(n - i0) : 0.0;
}
}  // namespace

void Worker::noticeNavCounters() {
  if (!m_processor) return;
  m_status.nav = m_processor->counters();
  const RunCounters& c = m_status.nav;
  if (c.gaps > m_noticedNav.gaps) {
    emit notice({Notice::Level::Warning, Notice::Kind::BadData,
                 tr("%n gap(s) in the data (%1 s in all, longest %2 s): nothing was integrated "
                    "across them; each track breaks there and resumes at the next stance.",
                    "", static_cast<int>(c.gaps))
                     .arg(c.gapSeconds, 0, 'f', 2)
                     .arg(c.longestGapSeconds, 0, 'f', 2)});
  }
  if (c.watchdogActions > m_noticedNav.watchdogActions) {
    emit notice({Notice::Level::Warning, Notice::Kind::General,
                 tr("Stance watchdog: the foot walked without an accepted stance for more than "
                    "1.5 strides; the detector threshold was raised (%n time(s) so far, longest "
                    "stretch without stance %1 s).",
                    "", static_cast<int>(c.watchdogActions))
                     .arg(c.longestNoStanceSeconds, 0, 'f', 2)});
  }
  m_noticedNav = c;
}

void Worker::publishStatus() {
  const bool live = m_status.mode == WorkerStatus::Mode::Live;
  if (live) updateLiveStats();
  noticeNavCounters();
  m_status.samples = m_walk ? m_walk->samples.size() : 0;
  m_status.counters = m_walk ? m_walk->counters() : ReceiverCounters{};
  const std::size_t ne = m_run ? m_run->epochs.size() : 0;
  m_status.epochs = ne;
  if (m_run && ne > 0) {
    if (live) {
      m_status.stanceFraction = stanceFraction(*m_run, ne, kStanceWindowS);
    } else {
      // The whole walk: counted once, then only the epochs added since (a
      // replayed hour would otherwise be scanned 30 times a second).
      if (m_stanceCountRun != m_runGeneration || m_stanceCounted > ne) {
        m_stanceCountRun = m_runGeneration;
        m_stanceCounted = 0;
        m_stanceCount = 0;
      }
      for (; m_stanceCounted < ne; ++m_stanceCounted) {
        m_stanceCount += m_run->epochs[m_stanceCounted].has(kFlagStance) ? 1 : 0;
      }
      m_status.stanceFraction = double(m_stanceCount) / double(ne);
    }
    const double tEnd = m_run->epochs[ne - 1].t;
    const double tStart = m_run->epochs[0].t;
    // The window is kLowStanceSeconds long, so a low fraction means "for that long".
    m_status.stanceWarning =
        m_status.stanceFraction < kLowStanceFraction && tEnd - tStart > kLowStanceSeconds;
  }
  if (m_walk && !m_walk->samples.empty()) {
    const std::size_t n = m_walk->samples.size();
    m_status.walkStart = m_walk->samples[0].t;
    m_status.walkEnd = m_walk->samples[n - 1].t;
  }
  if (m_status.mode == WorkerStatus::Mode::Replay) {
    m_status.playhead = m_replay.position();
    m_status.playing = m_replay.playing();
    m_status.speed = m_replay.speed();
    m_status.rateHz = m_walk ? m_walk->rateHz : 0.0;
  } else {
    m_status.playhead = m_status.walkEnd;
    m_status.playing = live;
  }
  const quint64 dropped =
      (m_walk ? m_walk->samples.dropped() : 0) +
      (m_run ? m_run->epochs.dropped() + m_run->errors.dropped() + m_run->stances.dropped() : 0);
  if (dropped > m_status.droppedRecords) {
    emit notice({Notice::Level::Error, Notice::Kind::General,
                 tr("The walk's store is full: %1 samples or records were not kept (the window "
                    "holds at most %2 samples; record long sessions with footnav-cli record).")
                     .arg(dropped)
                     .arg(ChunkedStore<SampleRec>::kCapacity)});
  }
  m_status.droppedRecords = dropped;
  m_status.recording = m_recorder != nullptr;
  if (m_recorder) {
    m_status.recordingMs = m_recordingClock.elapsed();
    const auto& cfg = m_recorder->config();
    m_status.recordingBytes = QFileInfo(cfg.logPath).size() + QFileInfo(cfg.rawPath).size();
  }
  emit statusChanged(m_status);
}

// ---------------------------------------------------------------------------

void registerWorkerTypes() {
  qRegisterMetaType<LoadRequest>();
  qRegisterMetaType<SourceSpec>();
  qRegisterMetaType<Notice>();
  qRegisterMetaType<WorkerStatus>();
  qRegisterMetaType<PipelineConfig>();
  qRegisterMetaType<std::shared_ptr<Walk>>();
  qRegisterMetaType<std::shared_ptr<Run>>();
}

WorkerHost::WorkerHost(SourceFactory factory, QObject* parent)
    : QObject(parent), m_worker(new Worker(std::move(factory))) {
  registerWorkerTypes();
  m_thread.setObjectName(QStringLiteral("footnav-worker"));
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  m_thread.start();
}

WorkerHost::~WorkerHost() {
  m_worker->requestCancel();
  QMetaObject::invokeMethod(m_worker, &Worker::shutdown, Qt::BlockingQueuedConnection);
  m_thread.quit();
  m_thread.wait(5000);
}

void WorkerHost::openFile(const LoadRequest& request) {
  m_worker->requestCancel();  // a running load gives way to the new one
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, request] { w->openFile(request); }, Qt::QueuedConnection);
}

void WorkerHost::startLive(const SourceSpec& spec) {
  m_worker->requestCancel();
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, spec] { w->startLive(spec); }, Qt::QueuedConnection);
}

void WorkerHost::reconnect() {
  QMetaObject::invokeMethod(m_worker, &Worker::reconnect, Qt::QueuedConnection);
}

void WorkerHost::stopLive() {
  QMetaObject::invokeMethod(m_worker, &Worker::stopLive, Qt::QueuedConnection);
}

void WorkerHost::rerun(const PipelineConfig& cfg) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, cfg] { w->rerun(cfg); }, Qt::QueuedConnection);
}

void WorkerHost::setConfig(const PipelineConfig& cfg) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, cfg] { w->setConfig(cfg); }, Qt::QueuedConnection);
}

void WorkerHost::play() {
  QMetaObject::invokeMethod(m_worker, &Worker::play, Qt::QueuedConnection);
}

void WorkerHost::pause() {
  QMetaObject::invokeMethod(m_worker, &Worker::pause, Qt::QueuedConnection);
}

void WorkerHost::setSpeed(double speed) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, speed] { w->setSpeed(speed); }, Qt::QueuedConnection);
}

quint64 WorkerHost::seek(double t) {
  const quint64 g = ++m_seekGeneration;
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, t, g] { w->seek(t, g); }, Qt::QueuedConnection);
  return g;
}

void WorkerHost::startRecording(const QString& path) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, path] { w->startRecording(path); }, Qt::QueuedConnection);
}

void WorkerHost::setMapSetup(const MapSetup& setup) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, setup] { w->setMapSetup(setup); }, Qt::QueuedConnection);
}

void WorkerHost::stopRecording() {
  QMetaObject::invokeMethod(m_worker, &Worker::stopRecording, Qt::QueuedConnection);
}

}  // namespace footnav::app
