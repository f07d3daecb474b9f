#include "ui/main_window.hpp"

#include "app/export/report_pdf.hpp"
#include "app/export/walk_export.hpp"
#include "app/plan_walls.hpp"
#include "nav/config_json.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/banner.hpp"
#include "ui/connection_bar.hpp"
#include "ui/errors_panel.hpp"
#include "ui/figures/paper_figures.hpp"
#include "ui/floor_plan_panel.hpp"
#include "ui/i18n.hpp"
#include "ui/raw_panel.hpp"
#include "ui/settings_dialog.hpp"
#include "ui/timeline_bar.hpp"
#include "ui/widget_svg.hpp"
#include "ui/zupt_panel.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QtConcurrent/QtConcurrentRun>

#include <nlohmann/json.hpp>

#include <cmath>

namespace footnav::ui {

namespace {
constexpr int kRefreshMs = 33;      // ~30 Hz (architecture.md "Panels")
constexpr int kLiveRefreshMs = 66;  // live: 15 Hz, the CPU a laptop can spare

// QSettings keys beside app::AppSettings' (same "footnav"/"footnav" store).
const QString kPlanKey = QStringLiteral("plan/path");
const QString kCalibrationKey = QStringLiteral("plan/calibration");
const QString kClientRectKey = QStringLiteral("window/clientRect");
const QString kWallThresholdKey = QStringLiteral("map/wallThreshold");

/// The store app::AppSettings and ui/i18n use (organization and application "footnav").
QSettings store() { return QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")); }

/// A run's tracks, decimated to 2 cm, for the faint "before" tracks.
std::array<QPolygonF, kEstimatorCount> runTracks(const app::Run& run) {
  std::array<QPolygonF, kEstimatorCount> out;
  const std::size_t n = run.epochs.size();
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    QPointF last(1e300, 1e300);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = run.epochs[i].est[e].p;
      const QPointF w(p[0], p[1]);
      if (!std::isfinite(w.x()) || !std::isfinite(w.y())) continue;
      if (std::abs(w.x() - last.x()) + std::abs(w.y() - last.y()) < 0.02 && i + 1 < n) continue;
      out[e].append(w);
      last = w;
    }
  }
  return out;
}

QImage readPlanImage(const QString& path) {
  if (!path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) return QImage(path);
  QSvgRenderer svg(path);
  if (!svg.isValid() || svg.defaultSize().isEmpty()) return {};
  QImage img(svg.defaultSize(), QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  QPainter p(&img);
  svg.render(&p, QRectF(QPointF(0, 0), QSizeF(svg.defaultSize())));
  return img;
}

/// The walk as the exports take it, with the checkpoints the floor plan
/// shows (placed, edited or opened by the user), not the walk file's own
/// (issue 15: "export what is on screen").
app::WalkExportData exportSnapshot(const app::Walk& walk, const std::vector<Checkpoint>& cps,
                                   const std::vector<double>& dist) {
  app::WalkExportData data = app::exportDataFromWalk(walk);
  data.checkpoints = cps;
  data.checkpointDistM = dist;
  return data;
}

QLabel* statusLabel() {
  auto* l = new QLabel;
  l->setContentsMargins(6, 0, 6, 0);
  return l;
}
}  // namespace

QRectF demoPlanWorldRect() {
  // resources/floorplan_demo.svg: 1 SVG unit = 1 cm, x from -6 m, y from 0 m to 8 m.
  return {-6.0, 0.0, 10.5, 8.0};
}

MainWindow::MainWindow(app::SourceFactory factory, app::PortEnumerator ports, QWidget* parent)
    : QMainWindow(parent), m_host(std::make_unique<app::WorkerHost>(std::move(factory))) {
  setObjectName(QStringLiteral("footnavMainWindow"));
  setWindowIcon(QIcon(QStringLiteral(":/footnav/icons/footnav.svg")));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                 QMainWindow::AllowTabbedDocks);

  m_connection = new ConnectionBar(std::move(ports), this);
  addToolBar(Qt::TopToolBarArea, m_connection);
  addToolBarBreak(Qt::TopToolBarArea);
  m_bannerBar = new QToolBar(tr("Messages"), this);
  m_bannerBar->setObjectName(QStringLiteral("bannerBar"));
  m_bannerBar->setMovable(false);
  m_bannerBar->setFloatable(false);
  m_banner = new Banner;
  m_bannerBar->addWidget(m_banner);
  m_bannerBar->toggleViewAction()->setVisible(false);
  addToolBar(Qt::TopToolBarArea, m_bannerBar);
  m_timeline = new TimelineBar(this);
  addToolBar(Qt::BottomToolBarArea, m_timeline);

  buildDocks();
  buildMenus();
  buildStatusBar();
  defaultLayout();
  m_defaultState = saveState();
  m_bannerBar->setVisible(false);

  app::Worker* w = m_host->worker();
  connect(w, &app::Worker::statusChanged, this, &MainWindow::onStatus);
  connect(w, &app::Worker::notice, this, &MainWindow::onNotice);
  connect(w, &app::Worker::walkStarted, this, &MainWindow::onWalkStarted);
  connect(w, &app::Worker::runStarted, this, &MainWindow::onRunStarted);
  connect(w, &app::Worker::loadFinished, this, &MainWindow::onLoadFinished);
  connect(w, &app::Worker::rerunFinished, this, &MainWindow::onRerunFinished);
  connect(m_floor, &FloorPlanPanel::beforeDismissed, this, &MainWindow::dismissBefore);
  connect(m_floor->view(), &FloorPlanView::checkpointClicked, this,
          [this](QPointF world, Qt::KeyboardModifiers mods) {
            editCheckpointAt(world, (mods & Qt::ShiftModifier) != 0);
          });
  connect(m_connection, &ConnectionBar::connectRequested, this, &MainWindow::startLive);
  connect(m_connection, &ConnectionBar::disconnectRequested, this, &MainWindow::disconnectSource);
  connect(m_connection, &ConnectionBar::recordRequested, this, &MainWindow::onRecordRequested);
  connect(m_banner, &Banner::reconnectRequested, this, [this] { m_host->reconnect(); });
  connect(m_banner, &Banner::activeChanged, m_bannerBar, &QWidget::setVisible);
  connect(m_timeline, &TimelineBar::playRequested, this, [this] { m_host->play(); });
  connect(m_timeline, &TimelineBar::pauseRequested, this, [this] { m_host->pause(); });
  connect(m_timeline, &TimelineBar::speedChanged, this, [this](double s) { m_host->setSpeed(s); });
  connect(m_timeline, &TimelineBar::scrubbed, this, &MainWindow::onCursorRequested);
  connect(m_timeline, &TimelineBar::followLiveRequested, this, [this] {
    m_cursorPinned = false;
    m_timeline->setLiveFollowing(true);
  });
  for (Panel* p : m_panels)
    connect(p, &Panel::cursorRequested, this, &MainWindow::onCursorRequested);
  connect(m_raw, &RawPanel::windowChanged, this, [this] { refreshNow(); });

