// The window's speed figures (issue 5, "What it must show"), driving the real
// window offscreen:
//   Live1kHz:  the virtual module at 1 kHz for FOOTNAV_BENCH_LIVE_S (60) s with
//              every panel visible: samples lost, event-loop latency p99,
//              sample-to-screen latency p99.
//   OpenHour:  a one-hour 100 Hz walk opened, processed and fully drawn: time
//              and the process's peak memory (VmHWM).
//   Scrub:     moving the cursor over that walk and repainting every panel.
// Scrub time is the cursor move plus the repaint of what it invalidated
// (posted update requests processed until none is left).
// Run: QT_QPA_PLATFORM=offscreen build/tests/bench_window
// The open split: open_loaded_s ends when the worker signals the walk read and
// processed (timed in the worker thread); open_refresh_s is from there until
// the panels took the data (the window's own loadFinished handler refreshes
// every panel and fits the floor plan); open_paint_s is the first full paint;
// open_window_s is the two together. When the refresh timer fires between
// the worker's signal and the window's handler, the paint happens inside
// open_refresh_s: compare open_window_s.
// Instruction counts of just the refresh and paint (the part the window owns):
//   QT_QPA_PLATFORM=offscreen valgrind --tool=callgrind --instr-atstart=no
//       build/tests/bench_window --benchmark_filter=OpenHour
// (instrumentation starts when the worker signals the end of the load and
// stops after the first paint).
// The hour walk is simulated once by a child process (so its memory is not
// counted here) into $TMPDIR/footnav_bench_hour.csv.
#include "app/worker.hpp"
#include "nav/io/log_io.hpp"
#include "nav/sim/simulator.hpp"
#include "ui/main_window.hpp"
#include "ui/raw_panel.hpp"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QPaintEvent>
#include <QProcess>
#include <QStandardPaths>
#include <QTimer>

#include <benchmark/benchmark.h>
#if __has_include(<valgrind/callgrind.h>)  // Debian's valgrind package; not a dependency
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include <pthread.h>
#include <sys/resource.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

using namespace footnav;

namespace {

qint64 steadyUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Minor page faults of the calling thread so far (a fault costs ~10 us on
/// the build machine's VM: fresh memory in a redraw is not free).
long threadMinorFaults() {
  rusage ru{};
  getrusage(RUSAGE_THREAD, &ru);
  return ru.ru_minflt;
}

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * double(v.size() - 1))];
}

long peakRssKb() {
  QFile f(QStringLiteral("/proc/self/status"));
  if (!f.open(QIODevice::ReadOnly)) return -1;
  for (const QByteArray& line : f.readAll().split('\n')) {
    if (line.startsWith("VmHWM:")) return line.mid(6).trimmed().split(' ').first().toLong();
  }
  return -1;
}

void wait(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

/// Records paint-time latency of the newest sample on one chart's viewport.
class PaintProbe : public QObject {
 public:
  PaintProbe(ui::MainWindow* w, QWidget* target) : m_window(w) { target->installEventFilter(this); }
  std::vector<double> latenciesMs;

 protected:
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::Paint) {
      const qint64 arrival = m_window->lastRefreshArrivalUs();
      if (arrival > 0) latenciesMs.push_back(double(steadyUs() - arrival) / 1000.0);
    }
    return QObject::eventFilter(o, e);
  }

 private:
  ui::MainWindow* m_window;
};

QString hourWalkPath() { return QDir::temp().filePath(QStringLiteral("footnav_bench_hour.csv")); }

/// Child-process mode: simulate a one-hour 100 Hz walk along the paper's route, looped.
int makeHourWalk(const QString& path) {
  sim::SimConfig cfg;
  cfg.rateHz = 100.0;
  const auto route = sim::namedRoute("paper");
  while (cfg.waypoints.size() < 1500) {
    for (const Checkpoint& c : route) cfg.waypoints.push_back(c);
  }
  sim::SimResult r = sim::simulate(cfg);
  std::size_t n = r.log.samples.size();
  while (n > 0 && r.log.samples[n - 1].t > 3600.0) --n;
  r.log.samples.resize(n);
  io::writeLogFile(path.toStdString(), r.log);
  std::fprintf(stderr, "bench_window: wrote %zu samples (%.0f s) to %s\n", n,
               n ? r.log.samples[n - 1].t : 0.0, qPrintable(path));
  return 0;
}

