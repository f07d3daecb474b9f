#include "app/link/ximu3_host.hpp"

#include <algorithm>
#include <array>

namespace footnav::link {
namespace {

constexpr int kAnswerTimeoutMs = 500;  // the API's wait, section 5
constexpr int kRetries = 2;
constexpr std::array<int, 15> kInertialDivisors = {1,  2,  4,  5,  8,   10,  16, 20,
                                                   25, 40, 50, 80, 100, 200, 400};
constexpr std::array<int, 6> kMagDivisors = {1, 2, 4, 5, 10, 20};

constexpr int kInertialBaseHz = 400;
constexpr int kMagBaseHz = 20;

template <std::size_t N>
std::vector<int> ratesOf(int baseHz, const std::array<int, N>& divisors) {
  std::vector<int> out;
  out.reserve(N);
  for (int d : divisors) out.push_back(baseHz / d);
  return out;
}

template <std::size_t N>
int divisorFor(int baseHz, int hz, const std::array<int, N>& allowed) {
  for (int d : allowed) {
    if (d * hz == baseHz) return d;
  }
  return -1;
}

}  // namespace

std::vector<int> XImu3Settings::inertialRates() {
  return ratesOf(kInertialBaseHz, kInertialDivisors);
}

std::vector<int> XImu3Settings::magnetometerRates() { return ratesOf(kMagBaseHz, kMagDivisors); }

QString XImu3Settings::validate() const {
  if (inertialHz != 0 && divisorFor(kInertialBaseHz, inertialHz, kInertialDivisors) < 0) {
    return QStringLiteral(
               "x-IMU3 inertial rate %1 Hz is not 400 Hz divided by a documented divisor "
               "(400, 200, 100, 80, 50, 40, 25, 20, 16, 10, 8, 5, 4, 2, 1)")
        .arg(inertialHz);
  }
  if (magnetometerHz != 0 && divisorFor(kMagBaseHz, magnetometerHz, kMagDivisors) < 0) {
    return QStringLiteral(
               "x-IMU3 magnetometer rate %1 Hz is not 20 Hz divided by a documented divisor "
               "(20, 10, 5, 4, 2, 1)")
        .arg(magnetometerHz);
  }
  if (std::find(kAccelRangesG.begin(), kAccelRangesG.end(), accelRangeG) == kAccelRangesG.end()) {
    return QStringLiteral("the x-IMU3 accelerometer range is 24 g (16 g on units before 2020)");
  }
  return {};
}

io::ximu3::DecoderOptions XImu3Settings::decoderOptions() const {
  io::ximu3::DecoderOptions o;
  o.accelRangeG = accelRangeG;
  return o;
}

QString xImu3Summary(const Metadata& info, double rateHz) {
  if (metaValue(info, "protocol") != "x-imu3") return {};
  QStringList parts{QString::fromStdString(metaValue(info, "device_name", "x-IMU3"))};
  const auto add = [&](const char* key, const QString& format) {
    const std::string v = metaValue(info, key);
    if (!v.empty()) parts << format.arg(QString::fromStdString(v));
  };
  add("serial_number", QStringLiteral("%1"));
  add("firmware_version", QStringLiteral("firmware %1"));
  if (rateHz > 0) parts << QStringLiteral("%1 Hz").arg(rateHz, 0, 'g', 4);
  add("form", QStringLiteral("%1"));
  return parts.join(QStringLiteral(", "));
}

QByteArray XImu3Command::bytes() const {
  return QByteArray::fromStdString("{\"" + key + "\":" + value + "}\n");
}

std::vector<XImu3Command> xImu3StartupCommands(const XImu3Settings& s) {
  std::vector<XImu3Command> c = {
      {"ping"}, {"serial_number"}, {"firmware_version"}, {"hardware_version"}};
  if (!s.configure) return c;
  const int di =
      s.inertialHz > 0 ? divisorFor(kInertialBaseHz, s.inertialHz, kInertialDivisors) : -1;
  const int dm = s.magnetometerHz > 0 ? divisorFor(kMagBaseHz, s.magnetometerHz, kMagDivisors) : -1;
  if (di > 0) c.push_back({"inertial_message_rate_divisor", std::to_string(di)});
  if (dm > 0) c.push_back({"magnetometer_message_rate_divisor", std::to_string(dm)});
  // Outputs footnav does not use, off to save bandwidth (section 5's start-up).
  c.push_back({"ahrs_message_rate_divisor", "0"});
  c.push_back({"high_g_accelerometer_message_rate_divisor", "0"});
  c.push_back({"binary_mode_enabled", s.binary ? "true" : "false"});
  c.push_back({"apply"});  // now, not 2 s after the last write
  return c;
}

XImu3Host::XImu3Host(ByteSource* source, const XImu3Settings& settings, QObject* parent)
    : QObject(parent), m_source(source), m_commands(xImu3StartupCommands(settings)), m_timer(this) {
  m_timer.setSingleShot(true);
  connect(&m_timer, &QTimer::timeout, this, &XImu3Host::onTimeout);
}

void XImu3Host::reset() {
  m_timer.stop();
  m_started = false;
  m_next = 0;
  m_tries = 0;
}

void XImu3Host::afterFeed(io::StreamDecoder& decoder) {
  io::ximu3::Decoder* x = decoder.xImu3();
  if (x == nullptr) return;
  if (!m_started) {
    m_started = true;
    (void)x->takeResponses();  // what came before the host asked belongs to nobody
    sendCurrent();
    return;
  }
  for (const io::ximu3::Response& r : x->takeResponses()) {
    if (done() || r.key != io::ximu3::normaliseKey(m_commands[m_next].key)) continue;
    ++m_answered;
    if (!r.error.empty()) {
      const QString s = QStringLiteral("the x-IMU3 refused %1: %2")
                            .arg(QString::fromUtf8(m_commands[m_next].bytes().trimmed()),
                                 QString::fromStdString(r.error));
      m_problems << s;
      emit problem(s);
    }
    advance();
  }
}

void XImu3Host::sendCurrent() {
  if (done()) {
    m_timer.stop();
    emit finished();
    return;
  }
  m_source->write(m_commands[m_next].bytes());
  ++m_sent;
  m_timer.start(kAnswerTimeoutMs);
}

void XImu3Host::advance() {
  ++m_next;
  m_tries = 0;
  sendCurrent();
}

void XImu3Host::onTimeout() {
  if (done()) return;
  if (m_tries < kRetries) {
    ++m_tries;
    sendCurrent();
    return;
  }
  const QString s = QStringLiteral("the x-IMU3 did not answer %1 (sent %2 times)")
                        .arg(QString::fromUtf8(m_commands[m_next].bytes().trimmed()))
                        .arg(kRetries + 1);
  m_problems << s;
  emit problem(s);
  advance();
}

}  // namespace footnav::link
