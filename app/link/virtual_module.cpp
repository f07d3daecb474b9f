#include "app/link/virtual_module.hpp"

#include "nav/io/ximu3.hpp"
#include "nav/sim/simulator.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace footnav::link {
namespace {

double parseNumber(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0) {
    throw std::invalid_argument("fault '" + key + "': '" + text + "' is not a non-negative number");
  }
  return v;
}

double parseProbability(const std::string& key, const std::string& text) {
  const double p = parseNumber(key, text);
  if (p > 1.0) throw std::invalid_argument("fault '" + key + "': a probability is at most 1");
  return p;
}

void appendBytes(std::string& out, const std::vector<std::uint8_t>& bytes) {
  out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

/// The virtual x-IMU3's clocks: microseconds since it was "switched on", about
/// 71.6 minutes before the walk, so the timestamps cross 2^32 a second in;
/// the magnetometer on its own clock, offset from the inertial one.
constexpr std::uint64_t kXImu3StartUs = 4'294'000'000ULL;
constexpr std::uint64_t kXImu3MagClockOffsetUs = 3210;
constexpr double kXImu3MagFirstS = 0.0123;

bool validDivisor(int d, std::initializer_list<int> allowed) {
  return d == 0 || std::find(allowed.begin(), allowed.end(), d) != allowed.end();
}

std::string joinInfo(const Metadata& info) {
  std::string s;
  for (const auto& [k, v] : info) s += (s.empty() ? "" : ";") + k + "=" + v;
  return s;
}

}  // namespace

VirtualFaults VirtualFaults::parse(const std::string& spec) {
  VirtualFaults f;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      throw std::invalid_argument("fault '" + item +
                                  "': expected key=value (garbage, badcrc, drop, unplug)");
    }
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (key == "garbage") {
      f.garbage = parseProbability(key, value);
    } else if (key == "badcrc") {
      f.badCrc = parseProbability(key, value);
    } else if (key == "drop" || key == "lost") {
      f.drop = parseProbability(key, value);
    } else if (key == "unplug") {
      const auto colon = value.find(':');
      if (colon == std::string::npos) {
        throw std::invalid_argument("fault 'unplug': expected unplug=AT:SECONDS, e.g. unplug=10:2");
      }
      f.unplugs.emplace_back(parseNumber(key, value.substr(0, colon)),
                             parseNumber(key, value.substr(colon + 1)));
    } else {
      throw std::invalid_argument("unknown fault '" + key +
                                  "' (known: garbage, badcrc, drop, unplug)");
    }
  }
  std::sort(f.unplugs.begin(), f.unplugs.end());
  return f;
}

io::WalkLog VirtualModule::simulatedWalk(const std::string& route, double rateHz,
                                         std::uint64_t seed, int laps) {
  sim::SimConfig cfg;
  cfg.laps = laps;
  cfg.route = route;
  cfg.rateHz = rateHz;
  cfg.seed = seed;
  return sim::simulate(cfg).log;
}