bool ensureHourWalk() {
  if (QFileInfo::exists(hourWalkPath())) return true;
  QProcess p;
  p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  p.start(QCoreApplication::applicationFilePath(),
          {QStringLiteral("--make-hour-walk"), hourWalkPath()});
  return p.waitForFinished(600000) && p.exitCode() == 0 && QFileInfo::exists(hourWalkPath());
}

void BM_Live1kHz(benchmark::State& state) {
  const int seconds = qEnvironmentVariableIsSet("FOOTNAV_BENCH_LIVE_S")
                          ? qEnvironmentVariableIntValue("FOOTNAV_BENCH_LIVE_S")
                          : 60;
  for (auto _ : state) {
    ui::MainWindow w(app::defaultSourceFactory(), [] { return QList<link::PortInfo>{}; });
    w.resize(1600, 1000);
    w.show();
    PaintProbe probe(&w, w.rawPanel()->chart(0)->viewport());
    std::vector<double> lateness;
    QElapsedTimer tick;
    QTimer loopProbe;
    loopProbe.setTimerType(Qt::PreciseTimer);
    loopProbe.setInterval(10);
    QObject::connect(&loopProbe, &QTimer::timeout, [&] {
      if (tick.isValid())
        lateness.push_back(std::max(0.0, double(tick.nsecsElapsed()) / 1e6 - 10.0));
      tick.restart();
    });
    w.startDemo(1000.0, 1.0);
    wait(1500);  // connect, alignment
    const quint64 startSamples = w.status().samples;
    QElapsedTimer clock;
    clock.start();
    loopProbe.start();
    probe.latenciesMs.clear();
    wait(seconds * 1000);
    loopProbe.stop();
    const double elapsed = double(clock.elapsed()) / 1000.0;
    wait(300);
    const app::WorkerStatus st = w.status();
    const double received = double(st.samples - startSamples);
    state.counters["samples"] = double(st.samples);
    state.counters["rate_hz"] = received / elapsed;
    state.counters["lost"] = double(st.counters.lostSamples + st.counters.rejectedSamples);
    state.counters["crc_errors"] = double(st.counters.crcErrors);
    state.counters["loop_latency_p99_ms"] = percentile(lateness, 0.99);
    state.counters["loop_latency_max_ms"] = percentile(lateness, 1.0);
    state.counters["sample_to_screen_p50_ms"] = percentile(probe.latenciesMs, 0.5);
    state.counters["sample_to_screen_p99_ms"] = percentile(probe.latenciesMs, 0.99);
    state.counters["frames"] = double(probe.latenciesMs.size());
    state.counters["peak_rss_mb"] = double(peakRssKb()) / 1024.0;
  }
}

