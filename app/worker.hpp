// The worker (architecture.md, "Worker"): a QObject living in its own
// QThread that owns the source, the link session (link::LinkSession, the
// decoding, protocols and host conversation footnav-cli's link has), the run
// host and the recorder. It appends to the Walk and publishes a WorkerStatus
// at about 30 Hz, never per sample. Every slot is called queued (WorkerHost
// does it); nothing here touches a widget.
#pragma once

#include "app/link/link_session.hpp"
#include "app/link/recorder.hpp"
#include "app/map_stage.hpp"
#include "app/replay_source.hpp"
#include "app/sources.hpp"
#include "app/walk.hpp"
#include "nav/io/log_io.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace footnav::app {

class TruthInterpolator;

/// What opening a file uses besides the log itself (empty = look beside it).
struct LoadRequest {
  QString path;
  QString truthPath;  ///< footnav truth or UCR positionGt.csv
  QString checkpointsPath;
  io::LogFormat format = io::LogFormat::Auto;
  std::optional<io::Foot> foot;  ///< UCR truth columns (default: from the file name)
  /// Look beside the file for its truth and checkpoints (the Open dialog);
  /// `footnav FILE --export` takes only what is named, as `process` does.
  bool findReferences = true;
};

/// A message for the window's banner (never a modal dialog).
struct Notice {
  enum class Level { Info, Warning, Error };
  enum class Kind { General, Disconnected, Reconnected, BadData, Load, Recording };
  Level level = Level::Info;
  Kind kind = Kind::General;
  QString text;
};

/// Snapshot of the worker for the status bar, toolbar and timeline (~30 Hz).
struct WorkerStatus {
  enum class Mode { Idle, Loading, Live, Replay };
  Mode mode = Mode::Idle;
  QString sourceName;
  bool connected = false;
  double loadFraction = 0.0;  ///< 0..1 while Loading
  QString loadStage;          ///< "Reading", "Processing"
  quint64 samples = 0;
  quint64 epochs = 0;
  double rateHz = 0.0;  ///< measured over the last second (live), file rate (replay)
  ReceiverCounters counters;
  /// The live link's counters as footnav-cli prints them (LinkSession::countersLine);
  /// kept after a disconnect, empty for a file.
  QString countersLine;
  double stanceFraction = 0.0;  ///< last 10 s (live) or whole walk (replay)
  footnav::RunCounters nav;     ///< gaps held over, stance watchdog (Pipeline::counters)
  bool stanceWarning = false;   ///< stance fraction stayed near zero
  bool recording = false;
  qint64 recordingMs = 0;
  qint64 recordingBytes = 0;
  QString recordingPath;
  double playhead = 0.0;  ///< s (replay: the playhead; live: the newest sample)
  bool playing = false;
  double speed = 1.0;
  double walkStart = 0.0;
  double walkEnd = 0.0;
  quint64 seekGeneration = 0;  ///< the last seek the worker applied
  /// Who the device said it is (x-IMU3: "x-IMU3 0F00DF00, firmware v1.0, 400 Hz binary").
  QString device;
  quint64 clippedSamples = 0;  ///< accelerometer at its range (x-IMU3 live or file)
  /// Samples and records the walk's stores refused because they were full
  /// (ChunkedStore::dropped): never silent, a banner says it when it grows.
  quint64 droppedRecords = 0;
};

class Worker : public QObject {
  Q_OBJECT
 public:
  explicit Worker(SourceFactory factory = defaultSourceFactory(), QObject* parent = nullptr);
  ~Worker() override;

  /// Any thread: asks a running load or re-run to stop at the next sample.
  void requestCancel() { m_cancel.store(true); }

 public slots:
  /// Loads (any layout of log-format.md, x-io, UCR, FNRAW1 captures), then
  /// processes the whole walk; progress at ~30 Hz; loadFinished at the end.
  void openFile(const footnav::app::LoadRequest& request);
  /// Opens a live source; the walk grows as bytes arrive.
  void startLive(const footnav::app::SourceSpec& spec);
  /// Opens the live source again after a disconnect (same walk).
  void reconnect();
  /// Closes the live source; the walk stays (and becomes replayable).
  void stopLive();
  void setConfig(const footnav::PipelineConfig& cfg);
  /// New epochs for the same samples with `cfg` (architecture.md "Walk").
  void rerun(const footnav::PipelineConfig& cfg);
  void play();
  void pause();
  void setSpeed(double speed);
  void seek(double t, quint64 generation);
  /// Records the live link to BASE.csv (samples) and BASE.fnraw (bytes as received).
  void startRecording(const QString& basePath);
  void stopRecording();
  /// Stops everything; called before the thread quits.
  void shutdown();
  /// Map estimator (issue 14, app/map_stage.hpp): the plan's walls and start
  /// pose; every run started after this uses it.
  void setMapSetup(const footnav::app::MapSetup& setup) { m_mapSetup = setup; }

