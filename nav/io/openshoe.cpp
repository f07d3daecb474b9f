// OpenShoe / oblu / Osmium packages and commands; the format is described at
// the top of openshoe.hpp with the firmware files it comes from.
#include "nav/io/openshoe.hpp"

#include <bit>
#include <cmath>
#include <utility>

namespace footnav::io::openshoe {

namespace {

constexpr std::size_t kPackageOverhead = 6;  // header, number (2), size, checksum (2)
constexpr std::size_t kAckSize = 4;
constexpr std::size_t kMaxPendingAcks = 4096;
constexpr double kMaxAcc = 2000.0;  // m/s^2, the same plausibility rule as FNB1
constexpr double kMaxGyr = 100.0;   // rad/s

[[nodiscard]] std::uint16_t readBe16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}
[[nodiscard]] std::uint32_t readBe32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}
[[nodiscard]] double readBeF32(const std::uint8_t* p) {
  return static_cast<double>(std::bit_cast<float>(readBe32(p)));
}
void putBe16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
void putBe32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putBeF32(std::vector<std::uint8_t>& out, double v) {
  putBe32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

}  // namespace

std::uint16_t checksum16(std::span<const std::uint8_t> bytes) {
  std::uint16_t sum = 0;
  for (std::uint8_t b : bytes) sum = static_cast<std::uint16_t>(sum + b);
  return sum;
}

Eigen::Matrix4d StepDisplacement::covarianceMatrix() const {
  Eigen::Matrix4d m;
  std::size_t k = 0;
  for (int r = 0; r < 4; ++r) {
    for (int c = r; c < 4; ++c) {
      m(r, c) = covariance[k];
      m(c, r) = covariance[k];
      ++k;
    }
  }
  return m;
}

// ----------------------------------------------------------------- Decoder

Decoder::Decoder(DecoderOptions opts) : m_opts(std::move(opts)) {}

void Decoder::feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& samples,
                   std::vector<StepDisplacement>& steps) {
  m_counters.bytes += bytes.size();
  m_buf.insert(m_buf.end(), bytes.begin(), bytes.end());
  m_samples = &samples;
  m_steps = &steps;
  while (parseOne()) {
  }
  m_buf.erase(m_buf.begin(), m_buf.begin() + static_cast<std::ptrdiff_t>(m_pos));
  m_pos = 0;
  m_samples = nullptr;
  m_steps = nullptr;
}

void Decoder::finish() {
  skip(m_buf.size() - m_pos);
  m_buf.clear();
  m_pos = 0;
}

std::vector<std::uint16_t> Decoder::takePendingAcks() {
  std::vector<std::uint16_t> out;
  out.swap(m_pendingAcks);
  return out;
}

void Decoder::skip(std::size_t n) {
  m_counters.bytesSkipped += n;
  m_pos += n;
}

/// Parses one package, acknowledgement or stray byte; false when more bytes are needed.
bool Decoder::parseOne() {
  const std::size_t avail = m_buf.size() - m_pos;
  if (avail == 0) return false;
  const std::uint8_t* p = m_buf.data() + m_pos;
  if (p[0] == kPackageHeader) {
    if (avail < 4) return false;
    const std::size_t n = p[3];
    if (avail < kPackageOverhead + n) return false;
    if (checksum16({p, 4 + n}) != readBe16(p + 4 + n)) {
      ++m_counters.checksumErrors;  // a false header: resynchronise one byte on
      skip(1);
      return true;
    }
    ++m_counters.packages;
    package(p, n);
    m_pos += kPackageOverhead + n;
    return true;
  }
  if (p[0] == kAckHeader) {
    if (avail < kAckSize) return false;
    if (static_cast<std::uint16_t>(kAckHeader + p[1]) == readBe16(p + 2)) {
      ++m_counters.acks;
      m_ackedCommands.push_back(p[1]);
      m_pos += kAckSize;
      return true;
    }
  }
  skip(1);
  return true;
}

/// Package numbers increase by one per package (external_interface.c);
/// a repeat is a retransmission of an unacknowledged package.
bool Decoder::acceptNumber(std::uint16_t number) {
  if (!m_haveNumber) {
    m_haveNumber = true;
    m_lastNumber = number;
    m_number64 = number;
    return true;
  }
  const auto d = static_cast<std::uint16_t>(number - m_lastNumber);
  if (d == 0) {
    ++m_counters.duplicatePackages;
    return false;
  }
  if (d < 0x8000) {
    m_counters.lostPackages += d - 1u;
    m_number64 += d;
  } else {
    m_number64 += 1;  // numbering restarted (module reset): continue the count
  }
  m_lastNumber = number;
  return true;
}

void Decoder::package(const std::uint8_t* p, std::size_t n) {
  const std::uint16_t number = readBe16(p + 1);
  if (m_pendingAcks.size() >= kMaxPendingAcks) m_pendingAcks.erase(m_pendingAcks.begin());
  m_pendingAcks.push_back(number);  // every good package is ACKed, repeats too
  if (!acceptNumber(number)) return;
  PayloadLayout layout = m_opts.layout;
  if (layout == PayloadLayout::Auto) {
    layout = n == kRawImuPayload     ? PayloadLayout::RawImu
             : n == kStepwisePayload ? PayloadLayout::StepwiseDr
                                     : PayloadLayout::Auto;
  }
  if (layout == PayloadLayout::RawImu && n == kRawImuPayload) {
    rawImu(number, p + 4);
  } else if (layout == PayloadLayout::StepwiseDr && n == kStepwisePayload) {
    stepwise(number, p + 4);
  } else {
    ++m_counters.unknownPayloads;
  }
}

