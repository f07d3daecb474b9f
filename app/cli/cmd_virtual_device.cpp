// footnav-cli virtual-device: a stand-in foot module on a pseudo-terminal
// (cli.md "virtual-device"; docs/link.md for pacing, faults and hang-ups).
#include "app/cli/common.hpp"
#include "app/link/virtual_module.hpp"

#include <QFileInfo>

#include <unistd.h>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace footnav::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) { g_stop = 1; }

void installSignals() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll() returns at once
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

void say(const std::string& text) {
  std::fprintf(stderr, "footnav-cli virtual-device: %s\n", text.c_str());
}

/// Where the module is seen: the slave path on stdout, and the --link symlink.
bool publish(const link::PtyServer& pty, const QString& linkPath) {
  std::printf("%s\n", pty.slavePath().c_str());
  std::fflush(stdout);
  if (linkPath.isEmpty()) return true;
  std::string error;
  if (!link::replaceSymlink(linkPath.toStdString(), pty.slavePath(), &error)) {
    say(error);
    return false;
  }
  return true;
}

void removeLink(const QString& linkPath, const link::PtyServer& pty) {
  if (linkPath.isEmpty()) return;
  char target[PATH_MAX];
  const QByteArray native = linkPath.toLocal8Bit();
  const ssize_t n = ::readlink(native.constData(), target, sizeof target - 1);
  if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == pty.slavePath())
    ::unlink(native.constData());
}

void sleepSeconds(double s) {
  const qint64 until = link::monotonicUs() + static_cast<qint64>(s * 1e6);
  while (!g_stop && link::monotonicUs() < until) ::usleep(5000);
}

void printCounters(const link::VirtualModule& m) {
  const link::VirtualModuleCounters& c = m.counters();
  std::fprintf(
      stderr,
      "counters: samples_sent=%llu bytes_sent=%llu bad_crc_frames=%llu garbage_bytes=%llu "
      "dropped_frames=%llu unplugged_samples=%llu unplugs=%llu loops=%llu info_frames=%llu "
      "host_commands=%llu magnetometer_sent=%llu answers=%llu\n",
      static_cast<unsigned long long>(c.samplesSent), static_cast<unsigned long long>(c.bytesSent),
      static_cast<unsigned long long>(c.badCrcFrames),
      static_cast<unsigned long long>(c.garbageBytes),
      static_cast<unsigned long long>(c.droppedFrames),
      static_cast<unsigned long long>(c.unpluggedSamples),
      static_cast<unsigned long long>(c.unplugs), static_cast<unsigned long long>(c.loops),
      static_cast<unsigned long long>(c.infoFrames),
      static_cast<unsigned long long>(c.hostCommands),
      static_cast<unsigned long long>(c.magnetometerSent),
      static_cast<unsigned long long>(c.answers));
}

/// An unplugged cable: the pty closes (the receiver sees a hang-up) and a new
/// one, at a new path behind the same --link, opens `seconds` of module time later.
bool unplug(link::VirtualModule& module, link::PtyServer& pty, const QString& linkPath,
            std::string& out, double seconds, double speed) {
  // What was sent before the cable came out reaches the receiver first.
  for (int i = 0; i < 50 && !out.empty() && pty.writeSome(out); ++i) ::usleep(2000);
  ::usleep(50000);
  say("unplugging the cable for " + std::to_string(seconds / speed) + " s (injected fault).");
  module.countUnplug();
  removeLink(linkPath, pty);
  pty.close();
  out.clear();
  sleepSeconds(seconds / speed);
  std::string error;
  if (!pty.open(&error)) {
    say("cannot open a new pseudo-terminal: " + error);
    return false;
  }
  if (!publish(pty, linkPath)) return false;
  say("plugged back in.");
  return true;
}