 signals:
  void walkStarted(std::shared_ptr<footnav::app::Walk> walk);
  void runStarted(std::shared_ptr<footnav::app::Run> run);
  void statusChanged(const footnav::app::WorkerStatus& status);
  void notice(const footnav::app::Notice& notice);
  void loadFinished(bool ok, const QString& message);
  void rerunFinished(bool ok, const QString& message);

 private:
  class Processor;
  /// The link session's decoded samples: to the walk and the run host.
  void onSamples(std::span<const ImuSample> batch);
  void onConnection(bool connected, const QString& message);
  void onSourceError(const QString& message);
  void publishStatus();
  void publishLoadProgress(double fraction, const QString& stage, bool force = false);
  void closeSource();
  void finishLiveWalk();
  void startRun(const PipelineConfig& cfg);
  bool processStored(std::size_t count, double from, double to, const QString& stage);
  void updateLiveStats();
  /// The session's counters into the walk and the status (lost samples with the outages').
  void takeLinkCounters(const io::DecoderCounters& c);

  SourceFactory m_factory;
  PipelineConfig m_config;
  std::unique_ptr<link::ByteSource> m_source;
  std::unique_ptr<link::LinkSession> m_session;  ///< on m_source (destroyed before it)
  SourceSpec m_spec;
  std::shared_ptr<Walk> m_walk;
  std::shared_ptr<Run> m_run;
  std::unique_ptr<Processor> m_processor;
  footnav::RunCounters m_noticedNav;  ///< what the last gap / watchdog notices said
  void noticeNavCounters();
  ReplaySource m_replay;
  QTimer m_statusTimer;
  QElapsedTimer m_progressClock;
  std::atomic<bool> m_cancel{false};
  WorkerStatus m_status;
  std::uint64_t m_runGeneration = 0;   ///< +1 for every new Run
  std::uint64_t m_stanceCountRun = 0;  ///< the run (generation) m_stanceCount counts
  std::size_t m_stanceCounted = 0;     ///< epochs counted of it
  std::size_t m_stanceCount = 0;       ///< of which in stance
  std::deque<std::pair<qint64, quint64>> m_rateWindow;  // (host ms, samples)
  QElapsedTimer m_hostClock;
  quint64 m_lastBad = 0;
  qint64 m_lastBadCheckMs = 0;
  qint64 m_lastBadNoticeMs = -1;
  qint64 m_lastSummaryMs = 0;
  std::unique_ptr<link::Recorder> m_recorder;
  link::LinkTimeBase m_linkTime;   // outages the module's clock does not show
  std::uint64_t m_outageLost = 0;  // their samples, added to the lost count
  QElapsedTimer m_recordingClock;
  MapSetup m_mapSetup;  ///< map estimator (issue 14)
};

/// Owns the worker's thread; calls into the worker queued. Lives in the GUI thread.
class WorkerHost : public QObject {
  Q_OBJECT
 public:
  explicit WorkerHost(SourceFactory factory = defaultSourceFactory(), QObject* parent = nullptr);
  ~WorkerHost() override;

  [[nodiscard]] Worker* worker() const { return m_worker; }
  void openFile(const LoadRequest& request);
  void startLive(const SourceSpec& spec);
  void reconnect();
  void stopLive();
  void rerun(const PipelineConfig& cfg);
  void setConfig(const PipelineConfig& cfg);
  void play();
  void pause();
  void setSpeed(double speed);
  /// Returns the generation the status will echo once the worker applied it.
  quint64 seek(double t);
  void startRecording(const QString& path);
  void stopRecording();
  void cancel() { m_worker->requestCancel(); }
  /// Worker::setMapSetup, queued (before the openFile / startLive / rerun it is for).
  void setMapSetup(const MapSetup& setup);

 private:
  QThread m_thread;
  Worker* m_worker;
  quint64 m_seekGeneration = 0;
};

/// Registers the types above for queued connections (idempotent).
void registerWorkerTypes();

}  // namespace footnav::app

Q_DECLARE_METATYPE(footnav::app::LoadRequest)
Q_DECLARE_METATYPE(footnav::app::SourceSpec)
Q_DECLARE_METATYPE(footnav::app::Notice)
Q_DECLARE_METATYPE(footnav::app::WorkerStatus)
Q_DECLARE_METATYPE(footnav::PipelineConfig)
Q_DECLARE_METATYPE(std::shared_ptr<footnav::app::Walk>)
Q_DECLARE_METATYPE(std::shared_ptr<footnav::app::Run>)