  setupMapEstimator();
  loadSavedConfig();
  m_refreshTimer.setInterval(kRefreshMs);
  m_refreshTimer.setTimerType(Qt::PreciseTimer);
  connect(&m_refreshTimer, &QTimer::timeout, this, &MainWindow::refreshNow);
  m_refreshTimer.start();
  fitToScreen();
  updateTitle();
}

MainWindow::~MainWindow() {
  m_refreshTimer.stop();
  m_host.reset();  // stops the worker thread before the panels go
}

void MainWindow::buildDocks() {
  m_raw = new RawPanel;
  m_attitude = new AttitudePanel;
  m_zupt = new ZuptPanel;
  m_floor = new FloorPlanPanel;
  m_errors = new ErrorsPanel;
  m_panels = {m_raw, m_attitude, m_zupt, m_floor, m_errors};
  const std::array<QString, 5> titles = dockTitles();
  const std::array<QString, 5> names = {QStringLiteral("rawDock"), QStringLiteral("attitudeDock"),
                                        QStringLiteral("zuptDock"), QStringLiteral("floorDock"),
                                        QStringLiteral("errorsDock")};
  for (std::size_t i = 0; i < 5; ++i) {
    auto* dock = new QDockWidget(titles[i], this);
    dock->setObjectName(names[i]);
    // In a scroll area: a dock smaller than its panel's minimum scrolls
    // instead of pushing the window past the screen (1024x600 screens).
    auto* scroll = new QScrollArea;
    scroll->setObjectName(names[i] + QStringLiteral("Scroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(m_panels[i]);
    dock->setWidget(scroll);
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    m_docks[i] = dock;
  }
}

void MainWindow::defaultLayout() {
  for (QDockWidget* d : m_docks) {
    d->setFloating(false);
    d->show();
    removeDockWidget(d);
  }
  addDockWidget(Qt::LeftDockWidgetArea, m_docks[3]);      // floor plan
  splitDockWidget(m_docks[3], m_docks[4], Qt::Vertical);  // errors below it
  addDockWidget(Qt::RightDockWidgetArea, m_docks[0]);     // raw
  splitDockWidget(m_docks[0], m_docks[1], Qt::Vertical);
  splitDockWidget(m_docks[1], m_docks[2], Qt::Vertical);
  for (QDockWidget* d : m_docks) d->show();
  resizeDocks({m_docks[3], m_docks[0]}, {820, 780}, Qt::Horizontal);
  resizeDocks({m_docks[3], m_docks[4]}, {520, 380}, Qt::Vertical);
  resizeDocks({m_docks[0], m_docks[1], m_docks[2]}, {330, 230, 340}, Qt::Vertical);
}

void MainWindow::resetLayout() {
  if (!restoreState(m_defaultState)) defaultLayout();
  for (QDockWidget* d : m_docks) d->show();
  m_bannerBar->setVisible(m_banner->isActive());  // the saved state had it shown, empty
}

void MainWindow::fitToScreen() {
  // 1600x1000 where it fits, else the screen's available area, centred in it.
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  if (!s) {
    resize(1600, 1000);
    return;
  }
  const QRect avail = s->availableGeometry();
  const QSize fit = QSize(1600, 1000).boundedTo(avail.size());
  resize(fit);
  move(avail.center() - QPoint(fit.width() / 2, fit.height() / 2));
}

void MainWindow::restoreLayout() {
  const QByteArray geo = m_settings.windowGeometry();
  const QByteArray state = m_settings.windowState();
  if (!geo.isEmpty()) restoreGeometry(geo);
  if (!state.isEmpty()) restoreState(state);
  // The client rectangle as it was (restoreGeometry alone placed the window
  // by a guess of the frame: 20 px lower at each start), kept inside the
  // screen's available area (saved on a larger screen, or before a fix).
  const QRect saved = store().value(kClientRectKey).toRect();
  const QScreen* s = screen();
  if (s && !isMaximized() && !isFullScreen()) {
    const QRect avail = s->availableGeometry();
    QRect r = saved.isValid() ? saved : geometry();
    r.setSize(r.size().boundedTo(avail.size()));
    r.moveTo(std::clamp(r.x(), avail.left(), avail.right() - r.width() + 1),
             std::clamp(r.y(), avail.top(), avail.bottom() - r.height() + 1));
    setGeometry(r);
  }
  m_connection->setBaud(m_settings.lastBaud());
  const QString plan = store().value(kPlanKey).toString();
  if (!plan.isEmpty() && QFileInfo::exists(plan)) openPlan(plan);
  m_bannerBar->setVisible(m_banner->isActive());
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(QIcon(QStringLiteral(":/footnav/icons/open.svg")),
                                  tr("&Open walk…"), this, &MainWindow::showOpenDialog);
  open->setShortcut(QKeySequence::Open);
  m_recentMenu = file->addMenu(tr("Open &recent"));
  updateRecentMenu();
  file->addSeparator();
  file->addAction(tr("Start the &demo"), this, [this] { startDemo(); });
  file->addSeparator();
  buildPlanMenu(file);
  file->addSeparator();
  m_renameRecording = file->addAction(tr("Rena&me the last recording…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Rename the recording"), m_lastRecording, tr("footnav walk log (*.csv)"));
    if (!path.isEmpty()) renameRecording(path);
  });
  m_renameRecording->setEnabled(false);
  buildExportMenu(file);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* settings = edit->addAction(tr("&Settings…"), this, [this] { openSettings(); });
  settings->setShortcut(QKeySequence::Preferences);
  edit->addAction(tr("Dismiss the \"before\" tracks"), this, &MainWindow::dismissBefore);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : m_docks) view->addAction(d->toggleViewAction());
  view->addSeparator();
  view->addAction(m_connection->toggleViewAction());
  view->addAction(m_timeline->toggleViewAction());
  view->addSeparator();
  view->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);

  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  QAction* toggle = play->addAction(tr("Play / pause"), this, [this] {
    if (m_status.playing) {
      m_host->pause();
    } else {
      m_host->play();
    }
  });
  toggle->setShortcut(Qt::Key_Space);
  play->addAction(tr("Follow the newest sample"), this, [this] {
    m_cursorPinned = false;
    m_timeline->setLiveFollowing(true);
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About footnav"), this, [this] {
    QMessageBox::about(this, tr("About footnav"),
                       tr("<b>footnav</b> %1<br>Ground station for foot-mounted inertial "
                          "navigation: INS, KF and OEKF side by side.")
                           .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::buildStatusBar() {
  QStatusBar* sb = statusBar();
  m_sbSource = statusLabel();
  m_sbRate = statusLabel();
  m_sbSamples = statusLabel();
  m_sbLost = statusLabel();
  m_sbCrc = statusLabel();
  m_sbStance = statusLabel();
  m_progress = new QProgressBar;
  m_progress->setMaximumWidth(220);
  m_progress->setRange(0, 1000);
  m_progress->setTextVisible(true);
  m_progress->hide();
  m_cancel = new QToolButton;
  m_cancel->hide();
  setStatusTips();
  connect(m_cancel, &QToolButton::clicked, this, [this] { m_host->cancel(); });
  sb->addWidget(m_sbSource, 1);
  sb->addPermanentWidget(m_progress);
  sb->addPermanentWidget(m_cancel);
  for (QLabel* l : {m_sbRate, m_sbSamples, m_sbLost, m_sbCrc, m_sbStance})
    sb->addPermanentWidget(l);
  fixStatusLabelSizes();
  updateStatusBar();
}

void MainWindow::fixStatusLabelSizes() {
  // Fixed sizes, wide enough for the longest value: a label whose text changes
  // at every frame otherwise has the status bar laid out again each time.
  const std::array<std::pair<QLabel*, QString>, 5> widest = {{
      {m_sbRate, tr("%1 Hz").arg(8888)},
      {m_sbSamples, tr("%1 samples").arg(88888888)},
      {m_sbLost, tr("lost %1, %n gap(s) held", "", 888).arg(8888888)},
      {m_sbCrc, tr("CRC errors %1").arg(888888)},
      {m_sbStance, tr("stance %1 %").arg(100)},
  }};
  for (const auto& [label, text] : widest) {
    const QMargins m = label->contentsMargins();
    label->setFixedSize(label->fontMetrics().horizontalAdvance(text) + m.left() + m.right() + 2,
                        label->sizeHint().height());
  }
}

void MainWindow::updateRecentMenu() {
  m_recentMenu->clear();
  const QStringList recent = m_settings.recentFiles();
  for (const QString& path : recent) {
    m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); })
        ->setToolTip(path);
  }
  m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle() {
  QString what = tr("no walk");
  if (m_walk) what = m_walk->name();
  setWindowTitle(tr("footnav — %1").arg(what));
}

// ----- Actions ---------------------------------------------------------------

void MainWindow::showOpenDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open a walk"), QString(),
      tr("Walk logs (*.csv *.txt *.fnraw *.raw *.bin);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::openFile(const QString& path) {
  app::LoadRequest req;
  req.path = path;
  openRequest(req);
}

void MainWindow::openRequest(const app::LoadRequest& request) {
  m_currentFile = request.path;
  m_demo = false;
  m_banner->dismiss();  // what it said was about the walk before this one
  applyPlan();
  mapForWalk(request.path);
  m_progress->setValue(0);
  m_progress->setFormat(tr("Reading %p%"));
  m_progress->show();
  m_cancel->show();
  m_host->openFile(request);
}

void MainWindow::startDemo(double rateHz, double speed) {
  app::SourceSpec spec;
  spec.kind = app::SourceSpec::Kind::Demo;
  spec.demoRateHz = rateHz;
  spec.demoSpeed = speed;
  m_connection->selectDemo();
  startLive(spec);
}

void MainWindow::connectPort(const QString& port, qint32 baud, io::Encoding encoding) {
  app::SourceSpec spec;
  spec.kind = app::SourceSpec::Kind::Serial;
  spec.port = port;
  spec.baud = baud;
  spec.encoding = encoding;
  m_connection->selectPort(port);
  startLive(spec);
}

void MainWindow::startLive(const app::SourceSpec& spec) {
  m_demo = spec.kind == app::SourceSpec::Kind::Demo;
  if (m_demo) m_demoRate = spec.demoRateHz;
  applyPlan();
  mapForWalk(QString());
  if (!m_demo) {
    m_settings.setLastPort(spec.port);
    m_settings.setLastBaud(spec.baud);
  }
  m_cursorPinned = false;
  m_timeline->setLiveFollowing(true);
  m_banner->dismiss();
  m_recording = false;  // the worker stops a recording for a new source
  m_renameRecording->setEnabled(!m_lastRecording.isEmpty());
  m_host->startLive(spec);
}

void MainWindow::disconnectSource() { m_host->stopLive(); }

void MainWindow::onRecordRequested(bool on) {
  if (!on) {
    m_host->stopRecording();
    m_recording = false;
    m_renameRecording->setEnabled(!m_lastRecording.isEmpty());
    if (!m_lastRecording.isEmpty()) {
      app::Notice n;
      n.level = app::Notice::Level::Info;
      n.kind = app::Notice::Kind::Recording;
      n.text = tr("Recorded to %1. File ▸ Rename the last recording… gives it another name.")
                   .arg(m_lastRecording);
      onNotice(n);
    }
    return;
  }
  // Issue 15: recording starts now, into a default name (a dialog first lost
  // the seconds it stayed open); File ▸ Rename the last recording… renames it.
  const QString path = defaultRecordingPath();
  if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
    warn(tr("Cannot record: the folder %1 cannot be made.").arg(QFileInfo(path).absolutePath()),
         true);
    m_connection->recordButton()->setChecked(false);
    return;
  }
  m_host->startRecording(path);
  m_recording = true;
  m_lastRecording = path;
  m_renameRecording->setEnabled(false);
  statusBar()->showMessage(
      tr("Recording to %1 (and its raw bytes beside it); rename it once stopped.").arg(path),
      10000);
}