VirtualModule::VirtualModule(io::WalkLog walk, VirtualModuleConfig cfg)
    : m_walk(std::move(walk)), m_cfg(std::move(cfg)), m_rng(m_cfg.seed) {
  if (m_cfg.encoding == io::Encoding::Auto) m_cfg.encoding = io::Encoding::Binary;
  m_x.binary = !m_cfg.xImu3Ascii;
  m_nextMagT = kXImu3MagFirstS;
  m_rateHz = m_walk.rateHz > 0 ? m_walk.rateHz : 100.0;
  if (!m_walk.samples.empty()) {
    m_duration = m_walk.samples.back().t - m_walk.samples.front().t + 1.0 / m_rateHz;
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", m_rateHz);
  m_info = {
      {"model", "footnav-virtual"}, {"fw", "1.0"}, {"rate_hz", rate}, {"source", m_cfg.sourceName}};
}

bool VirtualModule::finished() const { return !m_cfg.loop && m_next >= m_walk.samples.size(); }

double VirtualModule::nextSampleTime() const {
  const std::size_t n = m_walk.samples.size();
  if (n == 0) return INFINITY;
  const std::uint64_t loop = m_next / n;
  const std::size_t i = m_next % n;
  return (m_walk.samples[i].t - m_walk.samples.front().t) + double(loop) * m_duration;
}

std::optional<double> VirtualModule::unplugEnd(double t) const {
  for (const auto& [at, span] : m_cfg.faults.unplugs) {
    if (t >= at && t < at + span) return at + span;
  }
  return std::nullopt;
}

void VirtualModule::connectionStarted(std::string& out) {
  if (isXImu3()) return;  // no greeting: the data messages just flow
  if (m_cfg.encoding == io::Encoding::Text) {
    out += "# rate_hz: " + metaValue(m_info, "rate_hz") + "\n";
    out += "# device: " + joinInfo(m_info) + "\n";
    out += m_walk.hasMag ? "t,ax,ay,az,gx,gy,gz,mx,my,mz\n" : "t,ax,ay,az,gx,gy,gz\n";
  } else {
    appendBytes(out, io::encodeInfoFrame(m_info));
  }
  ++m_counters.infoFrames;
}

void VirtualModule::produce(double untilS, std::string& out) {
  const std::size_t n = m_walk.samples.size();
  if (n == 0 || !m_streaming) return;
  while (!finished()) {
    const double t = nextSampleTime();
    if (t >= untilS) break;
    const std::size_t i = m_next % n;
    if (isXImu3() && m_x.pending && t >= m_x.lastWriteS + 2.0) xImu3ApplyPending();
    if (inUnplug(t)) {
      ++m_counters.unpluggedSamples;
    } else {
      if (isXImu3()) {
        m_lastIndex = i;
        xImu3Magnetometer(t, out);
      }
      emitSample(i, t, out);
    }
    m_lastProduced = t;
    ++m_next;
    if (m_next % n == 0) ++m_counters.loops;
  }
}

void VirtualModule::emitSample(std::size_t index, double moduleT, std::string& out) {
  if (isXImu3()) {  // a divisor > 1: one message of the mean of that many samples
    if (m_x.inertialDivisor == 0) return;  // inertial messages off
    m_sumGyr += m_walk.samples[index].gyr;
    m_sumAcc += m_walk.samples[index].acc;
    ++m_summed;
    int k = 1;
    if (m_x.inertialDivisor > 0) {
      k = std::max(1, static_cast<int>(std::lround(m_rateHz * m_x.inertialDivisor / 400.0)));
    }
    if (m_summed < k) return;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const VirtualFaults& f = m_cfg.faults;
  if (f.garbage > 0 && u(m_rng) < f.garbage) {
    const int count = std::uniform_int_distribution<int>(1, 32)(m_rng);
    for (int k = 0; k < count; ++k) {
      // Text: printable junk ending in a newline, so it is one bad line.
      const bool text = m_cfg.encoding == io::Encoding::Text || (isXImu3() && !m_x.binary);
      const int c =
          text ? (k + 1 == count ? '\n' : std::uniform_int_distribution<int>('a', 'z')(m_rng))
               : std::uniform_int_distribution<int>(0, 255)(m_rng);
      out.push_back(static_cast<char>(c));
    }
    m_counters.garbageBytes += static_cast<std::uint64_t>(count);
  }
  if (f.drop > 0 && u(m_rng) < f.drop) {
    ++m_counters.droppedFrames;
    m_summed = 0;
    m_sumGyr.setZero();
    m_sumAcc.setZero();
    return;
  }
  const bool corrupt = f.badCrc > 0 && u(m_rng) < f.badCrc;
  ImuSample s = m_walk.samples[index];
  s.t = moduleT;
  std::string bytes;
  if (isXImu3()) {
    xImu3Sample(index, moduleT, corrupt, bytes);
  } else if (m_cfg.encoding == io::Encoding::Text) {
    bytes = io::encodeTextLine(s);
    if (corrupt) bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(bytes.find(',')), 'x');
  } else {
    const auto seq = static_cast<std::uint32_t>(m_next);
    const auto tUs =
        static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(moduleT * 1e6)));
    auto frame = io::encodeSampleFrame(seq, tUs, s);
    if (corrupt) frame[frame.size() - 1] ^= 0x5A;  // CRC no longer matches
    bytes.assign(reinterpret_cast<const char*>(frame.data()), frame.size());
  }
  if (corrupt) ++m_counters.badCrcFrames;
  ++m_counters.samplesSent;
  m_counters.bytesSent += bytes.size();
  out += bytes;
}

