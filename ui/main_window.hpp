// The ground-station window (issue 5): five dock panels over one Walk, a
// connection toolbar, a timeline, a status bar and a banner. The worker
// thread does all the work; this window reads the Walk on one ~30 Hz timer
// and moves one shared time cursor across every plot and the floor plan.
#pragma once

#include "app/export/geo_export.hpp"
#include "app/export/image_export.hpp"
#include "app/map_stage.hpp"
#include "app/settings.hpp"
#include "app/sources.hpp"
#include "app/worker.hpp"
#include "ui/panel.hpp"
#include "ui/plan_calibration.hpp"

#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QTimer>
#include <QToolButton>

#include <array>
#include <functional>
#include <memory>
#include <vector>

class QDockWidget;

namespace footnav::ui {

class AttitudePanel;
class Banner;
class ConnectionBar;
class ErrorsPanel;
class FloorPlanPanel;
class SettingsDialog;
class RawPanel;
class TimelineBar;
class ZuptPanel;

/// Where the demo's floor plan sits in the world (metres, ENU).
[[nodiscard]] QRectF demoPlanWorldRect();
inline const QString kDemoPlanPath = QStringLiteral(":/footnav/floorplan_demo.svg");

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(app::SourceFactory factory = app::defaultSourceFactory(),
                      app::PortEnumerator ports = link::systemPorts, QWidget* parent = nullptr);
  ~MainWindow() override;

  void openFile(const QString& path);
  void openRequest(const app::LoadRequest& request);
  void startDemo(double rateHz = 100.0, double speed = 1.0);
  void connectPort(const QString& port, qint32 baud = 921600,
                   io::Encoding encoding = io::Encoding::Auto);
  void startLive(const app::SourceSpec& spec);
  void disconnectSource();
  /// Restores the last session's geometry and dock layout (main.cpp calls it).
  void restoreLayout();
  /// 1600x1000, or the screen's available area when smaller, centred in it.
  void fitToScreen();
  void resetLayout();
  /// Moves the shared cursor as a click on a plot does.
  void setCursorTime(double t);
  /// One refresh now (the timer does this at ~30 Hz).
  void refreshNow();

  // ----- Issue 6: export, tuning, floor plans (docs/window.md "Working with walks").
  /// Track CSV (path = folder), GeoJSON, GPX or KML of the walk, off the GUI
  /// thread; the result sentence goes to the banner and `exportFinished`.
  void exportTracksTo(app::TrackFormat format, const QString& path);
  /// Why File ▸ Export ▸ `format` cannot run now (no walk; a geo format and
  /// no anchor, with how to set one), said before any file dialog; empty: it can.
  [[nodiscard]] QString trackExportRefusal(app::TrackFormat format) const;
  /// File ▸ Export ▸ `format` as the menu runs it (refusal first, then the file dialog).
  void askTrackExport(app::TrackFormat format);
  /// The one-page PDF report, with the floor plan and its calibration when loaded.
  void exportReportTo(const QString& path);
  /// The seed paper's Figures 8-17 and Tables 2-4 into `dir` (as `footnav-cli figures`).
  void exportPaperFiguresTo(const QString& dir);
  /// PNG or SVG (by suffix) of `widget` (nullptr: the whole window), on the GUI thread.
  app::ImageExportResult exportScreenshotTo(QWidget* widget, const QString& path);
  /// Edit > Settings: a non-modal dialog on the current parameters.
  SettingsDialog* openSettings();
  /// Re-runs the loaded walk with `cfg`; the current tracks become the "before" tracks.
  void applyConfig(const PipelineConfig& cfg);
  void dismissBefore();
  [[nodiscard]] const PipelineConfig& config() const { return m_config; }
  /// Loads a PNG, JPEG or SVG floor plan and the calibration saved beside it.
  bool openPlan(const QString& path);
  /// The calibration window for the loaded plan (nullptr without a plan).
  PlanCalibrationDialog* calibratePlan();
  void setPlanCalibration(const PlanCalibration& cal);
  [[nodiscard]] const PlanCalibration& planCalibration() const { return m_cal; }
  [[nodiscard]] const QString& planPath() const { return m_planPath; }
  bool openCheckpoints(const QString& path);
  bool saveCheckpoints(const QString& path);
  /// Ctrl+click adds a checkpoint there, Ctrl+Shift+click removes the nearest.
  void editCheckpointAt(const QPointF& world, bool remove);
  [[nodiscard]] const CheckpointEditor& checkpointEditor() const { return m_checkpoints; }
  /// Each checkpoint's distance (m) to the OEKF track, as the plan labels them.
  [[nodiscard]] const std::vector<double>& checkpointDistances() const { return m_cpDistances; }
  [[nodiscard]] QMenu* exportMenu() const { return m_exportMenu; }
  /// An interactive window asks before quitting with unsaved checkpoints
  /// (scripted runs and tests do not; main.cpp sets it).
  void setAskBeforeDiscarding(bool ask) { m_askBeforeDiscarding = ask; }
  /// Record starts at once into `FOLDER/walk-YYYYMMDD-HHmmss.csv` (+ `.fnraw`);
  /// FOLDER is the user's documents folder's `footnav`, or this one when set.
  void setRecordingFolder(const QString& dir) { m_recordingFolder = dir; }
  [[nodiscard]] QString defaultRecordingPath() const;
  /// The last recording's log (empty before the first).
  [[nodiscard]] const QString& lastRecording() const { return m_lastRecording; }
  /// Renames the stopped recording's log and raw capture (".csv" added when missing).
  bool renameRecording(const QString& newPath);