QString MainWindow::defaultRecordingPath() const {
  QString dir = m_recordingFolder;
  if (dir.isEmpty()) {
    const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    dir = QDir(docs.isEmpty() ? QDir::homePath() : docs).filePath(QStringLiteral("footnav"));
  }
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  QString path = QDir(dir).filePath(QStringLiteral("walk-%1.csv").arg(stamp));
  for (int n = 2; QFileInfo::exists(path); ++n)  // two recordings within a second
    path = QDir(dir).filePath(QStringLiteral("walk-%1-%2.csv").arg(stamp).arg(n));
  return path;
}

bool MainWindow::renameRecording(const QString& newPath) {
  if (m_lastRecording.isEmpty() || m_recording) {
    warn(tr("There is no finished recording to rename (stop the recording first)."));
    return false;
  }
  QString to = newPath;
  if (!to.endsWith(QLatin1String(".csv"))) to += QStringLiteral(".csv");
  auto raw = [](QString csv) { return csv.chopped(4) + QStringLiteral(".fnraw"); };
  const QString from = m_lastRecording;
  if (QFileInfo(to).absoluteFilePath() == QFileInfo(from).absoluteFilePath()) return true;
  for (const QString& f : {to, raw(to)}) {
    if (QFileInfo::exists(f)) {
      warn(tr("Not renamed: %1 exists already.").arg(f));
      return false;
    }
  }
  if (!QFile::rename(from, to)) {
    warn(tr("Could not rename %1 to %2.").arg(from, to), true);
    return false;
  }
  if (QFileInfo::exists(raw(from)) && !QFile::rename(raw(from), raw(to))) {
    warn(tr("The log is now %1, but its raw capture %2 could not be renamed.").arg(to, raw(from)),
         true);
  }
  m_lastRecording = to;
  statusBar()->showMessage(tr("The recording is now %1").arg(to), 8000);
  return true;
}

// ----- Worker signals --------------------------------------------------------

void MainWindow::onWalkStarted(std::shared_ptr<app::Walk> walk) {
  m_walk = std::move(walk);
  m_run.reset();
  m_cursor = 0.0;
  m_floor->setBeforeTracks({});
  m_floor->view()->prepareForWalk();
  if (!m_checkpointsFromFile) m_checkpoints.setCheckpoints(m_walk->checkpoints);
  updateCheckpoints();
  updateTitle();
}