void VirtualModule::xImu3Sample(std::size_t index, double moduleT, bool corrupt,
                                std::string& bytes) {
  (void)index;
  const double n = std::max(1, m_summed);
  const Vec3 gyrDps = m_sumGyr / n * kRadToDeg;
  const Vec3 accG = m_sumAcc / n / kStandardGravity;
  m_sumGyr.setZero();
  m_sumAcc.setZero();
  m_summed = 0;
  const std::array<float, 6> v = {static_cast<float>(gyrDps.x()), static_cast<float>(gyrDps.y()),
                                  static_cast<float>(gyrDps.z()), static_cast<float>(accG.x()),
                                  static_cast<float>(accG.y()),   static_cast<float>(accG.z())};
  const std::uint64_t tUs = kXImu3StartUs + static_cast<std::uint64_t>(std::llround(moduleT * 1e6));
  if (m_x.binary) {
    const auto b = io::ximu3::encodeBinary('I', tUs, v);
    bytes.assign(reinterpret_cast<const char*>(b.data()), b.size());
  } else {
    bytes = io::ximu3::encodeAscii('I', tUs, v);
  }
  // No CRC on an x-IMU3: "bad CRC" is a message cut short, which swallows the next.
  if (corrupt) bytes.resize(bytes.size() / 2);
}

void VirtualModule::xImu3Magnetometer(double untilS, std::string& out) {
  if (!m_walk.hasMag || m_x.magnetometerDivisor == 0) {
    m_nextMagT = std::max(m_nextMagT, untilS);
    return;
  }
  const double period = 0.05 * m_x.magnetometerDivisor;
  while (m_nextMagT <= untilS) {
    const Vec3 au = m_walk.samples[m_lastIndex].mag / 50.0;  // 1 a.u. ~ 50 uT (section 7)
    const std::uint64_t tUs = kXImu3StartUs + kXImu3MagClockOffsetUs +
                              static_cast<std::uint64_t>(std::llround(m_nextMagT * 1e6));
    if (au.allFinite()) {
      const std::array<float, 3> v = {static_cast<float>(au.x()), static_cast<float>(au.y()),
                                      static_cast<float>(au.z())};
      if (m_x.binary) {
        const auto b = io::ximu3::encodeBinary('M', tUs, v);
        out.append(reinterpret_cast<const char*>(b.data()), b.size());
      } else {
        out += io::ximu3::encodeAscii('M', tUs, v);
      }
      ++m_counters.magnetometerSent;
    }
    m_nextMagT += period;
  }
}

void VirtualModule::xImu3ApplyPending() {
  if (!m_x.pending) return;
  m_x.inertialDivisor = m_x.pendingInertial;
  m_x.magnetometerDivisor = m_x.pendingMagnetometer;
  m_x.binary = m_x.pendingBinary;
  m_x.pending = false;
  m_summed = 0;
  m_sumGyr.setZero();
  m_sumAcc.setZero();
}

void VirtualModule::xImu3Command(std::string_view json, double moduleT, std::string& out) {
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.size() != 1) return;  // not a command: ignored
  ++m_counters.hostCommands;
  const std::string key = j.begin().key();
  const nlohmann::json& v = j.begin().value();
  const std::string k = io::ximu3::normaliseKey(key);
  nlohmann::json answer;
  const auto error = [&](const char* text) { answer = {{"error", text}}; };
  const auto write = [&] {
    if (!m_x.pending) {
      m_x.pendingInertial = m_x.inertialDivisor;
      m_x.pendingMagnetometer = m_x.magnetometerDivisor;
      m_x.pendingBinary = m_x.binary;
    }
    m_x.pending = true;
    m_x.lastWriteS = moduleT;
  };
  const std::vector<std::pair<std::string, std::string>> readOnly = {
      {"devicename", "x-IMU3"},
      {"serialnumber", kXImu3Serial},
      {"firmwareversion", "v1.0.0 (footnav virtual x-IMU3)"},
      {"hardwareversion", "footnav virtual"},
      {"bootloaderversion", "none"}};
  const auto ro =
      std::find_if(readOnly.begin(), readOnly.end(), [&](const auto& p) { return p.first == k; });
  if (k == "ping") {
    answer = {{"interface", "USB"}, {"name", "x-IMU3"}, {"sn", kXImu3Serial}};
  } else if (ro != readOnly.end()) {
    if (v.is_null()) {
      answer = ro->second;
    } else {
      error("Unable to write read-only setting");
    }
  } else if (k == "inertialmessageratedivisor" || k == "magnetometermessageratedivisor") {
    const bool inertial = k[0] == 'i';
    if (v.is_null()) {
      answer = inertial ? std::max(0, m_x.inertialDivisor) : m_x.magnetometerDivisor;
    } else if (v.is_number_integer() &&
               (inertial ? validDivisor(v.get<int>(),
                                        {1, 2, 4, 5, 8, 10, 16, 20, 25, 40, 50, 80, 100, 200, 400})
                         : validDivisor(v.get<int>(), {1, 2, 4, 5, 10, 20}))) {
      write();
      (inertial ? m_x.pendingInertial : m_x.pendingMagnetometer) = v.get<int>();
      answer = v;
    } else {
      error("Invalid value");
    }
  } else if (k == "binarymodeenabled") {
    if (v.is_null()) {
      answer = m_x.binary;
    } else if (v.is_boolean()) {
      write();
      m_x.pendingBinary = v.get<bool>();
      answer = v;
    } else {
      error("Invalid value");
    }
  } else if (k == "apply") {
    xImu3ApplyPending();
    answer = nullptr;
  } else if (k == "save" || k == "default") {
    answer = nullptr;
  } else if (k == "note" && v.is_string()) {
    answer = v;
    const std::uint64_t tUs =
        kXImu3StartUs + static_cast<std::uint64_t>(std::llround(moduleT * 1e6));
    const auto n = io::ximu3::encodeText('N', tUs, v.get<std::string>(), m_x.binary);
    out.append(reinterpret_cast<const char*>(n.data()), n.size());
  } else if (k.size() > 20 && k.compare(k.size() - 18, 18, "messageratedivisor") == 0 &&
             v.is_number_integer()) {
    answer = v;  // the outputs footnav does not use: accepted, not simulated
  } else {
    error("Unknown key");
  }
  out += nlohmann::json({{key, answer}}).dump() + "\n";
  ++m_counters.answers;
}