void Decoder::rawImu(std::uint16_t /*number*/, const std::uint8_t* p) {
  const std::uint32_t ts = readBe32(p);
  if (m_haveTs) {
    const std::uint32_t d = ts - m_lastTs;
    if (d == 0 || d >= 0x80000000u) {  // the clock did not advance
      ++m_counters.rejectedSamples;
      return;
    }
    m_ts64 += d;
  } else {
    m_haveTs = true;
    m_ts64 = ts;
  }
  m_lastTs = ts;
  ImuSample s;
  s.acc =
      Vec3(readBeF32(p + 4), readBeF32(p + 8), readBeF32(p + 12)).cwiseProduct(m_opts.axisSigns);
  s.gyr =
      Vec3(readBeF32(p + 16), readBeF32(p + 20), readBeF32(p + 24)).cwiseProduct(m_opts.axisSigns);
  if (!s.acc.allFinite() || !s.gyr.allFinite() || s.acc.cwiseAbs().maxCoeff() > kMaxAcc ||
      s.gyr.cwiseAbs().maxCoeff() > kMaxGyr) {
    ++m_counters.rejectedSamples;
    return;
  }
  if (!m_haveOrigin) {
    m_haveOrigin = true;
    m_origin = m_ts64;
  }
  s.t = static_cast<double>(m_ts64 - m_origin) / m_opts.timestampHz;
  s.seq = m_number64;
  s.hasSeq = true;
  ++m_counters.samples;
  m_samples->push_back(s);
}

void Decoder::stepwise(std::uint16_t number, const std::uint8_t* p) {
  StepDisplacement step;
  step.packageNumber = number;
  step.dx = readBeF32(p);
  step.dy = readBeF32(p + 4);
  step.dz = readBeF32(p + 8);
  step.dtheta = readBeF32(p + 12);
  bool finite = std::isfinite(step.dx) && std::isfinite(step.dy) && std::isfinite(step.dz) &&
                std::isfinite(step.dtheta);
  for (std::size_t i = 0; i < step.covariance.size(); ++i) {
    step.covariance[i] = readBeF32(p + 16 + 4 * i);
    finite = finite && std::isfinite(step.covariance[i]);
  }
  step.stepCounter = readBe16(p + 56);
  if (!finite) {
    ++m_counters.rejectedSteps;
    return;
  }
  ++m_counters.steps;
  m_steps->push_back(step);
}

// ---------------------------------------------------------------- builders

std::vector<std::uint8_t> buildCommand(std::uint8_t header, std::span<const std::uint8_t> args) {
  std::vector<std::uint8_t> out;
  out.reserve(args.size() + 3);
  out.push_back(header);
  out.insert(out.end(), args.begin(), args.end());
  putBe16(out, checksum16(out));
  return out;
}

std::vector<std::uint8_t> startRawImuCommand(std::uint8_t log2Divider, bool lossless) {
  const auto mode =
      static_cast<std::uint8_t>((log2Divider & 0x0F) | (lossless ? kModeLossless : 0));
  const std::uint8_t args[1] = {mode};
  return buildCommand(kCmdNormalImu, args);
}

std::vector<std::uint8_t> startStepwiseDrCommand() {
  return buildCommand(kCmdStepwiseDeadReckoning);
}

std::vector<std::uint8_t> stopOutputCommand() { return buildCommand(kCmdOutputAllOff); }

std::vector<std::uint8_t> stopStepwiseDrCommand() {
  std::vector<std::uint8_t> out = buildCommand(kCmdAllProcessingOff);
  const auto off = stopOutputCommand();
  out.insert(out.end(), off.begin(), off.end());
  return out;
}

std::vector<std::uint8_t> ackCommand(std::uint16_t packageNumber) {
  const std::uint8_t args[2] = {static_cast<std::uint8_t>(packageNumber >> 8),
                                static_cast<std::uint8_t>(packageNumber & 0xFF)};
  return buildCommand(kCmdAck, args);
}

std::vector<std::uint8_t> buildPackage(std::uint16_t number,
                                       std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out;
  out.reserve(kPackageOverhead + payload.size());
  out.push_back(kPackageHeader);
  putBe16(out, number);
  out.push_back(static_cast<std::uint8_t>(payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  putBe16(out, checksum16(out));
  return out;
}

std::vector<std::uint8_t> buildModuleAck(std::uint8_t commandHeader) {
  std::vector<std::uint8_t> out = {kAckHeader, commandHeader};
  putBe16(out, checksum16(out));
  return out;
}

std::vector<std::uint8_t> rawImuPayload(std::uint32_t ts, const ImuSample& s) {
  std::vector<std::uint8_t> out;
  out.reserve(kRawImuPayload);
  putBe32(out, ts);
  for (int i = 0; i < 3; ++i) putBeF32(out, s.acc[i]);
  for (int i = 0; i < 3; ++i) putBeF32(out, s.gyr[i]);
  return out;
}

std::vector<std::uint8_t> stepwisePayload(const StepDisplacement& step) {
  std::vector<std::uint8_t> out;
  out.reserve(kStepwisePayload);
  for (double v : {step.dx, step.dy, step.dz, step.dtheta}) putBeF32(out, v);
  for (double v : step.covariance) putBeF32(out, v);
  putBe16(out, step.stepCounter);
  return out;
}

}  // namespace footnav::io::openshoe