void MainWindow::onRunStarted(std::shared_ptr<app::Run> run) { m_run = std::move(run); }

void MainWindow::onLoadFinished(bool ok, const QString& message) {
  m_progress->hide();
  m_cancel->hide();
  if (ok) {
    m_settings.addRecentFile(m_currentFile);
    updateRecentMenu();
  }
  statusBar()->showMessage(message, 8000);
  refreshNow();
  updateCheckpoints();
  m_floor->view()->fitAll();
  emit loadFinished(ok, message);
}

void MainWindow::onStatus(const app::WorkerStatus& st) {
  m_status = st;
  const bool loading = st.mode == app::WorkerStatus::Mode::Loading;
  if (loading) {
    m_progress->show();
    m_cancel->show();
    m_progress->setValue(static_cast<int>(st.loadFraction * 1000));
    m_progress->setFormat(tr("%1 %p%").arg(st.loadStage));
  }
  if (st.mode == app::WorkerStatus::Mode::Replay && st.seekGeneration >= m_pendingSeek) {
    m_cursor = st.playhead;
  }
  const int interval = st.mode == app::WorkerStatus::Mode::Live ? kLiveRefreshMs : kRefreshMs;
  if (m_refreshTimer.interval() != interval) m_refreshTimer.setInterval(interval);
  m_connection->setStatus(st);
  m_timeline->setStatus(st);
  m_zupt->setStance(st.stanceFraction, st.stanceWarning);
}

void MainWindow::onNotice(const app::Notice& n) {
  if (n.kind == app::Notice::Kind::Reconnected) {
    if (m_banner->isActive() && m_banner->kind() == app::Notice::Kind::Disconnected) {
      m_banner->show(n);
      m_banner->hideLater(4000);
    }
    statusBar()->showMessage(n.text, 5000);
    return;
  }
  m_banner->show(n);
  if (n.level == app::Notice::Level::Info) m_banner->hideLater(6000);
}

// ----- Cursor and refresh ----------------------------------------------------

void MainWindow::onCursorRequested(double t) { setCursorTime(t); }

void MainWindow::setCursorTime(double t) {
  m_cursor = t;
  if (m_status.mode == app::WorkerStatus::Mode::Live) {
    m_cursorPinned = true;
    m_timeline->setLiveFollowing(false);
  } else if (m_status.mode == app::WorkerStatus::Mode::Replay) {
    m_pendingSeek = m_host->seek(t);
  }
  m_view.cursor = t;
  if (m_status.mode == app::WorkerStatus::Mode::Replay) m_view.head = t;
  m_floor->refresh(m_view);
  for (Panel* p : m_panels) {
    if (p != m_floor) p->setCursorTime(t);
  }
  m_timeline->setCursorTime(t);
}

void MainWindow::refreshNow() {
  checkMapLost();
  if (m_status.mode == app::WorkerStatus::Mode::Loading) {
    // The worker has the CPU; the panels draw the whole walk once it is processed.
    updateStatusBar();
    return;
  }
  ViewState& v = m_view;
  v.walk = m_walk;
  v.run = m_run;
  v.samples = m_walk ? m_walk->samples.size() : 0;
  v.epochs = m_run ? m_run->epochs.size() : 0;
  v.errors = m_run ? m_run->errors.size() : 0;
  v.stances = m_run ? m_run->stances.size() : 0;
  v.live = m_status.mode == app::WorkerStatus::Mode::Live;
  const double first = v.samples > 0 ? m_walk->samples[0].t : 0.0;
  const double newest = v.samples > 0 ? m_walk->samples[v.samples - 1].t : 0.0;
  if (v.live) {
    // The live range moves in steps of a tenth of the window, not with every
    // sample: the axes (their labels are text documents) are laid out again
    // once a step, and in between a frame draws only the lines.
    const double window = m_raw->windowSeconds();
    const double step = window / 10.0;
    v.t1 = std::max(std::ceil(newest / step) * step, first + window);
    v.t0 = v.t1 - window;
    v.head = newest;
    if (!m_cursorPinned) m_cursor = newest;
  } else {
    v.t0 = first;
    v.t1 = std::max(newest, first + 1.0);
    v.head = m_status.mode == app::WorkerStatus::Mode::Replay ? m_cursor : newest;
  }
  v.cursor = m_cursor;
  m_lastArrivalUs = m_walk ? m_walk->lastArrivalUs.load() : 0;
  // Live, the frame clock runs at 15 Hz (kLiveRefreshMs): the raw plots and
  // the floor plan redraw every frame, the attitude, ZUPT and error plots take
  // turns (5 Hz each), so a frame draws three panels whatever the rate; the
  // cursors of the others still move (a sliver each). docs/window.md "Speed".
  ++m_frame;
  for (std::size_t i = 0; i < m_panels.size(); ++i) {
    if (m_docks[i]->isHidden() || m_panels[i]->visibleRegion().isEmpty()) continue;
    const std::size_t turnOf = i == 1 ? 0 : (i == 2 ? 1 : 2);
    const bool turn = i == 0 || i == 3 || m_frame % 3 == turnOf;
    if (!v.live || turn) {
      m_panels[i]->refresh(v);
    } else {
      m_panels[i]->setCursorTime(v.cursor);
    }
  }
  // Live, the checkpoint labels follow the growing walk (once a second).
  if (v.live && m_frame % 15 == 0 && extendCheckpointDistances())
    m_floor->view()->setEditedCheckpoints(m_checkpoints.checkpoints(), m_cpDistances);
  m_timeline->setCursorTime(m_cursor);
  updateStatusBar();
  emit refreshed();
}

void MainWindow::updateStatusBar() {
  const app::WorkerStatus& st = m_status;
  QString source = st.sourceName.isEmpty() ? tr("No source") : st.sourceName;
  if (st.mode == app::WorkerStatus::Mode::Live) {
    source = (st.connected ? tr("● Connected: %1") : tr("○ Not connected: %1")).arg(source);
  } else if (st.mode == app::WorkerStatus::Mode::Replay) {
    source = tr("Replay: %1").arg(source);
  }
  m_sbSource->setText(source);
  m_sbRate->setText(tr("%1 Hz").arg(st.rateHz, 0, 'f', st.rateHz < 10 ? 1 : 0));
  m_sbSamples->setText(tr("%1 samples").arg(st.samples));
  m_sbLost->setText(st.nav.gaps > 0
                        ? tr("lost %1, %n gap(s) held", "", static_cast<int>(st.nav.gaps))
                              .arg(st.counters.lostSamples)
                        : tr("lost %1").arg(st.counters.lostSamples));
  m_sbCrc->setText(tr("CRC errors %1").arg(st.counters.crcErrors + st.counters.badTextLines));
  // The live link's counters line (what footnav-cli record / live print), under the tip.
  QString crcTip = tr("Frames whose CRC failed, and text lines that did not parse");
  if (!st.countersLine.isEmpty()) crcTip += QStringLiteral("\n") + st.countersLine;
  if (m_sbCrc->toolTip() != crcTip) m_sbCrc->setToolTip(crcTip);
  if (m_exportMenu) m_exportMenu->setEnabled(m_walk && m_run && m_run->epochs.size() > 0);
  m_sbStance->setText(tr("stance %1 %").arg(100.0 * st.stanceFraction, 0, 'f', 0));
  const bool bad = st.counters.lostSamples > 0 || st.counters.crcErrors > 0;
  m_sbLost->setStyleSheet(st.counters.lostSamples > 0 || st.nav.gaps > 0
                              ? QStringLiteral("color:#B23B00;")
                              : QString());
  m_sbCrc->setStyleSheet(bad && st.counters.crcErrors > 0 ? QStringLiteral("color:#B23B00;")
                                                          : QString());
  m_sbStance->setStyleSheet(st.stanceWarning ? QStringLiteral("color:#B23B00;font-weight:bold;")
                                             : QString());
}