void VirtualModule::handleHostBytes(std::span<const std::uint8_t> bytes, std::string& out) {
  if (isXImu3()) {
    for (std::uint8_t b : bytes) {
      if (b != '\n') {
        if (m_hostLine.size() < 4096) m_hostLine.push_back(static_cast<char>(b));
        continue;
      }
      if (!m_hostLine.empty() && m_hostLine.back() == '\r') m_hostLine.pop_back();
      if (!m_hostLine.empty() && m_hostLine.front() == '{') {
        xImu3Command(m_hostLine, m_lastProduced, out);
      }
      m_hostLine.clear();
    }
    return;
  }
  std::vector<HostCommand> cmds;
  m_commands.feed(bytes, cmds);
  for (const HostCommand& c : cmds) {
    ++m_counters.hostCommands;
    if (c.type == kCmdInfo) {
      appendBytes(out, io::encodeInfoFrame(m_info));
      ++m_counters.infoFrames;
    } else if (c.type == kCmdStop) {
      m_streaming = false;
    } else if (c.type == kCmdStart) {
      m_streaming = true;  // the rate is fixed by the walk; a different rate is not resampled
    }
  }
}

// ---------------------------------------------------------------------------

VirtualModuleSource::VirtualModuleSource(io::WalkLog walk, VirtualModuleConfig cfg, double speed,
                                         QObject* parent)
    : ByteSource(parent), m_module(std::move(walk), std::move(cfg)), m_speed(speed), m_timer(this) {
  m_timer.setTimerType(Qt::PreciseTimer);
  connect(&m_timer, &QTimer::timeout, this, &VirtualModuleSource::tick);
}

VirtualModuleSource* VirtualModuleSource::demo(QObject* parent) {
  VirtualModuleConfig cfg;
  cfg.loop = true;
  cfg.sourceName = "route:paper";
  // 40 laps of the open paper route walk it back and forth for about 15 minutes
  // without the jump a restart at the start pose would be (the route's ends
  // are 0.14 m and 40 deg of heading apart); only then does the demo loop.
  return new VirtualModuleSource(VirtualModule::simulatedWalk("paper", 100.0, 1, 40), cfg, 1.0,
                                 parent);
}

QString VirtualModuleSource::description() const {
  return tr("virtual module (%1, %2 Hz)")
      .arg(QString::fromStdString(metaValue(m_module.deviceInfo(), "source")))
      .arg(m_module.rateHz());
}

bool VirtualModuleSource::open() {
  if (m_open) return true;
  if (m_module.walk().samples.empty()) {
    emit errorOccurred(tr("The virtual module has no samples to send."));
    return false;
  }
  m_open = true;
  m_unplugged = false;
  m_lastUs = monotonicUs();
  m_pending.clear();
  m_module.connectionStarted(m_pending);
  emit connectionChanged(true, tr("Connected to the %1.").arg(description()));
  m_timer.start(5);
  return true;
}

void VirtualModuleSource::close() {
  if (!m_open) return;
  m_timer.stop();
  m_open = false;
  if (!m_unplugged) emit connectionChanged(false, tr("Closed the virtual module."));
  m_unplugged = false;
}