  // ----- Issue 14: the map estimator (docs/window.md "The map estimator").
  /// Where the walk starts on the plan (local m, deg CCW from east): saved
  /// beside a file walk (app::writeStartPose), used by the map estimator, and
  /// the loaded walk re-run with it.
  void setMapStart(const map::MapStart& start);
  [[nodiscard]] const std::optional<map::MapStart>& mapStart() const { return m_mapStart; }
  /// Grey level below which a plan pixel is a wall; the walls are rebuilt and the walk re-run.
  void setWallThreshold(int threshold);
  [[nodiscard]] int wallThreshold() const { return m_wallThreshold; }
  /// The walls the map estimator uses now (null without a calibrated plan).
  [[nodiscard]] std::shared_ptr<const map::WallGrid> mapWalls() const { return m_mapWalls; }

  [[nodiscard]] app::WorkerHost* host() const { return m_host.get(); }
  [[nodiscard]] std::shared_ptr<app::Walk> walk() const { return m_walk; }
  [[nodiscard]] std::shared_ptr<app::Run> run() const { return m_run; }
  [[nodiscard]] const app::WorkerStatus& status() const { return m_status; }
  [[nodiscard]] double cursorTime() const { return m_cursor; }
  [[nodiscard]] const ViewState& viewState() const { return m_view; }
  [[nodiscard]] RawPanel* rawPanel() const { return m_raw; }
  [[nodiscard]] AttitudePanel* attitudePanel() const { return m_attitude; }
  [[nodiscard]] ZuptPanel* zuptPanel() const { return m_zupt; }
  [[nodiscard]] FloorPlanPanel* floorPlanPanel() const { return m_floor; }
  [[nodiscard]] ErrorsPanel* errorsPanel() const { return m_errors; }
  [[nodiscard]] Banner* banner() const { return m_banner; }
  [[nodiscard]] ConnectionBar* connectionBar() const { return m_connection; }
  [[nodiscard]] TimelineBar* timeline() const { return m_timeline; }
  [[nodiscard]] const std::array<QDockWidget*, 5>& docks() const { return m_docks; }
  /// Host arrival time (us, steady clock) of the newest sample the last refresh drew.
  [[nodiscard]] qint64 lastRefreshArrivalUs() const { return m_lastArrivalUs; }