// ----- Window events ---------------------------------------------------------

void MainWindow::closeEvent(QCloseEvent* event) {
  if (m_askBeforeDiscarding && m_checkpoints.isModified() && !m_checkpoints.checkpoints().empty()) {
    // Issue 15: placed checkpoints are not lost on quit without a question.
    const auto answer = QMessageBox::question(
        this, tr("Unsaved checkpoints"),
        tr("%n checkpoint(s) placed on the plan are not saved. Save them before quitting?", "",
           static_cast<int>(m_checkpoints.checkpoints().size())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save) {
      QString path = QFileDialog::getSaveFileName(this, tr("Save checkpoints"), QString(),
                                                  tr("Checkpoints (*.csv)"));
      if (path.isEmpty()) {
        event->ignore();
        return;
      }
      if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".csv");
      if (!saveCheckpoints(path)) {
        event->ignore();
        return;
      }
    }
  }
  m_settings.setWindowLayout(saveGeometry(), saveState());
  store().setValue(kClientRectKey, normalGeometry());
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  for (const QUrl& u : urls) {
    if (u.isLocalFile()) {
      openFile(u.toLocalFile());
      event->acceptProposedAction();
      return;
    }
  }
}

// ----- Export (issue 6; docs/export.md) --------------------------------------

void MainWindow::buildExportMenu(QMenu* file) {
  m_exportMenu = file->addMenu(tr("&Export"));
  m_exportMenu->addAction(tr("Tracks (CSV)…"), this,
                          [this] { askTrackExport(app::TrackFormat::Csv); });
  m_exportMenu->addAction(tr("GeoJSON…"), this,
                          [this] { askTrackExport(app::TrackFormat::GeoJson); });
  m_exportMenu->addAction(tr("GPX…"), this, [this] { askTrackExport(app::TrackFormat::Gpx); });
  m_exportMenu->addAction(tr("KML…"), this, [this] { askTrackExport(app::TrackFormat::Kml); });
  m_exportMenu->addSeparator();
  m_exportMenu->addAction(tr("Report (PDF)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the report"), QString(),
                                                      tr("PDF document (*.pdf)"));
    if (!path.isEmpty()) exportReportTo(path);
  });
  m_exportMenu->addAction(tr("Paper figures (Figures 8-17, Tables 2-4)…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the paper figures"));
    if (!dir.isEmpty()) exportPaperFiguresTo(dir);
  });
  m_exportMenu->addSeparator();
  m_exportMenu->addAction(tr("Screenshot of the window…"), this,
                          [this] { askScreenshot(nullptr, tr("the window")); });
  QMenu* panels = m_exportMenu->addMenu(tr("Screenshot of panel"));
  for (QDockWidget* d : m_docks) {
    panels->addAction(d->windowTitle() + QStringLiteral("…"), this,
                      [this, d] { askScreenshot(d->widget(), d->windowTitle()); });
  }
  m_exportMenu->setEnabled(false);
}

QString MainWindow::trackExportRefusal(app::TrackFormat format) const {
  if (!m_walk || !m_run) return tr("There is no walk to export.");
  if (!app::needsAnchor(format) || m_cal.anchor) return {};
  // Issue 15: said before any file dialog, with the way to an anchor.
  const QString how =
      m_planPath.isEmpty()
          ? tr("open a floor plan (File ▸ Open floor plan…), then in File ▸ Calibrate floor "
               "plan… tick \"Anchor on the globe\" and type the latitude and longitude of its "
               "origin")
          : tr("in File ▸ Calibrate floor plan… tick \"Anchor on the globe\" and type the "
               "latitude and longitude of the plan's origin");
  return tr("%1 needs the plan's place on the globe, and there is none: %2. The track CSV needs "
            "no anchor.")
      .arg(app::trackFormatSuffix(format).toUpper(), how);
}