void BM_OpenHourAndScrub(benchmark::State& state) {
  if (!ensureHourWalk()) {
    state.SkipWithError("could not simulate the one-hour walk");
    return;
  }
  for (auto _ : state) {
    ui::MainWindow w(app::defaultSourceFactory(), [] { return QList<link::PortInfo>{}; });
    w.resize(1600, 1000);
    w.show();
    wait(300);
    const long baseKb = peakRssKb();
    QElapsedTimer clock;
    clock.start();
    // Wait in an event loop: processEvents(WaitForMoreEvents, ms) drops the
    // wait flag and spun a whole core here while the worker's two threads
    // wanted both.
    QEventLoop loaded;
    // The worker's own signal, in its thread: the moment the walk is processed,
    // and the GUI thread's CPU clock then (so open_window_cpu_s is the GUI
    // thread's CPU over the window's part, steadier than wall time on a
    // machine someone else is using).
    std::atomic<qint64> workerDoneNs{0};
    std::atomic<double> guiCpuAtDoneMs{0.0};
    clockid_t guiClock{};
    pthread_getcpuclockid(pthread_self(), &guiClock);
    const QMetaObject::Connection workerDone = QObject::connect(
        w.host()->worker(), &app::Worker::loadFinished, w.host()->worker(),
        [&] {
          workerDoneNs = clock.nsecsElapsed();
          timespec ts{};
          clock_gettime(guiClock, &ts);
          guiCpuAtDoneMs = double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
          CALLGRIND_START_INSTRUMENTATION;
        },
        Qt::DirectConnection);
    QObject::connect(&w, &ui::MainWindow::loadFinished, [&](bool, const QString& msg) {
      std::fprintf(stderr, "bench_window: %s\n", qPrintable(msg));
      loaded.quit();
    });
    const long faults0 = threadMinorFaults();  // the GUI thread waits while the worker loads
    w.openFile(hourWalkPath());
    loaded.exec();
    QObject::disconnect(workerDone);
    state.counters["peak_rss_before_draw_mb"] = double(peakRssKb()) / 1024.0;
    const double loadedS = double(workerDoneNs.load()) / 1e9;
    w.refreshNow();  // nothing left to take: the window refreshed on loadFinished
    const double refreshedS = double(clock.nsecsElapsed()) / 1e9;
    w.repaint();  // every dock painted now
    for (QDockWidget* d : w.docks()) d->widget()->repaint();
    QCoreApplication::processEvents();
    const double openS = double(clock.nsecsElapsed()) / 1e9;
    CALLGRIND_STOP_INSTRUMENTATION;
    state.counters["open_gui_page_faults"] = double(threadMinorFaults() - faults0);
    state.counters["open_loaded_s"] = loadedS;                // read + processed (worker)
    state.counters["open_refresh_s"] = refreshedS - loadedS;  // panels take the data
    state.counters["open_paint_s"] = openS - refreshedS;      // every dock painted
    state.counters["open_window_s"] = openS - loadedS;        // refresh + paint: the window's part
    state.counters["open_window_cpu_s"] = (threadCpuMs() - guiCpuAtDoneMs.load()) / 1000.0;
    state.counters["open_process_draw_s"] = openS;
    state.counters["samples"] = double(w.status().samples);
    state.counters["peak_rss_mb"] = double(peakRssKb()) / 1024.0;
    state.counters["base_rss_mb"] = double(baseKb) / 1024.0;
    state.counters["walk_store_mb"] = double(w.walk()->bytes()) / (1024.0 * 1024.0);

    // FOOTNAV_BENCH_OPEN_ONLY: stop here (profiling the open alone).
    if (qEnvironmentVariableIsSet("FOOTNAV_BENCH_OPEN_ONLY")) continue;
    // Scrub: move the cursor to 60 places and repaint every panel each time.
    std::vector<double> redraw, redrawCpu;
    const double t0 = w.status().walkStart;
    const double t1 = w.status().walkEnd;
    for (int i = 0; i < 60; ++i) {
      const double t = t0 + (t1 - t0) * (i + 0.5) / 60.0;
      QElapsedTimer c;
      c.start();
      const double cpu0 = threadCpuMs();
      w.setCursorTime(t);
      // What the move invalidated (cursor lines, markers, labels) is painted here.
      QCoreApplication::sendPostedEvents();
      QCoreApplication::processEvents();
      redraw.push_back(double(c.nsecsElapsed()) / 1e6);
      redrawCpu.push_back(threadCpuMs() - cpu0);
    }
    state.counters["scrub_redraw_p50_ms"] = percentile(redraw, 0.5);
    state.counters["scrub_redraw_max_ms"] = percentile(redraw, 1.0);
    state.counters["scrub_redraw_cpu_p50_ms"] = percentile(redrawCpu, 0.5);
  }
}

}  // namespace

BENCHMARK(BM_OpenHourAndScrub)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Live1kHz)->Iterations(1)->Unit(benchmark::kSecond);

int main(int argc, char** argv) {
  if (argc == 3 && QByteArray(argv[1]) == "--make-hour-walk") {
    return makeHourWalk(QString::fromLocal8Bit(argv[2]));
  }
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