 signals:
  void loadFinished(bool ok, const QString& message);
  void refreshed();
  void exportFinished(bool ok, const QString& message);
  void rerunFinished(bool ok, const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// A new language (installTranslations): menus, dock titles, the status bar
  /// and the plot panels change at once (issue 15); the connection bar, the
  /// timeline, the floor plan panel and the banner re-set their own texts.
  void changeEvent(QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildDocks();
  void buildMenus();
  void buildStatusBar();
  void fixStatusLabelSizes();
  void defaultLayout();
  void updateRecentMenu();
  void onStatus(const app::WorkerStatus& status);
  void onNotice(const app::Notice& notice);
  void onWalkStarted(std::shared_ptr<app::Walk> walk);
  void onRunStarted(std::shared_ptr<app::Run> run);
  void onLoadFinished(bool ok, const QString& message);
  void onCursorRequested(double t);
  void onRecordRequested(bool on);
  void updateStatusBar();
  void showOpenDialog();
  void updateTitle();
  void buildExportMenu(QMenu* file);
  void buildPlanMenu(QMenu* file);
  struct ExportOutcome {
    bool ok = false;
    QString message;
  };
  void runExport(std::function<ExportOutcome()> job);
  void reportExport(bool ok, const QString& message);
  void askScreenshot(QWidget* widget, const QString& what);
  void onRerunFinished(bool ok, const QString& message);
  void onLanguageChanged(const QString& code);
  void retranslate();
  void rebuildPlotPanels();
  [[nodiscard]] static std::array<QString, 5> dockTitles();
  void setStatusTips();
  void applyPlan();
  void updateCheckpoints();
  /// Takes the run's new epochs into the checkpoint distances; true when a
  /// label changed.
  bool extendCheckpointDistances();
  void loadSavedConfig();
  void warn(const QString& text, bool error = false);
  // Issue 14, the map estimator (main_window.cpp "Map estimator").
  void setupMapEstimator();
  void rebuildMapWalls();
  void sendMapSetup();
  void scheduleMapRerun();
  void checkMapLost();
  void mapForWalk(const QString& walkPath);

  std::unique_ptr<app::WorkerHost> m_host;
  app::AppSettings m_settings;
  std::shared_ptr<app::Walk> m_walk;
  std::shared_ptr<app::Run> m_run;
  app::WorkerStatus m_status;
  ViewState m_view;
  QTimer m_refreshTimer;
  double m_cursor = 0.0;
  bool m_cursorPinned = false;  // live: the user put the cursor somewhere
  quint64 m_pendingSeek = 0;    // replay: ignore playheads older than this seek
  qint64 m_lastArrivalUs = 0;
  quint64 m_frame = 0;
  QString m_currentFile;
  bool m_demo = false;
  PipelineConfig m_config;
  QString m_planPath;
  QImage m_planImage;  // SVG plans rendered at their default size
  PlanCalibration m_cal;
  CheckpointEditor m_checkpoints;
  bool m_checkpointsFromFile = false;  // opened or edited: kept across walks
  bool m_askBeforeDiscarding = false;
  QString m_recordingFolder;
  QString m_lastRecording;
  bool m_recording = false;  // Record is pressed
  QAction* m_renameRecording = nullptr;
  std::vector<double> m_cpDistances;
  std::vector<double> m_cpBest;     // nearest OEKF distance so far, per checkpoint
  std::size_t m_cpScanned = 0;      // epochs of m_cpRun looked at
  std::weak_ptr<app::Run> m_cpRun;  // the run m_cpBest belongs to
  QMenu* m_exportMenu = nullptr;
  int m_exportsRunning = 0;
  // Issue 14, the map estimator.
  std::optional<map::MapStart> m_mapStart;  // none: the truth's first row (the CLI's default)
  int m_wallThreshold = 128;
  std::shared_ptr<const map::WallGrid> m_mapWalls;
  double m_demoRate = 100.0;
  QImage m_demoPlan;  // the demo's generated office and its calibration
  PlanCalibration m_demoCal;
  QTimer m_mapRerun;
  const void* m_mapNoticeRun = nullptr;
  std::size_t m_mapReinitsNoticed = 0;

  RawPanel* m_raw = nullptr;
  AttitudePanel* m_attitude = nullptr;
  ZuptPanel* m_zupt = nullptr;
  FloorPlanPanel* m_floor = nullptr;
  ErrorsPanel* m_errors = nullptr;
  std::array<Panel*, 5> m_panels{};
  std::array<QDockWidget*, 5> m_docks{};
  Banner* m_banner = nullptr;
  QToolBar* m_bannerBar = nullptr;
  ConnectionBar* m_connection = nullptr;
  TimelineBar* m_timeline = nullptr;
  QMenu* m_recentMenu = nullptr;
  QByteArray m_defaultState;

  QLabel* m_sbSource = nullptr;
  QLabel* m_sbRate = nullptr;
  QLabel* m_sbSamples = nullptr;
  QLabel* m_sbLost = nullptr;
  QLabel* m_sbCrc = nullptr;
  QLabel* m_sbStance = nullptr;
  QProgressBar* m_progress = nullptr;
  QToolButton* m_cancel = nullptr;
};

}  // namespace footnav::ui