void MainWindow::askTrackExport(app::TrackFormat format) {
  if (const QString why = trackExportRefusal(format); !why.isEmpty()) {
    reportExport(false, why);
    return;
  }
  QString path;
  if (format == app::TrackFormat::Csv) {
    path = QFileDialog::getExistingDirectory(this, tr("Folder for the track files"));
  } else {
    const QString suffix = app::trackFormatSuffix(format);
    path = QFileDialog::getSaveFileName(this, tr("Export the tracks"), QString(),
                                        tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
  }
  if (!path.isEmpty()) exportTracksTo(format, path);
}

void MainWindow::askScreenshot(QWidget* widget, const QString& what) {
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save a screenshot of %1").arg(what), QString(),
                                   tr("PNG image (*.png);;SVG drawing (*.svg)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".png");
  const app::ImageExportResult r = exportScreenshotTo(widget, path);
  reportExport(r.ok, r.message);
}

void MainWindow::runExport(std::function<ExportOutcome()> job) {
  auto* watcher = new QFutureWatcher<ExportOutcome>(this);
  connect(watcher, &QFutureWatcher<ExportOutcome>::finished, this, [this, watcher] {
    const ExportOutcome r = watcher->result();
    watcher->deleteLater();
    --m_exportsRunning;
    reportExport(r.ok, r.message);
  });
  ++m_exportsRunning;
  statusBar()->showMessage(tr("Exporting…"));
  watcher->setFuture(QtConcurrent::run(std::move(job)));
}

void MainWindow::reportExport(bool ok, const QString& message) {
  statusBar()->showMessage(message, 10000);
  app::Notice n;
  n.level = ok ? app::Notice::Level::Info : app::Notice::Level::Warning;
  n.text = message;
  onNotice(n);
  emit exportFinished(ok, message);
}

void MainWindow::exportTracksTo(app::TrackFormat format, const QString& path) {
  if (!m_walk || !m_run) {
    reportExport(false, tr("There is no walk to export."));
    return;
  }
  // The snapshot is taken in the export thread: exportDataFromWalk reads the
  // append-only stores below the sizes it sees, so the worker may go on.
  runExport([walk = m_walk, format, path, anchor = m_cal.anchor, cps = m_checkpoints.checkpoints(),
             dist = m_cpDistances] {
    const app::WalkExportData data = exportSnapshot(*walk, cps, dist);
    const app::ExportResult r = app::exportTracks(data, format, path, anchor);
    return ExportOutcome{r.ok, r.message};
  });
}

void MainWindow::exportReportTo(const QString& path) {
  if (!m_walk || !m_run) {
    reportExport(false, tr("There is no walk to export."));
    return;
  }
  app::ReportOptions opt;
  if (m_demo && !m_demoPlan.isNull()) {  // the demo walks its own generated office
    opt.plan = m_demoPlan;
    opt.planToLocal = m_demoCal.imageToLocal();
  } else if (!m_planImage.isNull() && m_cal.isCalibrated()) {
    opt.plan = m_planImage;
    opt.planToLocal = m_cal.imageToLocal();
  }
  runExport([walk = m_walk, path, opt, cps = m_checkpoints.checkpoints(), dist = m_cpDistances] {
    const app::WalkExportData data = exportSnapshot(*walk, cps, dist);
    const app::ReportResult r = app::writeReportPdf(path, data, opt);
    return ExportOutcome{r.ok, r.message};
  });
}

void MainWindow::exportPaperFiguresTo(const QString& dir) {
  if (!m_walk || !m_run) {
    reportExport(false, tr("There is no walk to export."));
    return;
  }
  // Issue 17: the same figures as `footnav-cli figures`, the pipeline run again in
  // the export thread over the samples seen so far.
  runExport([walk = m_walk, dir] {
    try {
      const figures::PaperFigures figs =
          figures::buildPaperFigures(figures::paperInputsFromWalk(*walk));
      figures::WriteOptions opt;
      opt.dir = dir;
      const figures::WriteResult r = figures::writePaperFigures(figs, opt);
      if (!r.ok) return ExportOutcome{false, r.error};
      QString msg = tr("Wrote %n paper figure(s) and table(s) to %1", nullptr,
                       static_cast<int>(figs.figures.size() + figs.tables.size()))
                        .arg(dir);
      if (!figs.notMade.isEmpty()) msg += tr("; not made: see README.txt");
      return ExportOutcome{true, msg};
    } catch (const std::exception& e) {
      return ExportOutcome{false,
                           tr("Paper figures not made: %1").arg(QString::fromUtf8(e.what()))};
    }
  });
}

app::ImageExportResult MainWindow::exportScreenshotTo(QWidget* widget, const QString& path) {
  QWidget* w = widget ? widget : this;
  refreshNow();
  app::ImageExportOptions opt;
  opt.title = w == this ? windowTitle() : w->windowTitle();
  // SVG: widget by widget, so it looks like the PNG (ui/widget_svg.hpp).
  if (app::imageFormatForPath(path) == app::ImageFormat::Svg)
    return exportWidgetSvg(w, path, opt.title);
  return app::exportImage(
      path, w->size(),
      [w](QPainter& p) {
        w->render(&p, QPoint(), QRegion(), QWidget::DrawWindowBackground | QWidget::DrawChildren);
      },
      opt);
}

// ----- Tuning ----------------------------------------------------------------

void MainWindow::loadSavedConfig() {
  QString error;
  m_config = app::AppSettings().pipelineConfig(&error);
  if (!error.isEmpty()) {
    warn(tr("The saved parameters could not be read (%1); the defaults are used.").arg(error));
  }
  m_host->setConfig(m_config);
}

SettingsDialog* MainWindow::openSettings() {
  auto* dlg = new SettingsDialog(m_config, this);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->setLanguage(savedLanguage());
  connect(dlg, &SettingsDialog::applied, this, &MainWindow::applyConfig);
  connect(dlg, &SettingsDialog::languageChanged, this, &MainWindow::onLanguageChanged);
  dlg->show();
  return dlg;
}

void MainWindow::applyConfig(const PipelineConfig& cfg) {
  m_config = cfg;
  app::AppSettings().setPipelineConfig(cfg);
  if (!m_walk || m_walk->samples.empty()) {
    m_host->setConfig(cfg);
    statusBar()->showMessage(tr("Parameters saved; they apply to the next walk."), 8000);
    return;
  }
  if (m_run) m_floor->setBeforeTracks(runTracks(*m_run));
  m_progress->setValue(0);
  m_progress->setFormat(tr("Re-running %p%"));
  m_progress->show();
  m_cancel->show();
  m_host->rerun(cfg);
}

void MainWindow::onRerunFinished(bool ok, const QString& message) {
  m_progress->hide();
  m_cancel->hide();
  statusBar()->showMessage(message, 8000);
  refreshNow();
  updateCheckpoints();
  emit rerunFinished(ok, message);
}

void MainWindow::dismissBefore() {
  if (m_floor->view()->hasBeforeTracks()) m_floor->setBeforeTracks({});
}

void MainWindow::onLanguageChanged(const QString& code) {
  saveLanguage(code);
  // Issue 15: at once. installTranslations sends every widget a
  // LanguageChange; changeEvent rebuilds what this window can.
  installTranslations(*QCoreApplication::instance(), code);
}

void MainWindow::changeEvent(QEvent* event) {
  QMainWindow::changeEvent(event);
  if (event->type() == QEvent::LanguageChange && m_raw != nullptr) retranslate();
}

void MainWindow::retranslate() {
  // The menus, made again in the new language (their enabled states kept).
  const bool exportOn = m_exportMenu != nullptr && m_exportMenu->isEnabled();
  const bool renameOn = m_renameRecording != nullptr && m_renameRecording->isEnabled();
  const std::array<QString, 5> titles = dockTitles();  // first: the menus list them
  for (std::size_t i = 0; i < m_docks.size(); ++i) m_docks[i]->setWindowTitle(titles[i]);
  const QList<QAction*> old = menuBar()->actions();
  menuBar()->clear();
  for (QAction* a : old) {
    if (a->menu() != nullptr) a->menu()->deleteLater();
  }
  buildMenus();
  m_exportMenu->setEnabled(exportOn);
  m_renameRecording->setEnabled(renameOn);
  // The plot panels set their texts when made: made again (they draw from
  // the ViewState, so nothing of the walk is lost; their own choices, such
  // as the raw window or the attitude source, return to the defaults).
  rebuildPlotPanels();
  m_bannerBar->setWindowTitle(tr("Messages"));
  setStatusTips();
  fixStatusLabelSizes();
  updateStatusBar();
  updateTitle();
  refreshNow();
  // The connection bar, the timeline, the floor plan's toolbar and the banner
  // re-set their own texts in their changeEvent (Qt sends the LanguageChange
  // on to them after this): nothing waits for a restart, so there is nothing
  // to tell (a message would also hide what Apply just said about the
  // parameters).
}

void MainWindow::rebuildPlotPanels() {
  m_raw = new RawPanel;
  m_attitude = new AttitudePanel;
  m_zupt = new ZuptPanel;
  m_errors = new ErrorsPanel;
  m_panels = {m_raw, m_attitude, m_zupt, m_floor, m_errors};
  for (std::size_t i : {0u, 1u, 2u, 4u}) {
    auto* scroll = qobject_cast<QScrollArea*>(m_docks[i]->widget());
    scroll->setWidget(m_panels[i]);  // the old panel is deleted
    connect(m_panels[i], &Panel::cursorRequested, this, &MainWindow::onCursorRequested);
  }
  connect(m_raw, &RawPanel::windowChanged, this, [this] { refreshNow(); });
  m_zupt->setStance(m_status.stanceFraction, m_status.stanceWarning);
}

std::array<QString, 5> MainWindow::dockTitles() {
  return {tr("Raw sensors"), tr("Attitude"), tr("ZUPT detector"), tr("Floor plan"),
          tr("Errors and OEKF internals")};
}

void MainWindow::setStatusTips() {
  m_sbSource->setToolTip(tr("Source"));
  m_sbRate->setToolTip(tr("Sample rate measured over the last second (module clock for files)"));
  m_sbSamples->setToolTip(tr("Samples received or loaded"));
  m_sbLost->setToolTip(tr("Samples lost on the link (sequence gaps) or in the log (time gaps)"));
  m_sbCrc->setToolTip(tr("Frames whose CRC failed, and text lines that did not parse"));
  m_sbStance->setToolTip(tr("Share of epochs in stance (last 10 s live, whole walk on replay)"));
  m_cancel->setText(tr("Cancel"));
}

void MainWindow::warn(const QString& text, bool error) {
  app::Notice n;
  n.level = error ? app::Notice::Level::Error : app::Notice::Level::Warning;
  n.text = text;
  onNotice(n);
}

// ----- Floor plan and checkpoints --------------------------------------------

void MainWindow::buildPlanMenu(QMenu* file) {
  file->addAction(tr("Open &floor plan…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open a floor plan"), QString(),
                                     tr("Floor plans (*.png *.jpg *.jpeg *.svg);;All files (*)"));
    if (!path.isEmpty()) openPlan(path);
  });
  file->addAction(tr("&Calibrate floor plan…"), this, [this] { calibratePlan(); });
  QMenu* cps = file->addMenu(tr("Check&points"));
  cps->addAction(tr("Open…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open checkpoints"), QString(),
                                                      tr("Checkpoints (*.csv);;All files (*)"));
    if (!path.isEmpty()) openCheckpoints(path);
  });
  cps->addAction(tr("Save…"), this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save checkpoints"), QString(),
                                                tr("Checkpoints (*.csv)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".csv");
    saveCheckpoints(path);
  });
  cps->addSeparator();
  cps->addAction(tr("Ctrl+click on the plan adds one, Ctrl+Shift+click removes one"))
      ->setEnabled(false);
}