void VirtualModuleSource::write(const QByteArray& bytes) {
  if (!m_open) return;
  const auto* p = reinterpret_cast<const std::uint8_t*>(bytes.constData());
  m_module.handleHostBytes(std::span<const std::uint8_t>(p, static_cast<std::size_t>(bytes.size())),
                           m_pending);
}

void VirtualModuleSource::setSpeed(double speed) { m_speed = std::max(0.01, speed); }

void VirtualModuleSource::tick() {
  const qint64 now = monotonicUs();
  const double dt = double(now - m_lastUs) * 1e-6;
  m_lastUs = now;
  if (m_module.streaming()) m_moduleTime += dt * m_speed;
  // produce() leaves out the samples of an unplug window, so what it gives is
  // either before the window (sent before "unplugged") or after it.
  m_module.produce(m_moduleTime, m_pending);
  const bool unplugged = m_module.unplugEnd(m_moduleTime).has_value();
  if (unplugged && !m_unplugged) {
    flushPending(now);
    m_unplugged = true;
    m_module.countUnplug();
    emit connectionChanged(false, tr("The virtual module was unplugged (injected fault)."));
  } else if (!unplugged && m_unplugged) {
    m_unplugged = false;
    emit connectionChanged(true, tr("The virtual module is back (injected fault ended)."));
  }
  if (m_unplugged) {
    m_pending.clear();  // host replies meanwhile go nowhere
    return;
  }
  flushPending(now);
  if (m_module.finished() && !m_finishedSent) {
    m_finishedSent = true;
    emit finished();
  }
}

void VirtualModuleSource::flushPending(qint64 now) {
  if (m_pending.empty()) return;
  // Taken first: the receiver may answer from inside the signal (an x-IMU3
  // host does), and what the module says back goes into m_pending again.
  const QByteArray bytes(m_pending.data(), static_cast<qsizetype>(m_pending.size()));
  m_pending.clear();
  emit bytesArrived(bytes, now);
}

// ---------------------------------------------------------------------------

PtyServer::~PtyServer() { close(); }

bool PtyServer::open(std::string* error) {
  close();
  const auto fail = [&](const char* what) {
    *error = std::string(what) + ": " + std::strerror(errno);
    close();
    return false;
  };
  m_master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (m_master < 0) return fail("posix_openpt");
  ::fcntl(m_master, F_SETFD, FD_CLOEXEC);
  if (::grantpt(m_master) != 0) return fail("grantpt");
  if (::unlockpt(m_master) != 0) return fail("unlockpt");
  char name[128];
  if (::ptsname_r(m_master, name, sizeof name) != 0) return fail("ptsname");
  m_slave = name;
  // Raw termios on the slave so that nothing is echoed or held for a line;
  // closing it again leaves the master in hang-up until a receiver opens it.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0) return fail("open slave");
  termios tio{};
  if (::tcgetattr(slave, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::cfsetispeed(&tio, B921600);
    ::cfsetospeed(&tio, B921600);
    ::tcsetattr(slave, TCSANOW, &tio);
  }
  ::close(slave);
  return true;
}

void PtyServer::close() {
  if (m_master >= 0) ::close(m_master);
  m_master = -1;
  m_slave.clear();
}

bool PtyServer::readerConnected() const {
  if (m_master < 0) return false;
  pollfd p{m_master, POLLIN, 0};
  if (::poll(&p, 1, 0) < 0) return false;
  return (p.revents & POLLHUP) == 0;
}

bool PtyServer::writeSome(std::string& data) {
  while (!data.empty()) {
    const ssize_t n = ::write(m_master, data.data(), data.size());
    if (n > 0) {
      data.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;  // the pty is full; later
    return false;
  }
  return true;
}

void PtyServer::readAvailable(std::string& out) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(m_master, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return;  // EAGAIN, or EIO while no receiver is connected
  }
}

void PtyServer::wait(int timeoutMs) const {
  pollfd p{m_master, POLLIN, 0};
  const int r = ::poll(&p, m_master >= 0 ? 1 : 0, timeoutMs);
  // POLLHUP stays set while no receiver is connected: sleep instead of spinning.
  if (r > 0 && (p.revents & POLLHUP) != 0) ::poll(nullptr, 0, timeoutMs);
}

bool replaceSymlink(const std::string& link, const std::string& target, std::string* error) {
  struct stat st {};
  if (::lstat(link.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      *error = link + " exists and is not a symlink; not replacing it";
      return false;
    }
    ::unlink(link.c_str());
  }
  if (::symlink(target.c_str(), link.c_str()) != 0) {
    *error = "cannot create the symlink " + link + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace footnav::link