/// The pty loop: stream while a receiver is connected, paced by the monotonic clock
/// in ~5 ms batches; an unplug fault closes the pty and opens a new one.
int serve(link::VirtualModule& module, link::PtyServer& pty, const QString& linkPath,
          double speed) {
  bool connected = false;
  bool endSaid = false;
  double moduleT = 0.0;
  qint64 last = link::monotonicUs();
  std::string out;
  std::string host;
  while (!g_stop) {
    pty.wait(5);
    const qint64 now = link::monotonicUs();
    const double dt = double(now - last) * 1e-6;
    last = now;
    const bool reader = pty.readerConnected();
    if (reader && !connected) {
      connected = true;
      say("a receiver opened the port; streaming.");
      module.connectionStarted(out);
    } else if (!reader && connected) {
      connected = false;
      out.clear();
      if (module.finished()) {
        say("the receiver closed the port after the end of the walk.");
        return kExitOk;
      }
      say("the receiver closed the port; pausing until one opens it again.");
    }
    if (!connected) continue;
    host.clear();
    pty.readAvailable(host);
    if (!host.empty()) {
      module.handleHostBytes(std::span<const std::uint8_t>(
                                 reinterpret_cast<const std::uint8_t*>(host.data()), host.size()),
                             out);
    }
    if (module.streaming()) moduleT += dt * speed;
    module.produce(moduleT, out);  // leaves out an unplug window's samples
    if (!pty.writeSome(out)) {
      say(std::string("writing to the pseudo-terminal failed: ") + std::strerror(errno));
      return kExitDevice;
    }
    if (const auto end = module.unplugEnd(moduleT); end && !module.finished()) {
      if (!unplug(module, pty, linkPath, out, *end - moduleT, speed)) return kExitDevice;
      moduleT = *end;
      connected = false;
      continue;
    }
    if (module.finished() && out.empty() && !endSaid) {
      endSaid = true;
      say("end of stream: " + std::to_string(module.counters().samplesSent) +
          " samples sent; waiting for the receiver to close the port.");
    }
  }
  return kExitOk;
}

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption route("route", "Simulated walk along a named route (default paper).",
                                 "NAME");
  const QCommandLineOption logOpt("log", "Stream a recorded walk log instead.", "LOG");
  const QCommandLineOption linkOpt("link", "Make PATH a symlink to the pseudo-terminal.", "PATH");
  const QCommandLineOption protocol(
      "protocol", "fnb1 (footnav's own) or x-imu3 (an x-io x-IMU3: answers its JSON commands).",
      "P", "fnb1");
  const QCommandLineOption encoding(
      "encoding", "binary or text (FNB1); binary or ascii (x-IMU3, the form it starts in).", "ENC",
      "binary");
  const QCommandLineOption rate("rate", "Sample rate of the simulated walk, Hz.", "HZ", "100");
  const QCommandLineOption speed("speed", "Stream X times faster than real time.", "X", "1");
  const QCommandLineOption loop("loop", "Start over at the end (seq and time keep counting).");
  const QCommandLineOption faults(
      "faults", "Injected faults: garbage=P,badcrc=P,drop=P,unplug=AT:S (docs/link.md).", "SPEC");
  const QCommandLineOption seed("seed", "Seed of the simulation and of the faults.", "N", "1");
  p.addOptions({route, logOpt, linkOpt, protocol, encoding, rate, speed, loop, faults, seed});
  if (auto rc =
          parseArgs(p, args, "A virtual foot module on a pseudo-terminal (no hardware needed)."))
    return *rc;
  const QString cmd = QStringLiteral("virtual-device");
  if (p.isSet(route) && p.isSet(logOpt)) return usageError(cmd, "give --route or --log, not both");
  bool ok = false;
  const double rateHz = p.value(rate).toDouble(&ok);
  if (!ok || !(rateHz > 0) || rateHz > 10000)
    return usageError(cmd, "--rate takes 0 < HZ <= 10000");
  const double speedX = p.value(speed).toDouble(&ok);
  if (!ok || !(speedX > 0) || !std::isfinite(speedX))
    return usageError(cmd, "--speed takes a factor > 0");
  const qulonglong seedN = p.value(seed).toULongLong(&ok);
  if (!ok) return usageError(cmd, "--seed takes a non-negative integer");
  const QString proto = p.value(protocol).toLower();
  const bool xImu3 = proto == "x-imu3" || proto == "ximu3";
  if (!xImu3 && proto != "fnb1") return usageError(cmd, "--protocol takes fnb1 or x-imu3");
  const QString enc = p.value(encoding).toLower();
  if (enc != "binary" && enc != "text" && enc != "ascii")
    return usageError(cmd, "--encoding takes binary, text or ascii");

  link::VirtualModuleConfig cfg;
  cfg.encoding = xImu3                             ? io::Encoding::XImu3
                 : enc == "text" || enc == "ascii" ? io::Encoding::Text
                                                   : io::Encoding::Binary;
  cfg.xImu3Ascii = xImu3 && enc != "binary";
  cfg.loop = p.isSet(loop);
  cfg.seed = seedN;
  try {
    if (p.isSet(faults)) cfg.faults = link::VirtualFaults::parse(p.value(faults).toStdString());
  } catch (const std::invalid_argument& e) {
    return usageError(cmd, QString::fromStdString(e.what()));
  }
  io::WalkLog walk;
  try {
    if (p.isSet(logOpt)) {
      walk = io::readLog(p.value(logOpt).toStdString());
      cfg.sourceName = "log:" + QFileInfo(p.value(logOpt)).fileName().toStdString();
    } else {
      const std::string name = p.isSet(route) ? p.value(route).toStdString() : "paper";
      walk = link::VirtualModule::simulatedWalk(name, rateHz, seedN);
      cfg.sourceName = "route:" + name;
    }
  } catch (const io::InputError& e) {
    return inputError(cmd, e.what());
  } catch (const std::exception& e) {
    return usageError(cmd, QString::fromStdString(e.what()));
  }
  if (walk.samples.empty()) return inputError(cmd, "the walk holds no samples");

  link::VirtualModule module(std::move(walk), cfg);
  link::PtyServer pty;
  std::string error;
  if (!pty.open(&error)) {
    say("cannot open a pseudo-terminal: " + error);
    return kExitDevice;
  }
  installSignals();
  const QString linkPath = p.value(linkOpt);
  if (!publish(pty, linkPath)) return kExitDevice;
  say(std::to_string(module.walk().samples.size()) + " samples at " +
      std::to_string(module.rateHz()) + " Hz (" + std::to_string(module.durationS()) +
      " s), speed " + std::to_string(speedX) + "; waiting for a receiver.");
  const int rc = serve(module, pty, linkPath, speedX);
  removeLink(linkPath, pty);
  pty.close();
  printCounters(module);
  return rc;
}

const Registrar kRegistrar("virtual-device", "A virtual foot module on a pseudo-terminal.", run);

}  // namespace
}  // namespace footnav::cli