bool MainWindow::openPlan(const QString& path) {
  const QImage img = readPlanImage(path);
  if (img.isNull()) {
    warn(tr("Could not read the floor plan %1 (PNG, JPEG or SVG).").arg(path), true);
    return false;
  }
  QString error;
  const std::optional<PlanCalibration> cal = PlanCalibration::load(path, &error);
  if (!error.isEmpty()) warn(error);
  m_planPath = QFileInfo(path).absoluteFilePath();
  m_planImage = img;
  m_cal = cal.value_or(PlanCalibration{});
  m_cal.imageSize = img.size();
  QSettings settings(QStringLiteral("footnav"), QStringLiteral("footnav"));
  settings.setValue(kPlanKey, m_planPath);
  settings.setValue(kCalibrationKey, PlanCalibration::sidecarPath(m_planPath));
  applyPlan();
  sendMapSetup();
  scheduleMapRerun();
  m_floor->view()->fitAll();
  if (!m_cal.isCalibrated()) {
    statusBar()->showMessage(
        tr("The plan is not calibrated: shown at 1 px = 1 cm. Use File ▸ Calibrate floor plan."),
        10000);
  }
  return true;
}

void MainWindow::applyPlan() {
  FloorPlanView* v = m_floor->view();
  if (m_demo) {
    // The demo walks its generated office (app::demoFloor), whatever plan the user has.
    const map::PlanImage img = map::rasterize(app::demoFloor(m_demoRate));
    m_demoPlan = app::planImage(img);
    m_demoCal = PlanCalibration{};
    m_demoCal.metresPerPixel = img.frame.metresPerPixel;
    m_demoCal.originPx = QPointF(img.frame.originU, img.frame.originV);
    m_demoCal.rotationDeg = img.frame.rotationDeg;
    m_demoCal.imageSize = m_demoPlan.size();
    v->setPlanImage(m_demoPlan, m_demoCal.imageToLocal());
  } else if (!m_planPath.isEmpty()) {
    // Uncalibrated: 1 px = 1 cm, the image's top-left at the origin, y up.
    const QTransform t =
        m_cal.isCalibrated() ? m_cal.imageToLocal() : QTransform(0.01, 0, 0, -0.01, 0, 0);
    v->setPlanImage(m_planPath, t);
  } else {
    v->clearPlanImage();
  }
  rebuildMapWalls();
}

PlanCalibrationDialog* MainWindow::calibratePlan() {
  if (m_planImage.isNull()) {
    statusBar()->showMessage(tr("Open a floor plan first (File ▸ Open floor plan)."), 8000);
    return nullptr;
  }
  auto* dlg = new PlanCalibrationDialog(m_planImage, m_cal, this);
  dlg->setWindowFlag(Qt::Window);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->setWindowTitle(tr("Calibrate %1").arg(QFileInfo(m_planPath).fileName()));
  connect(dlg, &PlanCalibrationDialog::calibrated, this, &MainWindow::setPlanCalibration);
  dlg->show();
  return dlg;
}

void MainWindow::setPlanCalibration(const PlanCalibration& cal) {
  m_cal = cal;
  if (!m_planPath.isEmpty()) {
    QString error;
    if (!m_cal.save(m_planPath, &error)) warn(error);
  }
  applyPlan();
  sendMapSetup();
  scheduleMapRerun();
  if (m_cal.isCalibrated()) {
    statusBar()->showMessage(tr("Plan scale %1 m/px").arg(m_cal.metresPerPixel, 0, 'g', 6), 6000);
  }
}

bool MainWindow::openCheckpoints(const QString& path) {
  QString error;
  if (!m_checkpoints.load(path, &error)) {
    warn(error, true);
    return false;
  }
  m_checkpointsFromFile = true;
  updateCheckpoints();
  statusBar()->showMessage(
      tr("%n checkpoint(s) from %1", "", static_cast<int>(m_checkpoints.checkpoints().size()))
          .arg(QFileInfo(path).fileName()),
      8000);
  return true;
}

bool MainWindow::saveCheckpoints(const QString& path) {
  QString error;
  if (!m_checkpoints.save(path, &error)) {
    warn(error, true);
    return false;
  }
  statusBar()->showMessage(tr("Checkpoints saved to %1").arg(path), 8000);
  return true;
}

void MainWindow::editCheckpointAt(const QPointF& world, bool remove) {
  if (remove) {
    const int i = m_checkpoints.hit(world, 12.0 / m_floor->view()->scale());
    if (i < 0) return;
    m_checkpoints.remove(static_cast<std::size_t>(i));
  } else {
    m_checkpoints.add(world, m_checkpoints.nextLabel());  // saved with a label (issue 15)
  }
  m_checkpointsFromFile = true;
  updateCheckpoints();
}

void MainWindow::updateCheckpoints() {
  // From the start of the run; then extended by the epochs that come (live).
  m_cpBest.assign(m_checkpoints.checkpoints().size(), HUGE_VAL);
  m_cpScanned = 0;
  m_cpRun = m_run;
  extendCheckpointDistances();
  m_floor->view()->setEditedCheckpoints(m_checkpoints.checkpoints(), m_cpDistances);
}

