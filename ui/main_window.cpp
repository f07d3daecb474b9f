#include "ui/main_window.hpp"

#include "ui/attitude_panel.hpp"
#include "ui/banner.hpp"
#include "ui/connection_bar.hpp"
#include "ui/errors_panel.hpp"
#include "ui/floor_plan_panel.hpp"
#include "ui/raw_panel.hpp"
#include "ui/timeline_bar.hpp"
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
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>

namespace footnav::ui {

namespace {
constexpr int kRefreshMs = 33;  // ~30 Hz (architecture.md "Panels")

QLabel* statusLabel(const QString& tip) {
  auto* l = new QLabel;
  l->setToolTip(tip);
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

  m_refreshTimer.setInterval(kRefreshMs);
  m_refreshTimer.setTimerType(Qt::PreciseTimer);
  connect(&m_refreshTimer, &QTimer::timeout, this, &MainWindow::refreshNow);
  m_refreshTimer.start();
  resize(1600, 1000);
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
  const std::array<QString, 5> titles = {tr("Raw sensors"), tr("Attitude"), tr("ZUPT detector"),
                                         tr("Floor plan"), tr("Errors and OEKF internals")};
  const std::array<QString, 5> names = {QStringLiteral("rawDock"), QStringLiteral("attitudeDock"),
                                        QStringLiteral("zuptDock"), QStringLiteral("floorDock"),
                                        QStringLiteral("errorsDock")};
  for (std::size_t i = 0; i < 5; ++i) {
    auto* dock = new QDockWidget(titles[i], this);
    dock->setObjectName(names[i]);
    dock->setWidget(m_panels[i]);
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
}

void MainWindow::restoreLayout() {
  const QByteArray geo = m_settings.windowGeometry();
  const QByteArray state = m_settings.windowState();
  if (!geo.isEmpty()) restoreGeometry(geo);
  if (!state.isEmpty()) restoreState(state);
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
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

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
  m_sbSource = statusLabel(tr("Source"));
  m_sbRate = statusLabel(tr("Sample rate measured over the last second (module clock for files)"));
  m_sbSamples = statusLabel(tr("Samples received or loaded"));
  m_sbLost = statusLabel(tr("Samples lost on the link (sequence gaps) or in the log (time gaps)"));
  m_sbCrc = statusLabel(tr("Frames whose CRC failed, and text lines that did not parse"));
  m_sbStance = statusLabel(tr("Share of epochs in stance (last 10 s live, whole walk on replay)"));
  m_progress = new QProgressBar;
  m_progress->setMaximumWidth(220);
  m_progress->setRange(0, 1000);
  m_progress->setTextVisible(true);
  m_progress->hide();
  m_cancel = new QToolButton;
  m_cancel->setText(tr("Cancel"));
  m_cancel->hide();
  connect(m_cancel, &QToolButton::clicked, this, [this] { m_host->cancel(); });
  sb->addWidget(m_sbSource, 1);
  sb->addPermanentWidget(m_progress);
  sb->addPermanentWidget(m_cancel);
  for (QLabel* l : {m_sbRate, m_sbSamples, m_sbLost, m_sbCrc, m_sbStance})
    sb->addPermanentWidget(l);
  updateStatusBar();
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
  m_floor->view()->clearPlanImage();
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
  if (m_demo) {
    m_floor->view()->setPlanImage(kDemoPlanPath, demoPlanWorldRect());
  } else {
    m_floor->view()->clearPlanImage();
    m_settings.setLastPort(spec.port);
    m_settings.setLastBaud(spec.baud);
  }
  m_cursorPinned = false;
  m_timeline->setLiveFollowing(true);
  m_banner->dismiss();
  m_host->startLive(spec);
}

void MainWindow::disconnectSource() { m_host->stopLive(); }

void MainWindow::onRecordRequested(bool on) {
  if (!on) {
    m_host->stopRecording();
    return;
  }
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  const QString suggested = QDir::home().filePath(QStringLiteral("walk-%1.csv").arg(stamp));
  const QString path = QFileDialog::getSaveFileName(this, tr("Record the walk to"), suggested,
                                                    tr("footnav walk log (*.csv)"));
  if (path.isEmpty()) {
    m_connection->recordButton()->setChecked(false);
    return;
  }
  m_host->startRecording(path);
}

// ----- Worker signals --------------------------------------------------------

void MainWindow::onWalkStarted(std::shared_ptr<app::Walk> walk) {
  m_walk = std::move(walk);
  m_run.reset();
  m_cursor = 0.0;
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
    const double window = m_raw->windowSeconds();
    v.t1 = std::max(newest, first + window);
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
  // Live, the raw plots and the floor plan redraw every frame; the attitude,
  // ZUPT and error plots take turns (15 Hz each), which halves a frame's cost
  // at 1 kHz. Their cursors still move every frame.
  ++m_frame;
  for (std::size_t i = 0; i < m_panels.size(); ++i) {
    if (m_docks[i]->isHidden() || m_panels[i]->visibleRegion().isEmpty()) continue;
    const bool everyFrame = !v.live || i == 0 || i == 3;
    const bool turn = (i == 2) == (m_frame % 2 == 0);
    if (everyFrame || turn) {
      m_panels[i]->refresh(v);
    } else {
      m_panels[i]->setCursorTime(v.cursor);
    }
  }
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
  m_sbLost->setText(tr("lost %1").arg(st.counters.lostSamples));
  m_sbCrc->setText(tr("CRC errors %1").arg(st.counters.crcErrors + st.counters.badTextLines));
  m_sbStance->setText(tr("stance %1 %").arg(100.0 * st.stanceFraction, 0, 'f', 0));
  const bool bad = st.counters.lostSamples > 0 || st.counters.crcErrors > 0;
  m_sbLost->setStyleSheet(st.counters.lostSamples > 0 ? QStringLiteral("color:#B23B00;")
                                                      : QString());
  m_sbCrc->setStyleSheet(bad && st.counters.crcErrors > 0 ? QStringLiteral("color:#B23B00;")
                                                          : QString());
  m_sbStance->setStyleSheet(st.stanceWarning ? QStringLiteral("color:#B23B00;font-weight:bold;")
                                             : QString());
}

// ----- Window events ---------------------------------------------------------

void MainWindow::closeEvent(QCloseEvent* event) {
  m_settings.setWindowLayout(saveGeometry(), saveState());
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

}  // namespace footnav::ui