bool MainWindow::extendCheckpointDistances() {
  // Each checkpoint's distance to the nearest OEKF point (2-D, as
  // eval::errorsAgainstCheckpoints): only the epochs since the last call are
  // looked at, so a live walk's labels follow it (issue 15).
  const std::vector<Checkpoint>& cps = m_checkpoints.checkpoints();
  if (m_cpRun.lock() != m_run || m_cpBest.size() != cps.size()) {
    m_cpBest.assign(cps.size(), HUGE_VAL);
    m_cpScanned = 0;
    m_cpRun = m_run;
  }
  const std::size_t n = m_run && !cps.empty() ? m_run->epochs.size() : 0;
  const auto k = static_cast<std::size_t>(EstimatorId::Oekf);
  for (; m_cpScanned < n; ++m_cpScanned) {
    const auto& p = m_run->epochs[m_cpScanned].est[k].p;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) continue;
    for (std::size_t c = 0; c < cps.size(); ++c)
      m_cpBest[c] = std::min(m_cpBest[c], std::hypot(p[0] - cps[c].x, p[1] - cps[c].y));
  }
  std::vector<double> shown(cps.size(), NAN);
  for (std::size_t c = 0; c < cps.size(); ++c) {
    if (std::isfinite(m_cpBest[c])) shown[c] = m_cpBest[c];
  }
  // Changed as the plan prints it (cm)? Only then is the plan's layer redrawn.
  auto cm = [](double d) { return std::isfinite(d) ? std::llround(d * 100.0) : -1LL; };
  const bool changed = shown.size() != m_cpDistances.size() ||
                       !std::equal(shown.begin(), shown.end(), m_cpDistances.begin(),
                                   [&](double a, double b) { return cm(a) == cm(b); });
  m_cpDistances = std::move(shown);
  return changed;
}

// ----- Map estimator (issue 14) -------------------------------------------------
// The worker runs it (app/map_stage.hpp); the window chooses the walls (the
// calibrated plan at the wall threshold, or the demo's office), the start
// pose ("Set start" on the plan, saved beside a file walk), re-runs the walk
// when either changes, and says in the banner when the filter lost the walk.

void MainWindow::setupMapEstimator() {
  m_wallThreshold =
      std::clamp(store().value(kWallThresholdKey, app::kDefaultWallThreshold).toInt(), 1, 255);
  m_floor->setWallThreshold(m_wallThreshold);
  m_mapRerun.setSingleShot(true);
  m_mapRerun.setInterval(300);  // a calibration being dragged re-runs once it rests
  connect(&m_mapRerun, &QTimer::timeout, this, [this] {
    if (!m_walk || m_walk->samples.empty() || m_status.mode == app::WorkerStatus::Mode::Loading)
      return;
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_host->rerun(m_config);
  });
  connect(m_floor, &FloorPlanPanel::wallThresholdChanged, this, &MainWindow::setWallThreshold);
  connect(m_floor->view(), &FloorPlanView::startPoseChosen, this,
          [this](QPointF world, double yawDeg) {
            setMapStart(map::MapStart{map::Vec2(world.x(), world.y()), yawDeg});
          });
}

void MainWindow::rebuildMapWalls() {
  // Built here, once per plan, calibration or threshold: a few milliseconds
  // for a 1500 x 1000 px plan (the filter's work is the worker's).
  m_mapWalls.reset();
  const QImage& img = m_demo ? m_demoPlan : m_planImage;
  const PlanCalibration& cal = m_demo ? m_demoCal : m_cal;
  if (!img.isNull() && cal.isCalibrated()) {
    map::PlanFrame frame;
    frame.metresPerPixel = cal.metresPerPixel;
    frame.originU = cal.originPx.x();
    frame.originV = cal.originPx.y();
    frame.rotationDeg = cal.rotationDeg;
    m_mapWalls = app::wallsFromImage(img, frame, m_wallThreshold);
  }
  m_floor->view()->setWalls(m_mapWalls);
}

void MainWindow::sendMapSetup() {
  app::MapSetup setup;
  setup.walls = m_mapWalls;
  setup.start = m_mapStart;
  m_host->setMapSetup(setup);
}

void MainWindow::scheduleMapRerun() {
  if (m_walk && !m_walk->samples.empty()) m_mapRerun.start();
}

void MainWindow::mapForWalk(const QString& walkPath) {
  // A file walk's start pose is the one saved beside it; the demo's is its
  // truth's first row; a live walk keeps the one the user set.
  if (!walkPath.isEmpty()) {
    QString error;
    m_mapStart = app::readStartPose(walkPath, &error);
    if (!error.isEmpty()) warn(error);
  } else if (m_demo) {
    m_mapStart.reset();
  }
  m_floor->view()->setStartPose(m_mapStart);
  sendMapSetup();
}

void MainWindow::setMapStart(const map::MapStart& start) {
  m_mapStart = start;
  m_floor->view()->setStartPose(m_mapStart);
  QString where;
  if (m_walk && m_walk->origin() == app::Walk::Origin::File && !m_currentFile.isEmpty()) {
    QString error;
    if (app::writeStartPose(m_currentFile, start, m_planPath, m_wallThreshold, &error)) {
      where = tr(", saved beside %1").arg(QFileInfo(m_currentFile).fileName());
    } else {
      warn(error);
    }
  }
  statusBar()->showMessage(m_mapWalls
                               ? tr("Start x %1 m, y %2 m, heading %3°%4")
                                     .arg(start.position.x(), 0, 'f', 2)
                                     .arg(start.position.y(), 0, 'f', 2)
                                     .arg(start.yawDeg, 0, 'f', 1)
                                     .arg(where)
                               : tr("Start set; the map estimator needs a calibrated floor plan "
                                    "(File ▸ Open floor plan, Calibrate floor plan)."),
                           10000);
  sendMapSetup();
  scheduleMapRerun();
}

void MainWindow::setWallThreshold(int threshold) {
  threshold = std::clamp(threshold, 1, 255);
  m_floor->setWallThreshold(threshold);
  if (threshold == m_wallThreshold && m_mapWalls) return;
  m_wallThreshold = threshold;
  store().setValue(kWallThresholdKey, threshold);
  rebuildMapWalls();
  sendMapSetup();
  scheduleMapRerun();
}

void MainWindow::checkMapLost() {
  if (!m_run || !m_run->map.active.load()) return;
  if (m_run.get() != m_mapNoticeRun) {
    m_mapNoticeRun = m_run.get();
    m_mapReinitsNoticed = 0;
  }
  const app::MapSnapshot s = m_run->map.snapshot();
  if (s.reinits <= m_mapReinitsNoticed) return;
  m_mapReinitsNoticed = s.reinits;
  warn(tr("Map estimator: the walk was lost (every particle's step crossed a wall) and the "
          "particles were re-initialised around the last estimate; %n time(s) so far, the "
          "last at %1 s. Check the start pose and the wall threshold.",
          "", static_cast<int>(s.reinits))
           .arg(s.lastReinitT, 0, 'f', 1));
}

}  // namespace footnav::ui
