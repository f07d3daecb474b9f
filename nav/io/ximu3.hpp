// x-io Technologies x-IMU3 serial stream (spec: shared/spec/x-imu3-protocol.md;
// docs/link.md "x-IMU3"). One LF-delimited byte stream carries ASCII data
// messages ("I,<t_us>,gx,gy,gz,ax,ay,az"), binary data messages (ID byte
// 0x80 + letter, u64 LE timestamp, float32 LE arguments, SLIP-like byte
// stuffing with END 0x0A, ESC 0xDB, ESC_END 0xDC, ESC_ESC 0xDD) and JSON
// command responses, mixed frame by frame.
//
// Two layers, both pure functions of the byte positions (any chunking gives
// the same result):
//  - Receiver: bytes -> Messages (device units, float32 exactly as sent) and
//    the section 6 counters. Every damaged or unknown frame is counted, never
//    fatal; a damaged frame loses only itself.
//  - Decoder: Receiver + the merge into footnav ImuSamples: inertial messages
//    (deg/s, g) become samples (rad/s, m/s^2, body frame x toes, y left, z up:
//    the x-IMU3's own axes, which read +1 g on z when flat and still); the
//    20 Hz magnetometer (a.u.) is held onto the inertial clock in uT; the u64
//    microsecond timestamps become t in seconds from the first sample; gaps,
//    clock discontinuities and accelerometer clipping are counted; command
//    responses (ping, serial number, firmware, settings) become device info.
#pragma once

#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::io::ximu3 {

inline constexpr std::uint8_t kEnd = 0x0A;
inline constexpr std::uint8_t kEsc = 0xDB;
inline constexpr std::uint8_t kEscEnd = 0xDC;
inline constexpr std::uint8_t kEscEsc = 0xDD;
/// Longest frame (LF not counted) the receiver buffers (the API's size).
inline constexpr std::size_t kFrameBuffer = 4096;

/// Section 6 counters (expected_hostile.json names) and the Decoder's own.
struct Counters {
  std::uint64_t bytes = 0;  ///< bytes fed
  // Per frame (their sum is `frames`):
  std::uint64_t frames = 0;
  std::uint64_t inertial = 0;
  std::uint64_t magnetometer = 0;
  std::uint64_t otherKnown = 0;  ///< T, B, Q, A, R, L, E, H, U, W, N, F, S, Y, C, O and '^' mux
  std::uint64_t commands = 0;    ///< JSON objects with exactly one key
  std::uint64_t badJson = 0;
  std::uint64_t unknownId = 0;
  std::uint64_t badLength = 0;
  std::uint64_t badEscape = 0;
  std::uint64_t asciiParseError = 0;
  std::uint64_t overrun = 0;
  std::uint64_t unterminatedTailBytes = 0;  ///< at finish(): bytes after the last LF
  std::uint64_t badFrameBytes = 0;          ///< bytes (LF included) of the damaged frames
  // Census of the good data messages:
  std::uint64_t asciiMessages = 0;
  std::uint64_t binaryMessages = 0;
  std::uint64_t crlfFrames = 0;  ///< text frames that ended in CR LF (firmware before v1.4)
  // Decoder (sample assembly):
  std::uint64_t samples = 0;              ///< ImuSamples delivered
  std::uint64_t rejectedSamples = 0;      ///< inertial messages with NaN/inf or absurd values
  std::uint64_t duplicateSamples = 0;     ///< inertial messages repeating the last timestamp
  std::uint64_t timeDiscontinuities = 0;  ///< backward or > 5 s forward steps (t re-anchored)
  std::uint64_t lostSamples = 0;          ///< inertial messages missing in timestamp gaps
  std::uint64_t lostMagnetometer = 0;     ///< magnetometer messages missing in timestamp gaps
  std::uint64_t clippedSamples = 0;  ///< inertial samples with an accelerometer axis at the range
  double peakAccG = 0.0;             ///< largest |accelerometer axis| seen, g

  /// Frames lost to damage: bad_json + unknown_id + bad_length + bad_escape +
  /// ascii_parse_error + overrun.
  [[nodiscard]] std::uint64_t damagedFrames() const {
    return badJson + unknownId + badLength + badEscape + asciiParseError + overrun;
  }
};

/// One good frame: a data message (device units) or a command response.
struct Message {
  char type = 0;             ///< 'I', 'M', 'T', ... ; '{' for a JSON command response; '^' mux
  bool binary = false;       ///< binary form (else ASCII; JSON and mux frames are text)
  std::uint64_t tUs = 0;     ///< device timestamp, us (data messages)
  std::array<float, 9> v{};  ///< numeric arguments as sent (float32)
  std::uint8_t count = 0;    ///< how many of v are used
  std::string text;          ///< N, F, S, C (and text U): the text; '{': the JSON object
};

/// A data message letter of section 4 (API v1.8.1 and main).
[[nodiscard]] bool isKnownType(char type);

/// Frames, unstuffs and classifies; counts per section 6.
class Receiver {
 public:
  /// Appends every complete good message in `bytes` to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<Message>& out);
  /// End of stream (a file, not a read): counts the bytes after the last LF.
  void finish();
  [[nodiscard]] const Counters& counters() const { return m_c; }
  /// Stream offset of the first byte not yet part of a classified frame.
  [[nodiscard]] std::uint64_t frontier() const {
    return m_discarding ? m_c.bytes : m_c.bytes - m_buf.size();
  }
  /// Stream offset (end of its LF) of the second of two consecutive good data
  /// messages, or of the eighth good one; max() until then (protocol detection).
  [[nodiscard]] std::uint64_t decidedAt() const { return m_decidedAt; }

 private:
  void frame(std::vector<Message>& out);
  void classify(std::vector<Message>& out);
  bool ascii(Message& m);
  bool binary(Message& m);

  void bad(std::uint64_t& counter);

  Counters m_c;
  std::vector<std::uint8_t> m_buf;
  std::vector<std::uint8_t> m_body;
  bool m_discarding = false;
  std::uint64_t m_discarded = 0;  ///< bytes of the overrun stretch so far
  int m_run = 0;                  ///< consecutive good data messages
  std::uint64_t m_good = 0;
  std::uint64_t m_decidedAt = ~std::uint64_t{0};
};

/// Byte stuffing of section 3 (for encoders and tests). unstuff returns false on a bad escape.
[[nodiscard]] std::vector<std::uint8_t> stuff(std::span<const std::uint8_t> body);
[[nodiscard]] bool unstuff(std::span<const std::uint8_t> wire, std::vector<std::uint8_t>& body);

/// Device-to-footnav conversions.
struct DecoderOptions {
  /// Accelerometer range, g: 24 on current units, 16 on units made before
  /// 2020 (spec section 7). An axis at or beyond clipFraction of it is clipped.
  double accelRangeG = 24.0;
  double clipFraction = 0.97;
  /// Magnetometer scale: the messages carry a.u. (1 a.u. = the field magnitude
  /// at calibration, about 50 uT); footnav samples carry uT.
  double uTPerAu = 50.0;
  /// footnav body axes from the device's: footnav = bodyFromDevice * device.
  /// Identity when the module is worn with its X toward the toes and Z up
  /// (or the device's axes_alignment setting makes it so).
  Mat3 bodyFromDevice = Mat3::Identity();
  /// A magnetometer reading is held onto later inertial samples for at most
  /// this long (device time); after that the samples carry none (NaN).
  double magHoldS = 0.25;
  /// At the start, inertial samples wait this long (device time) for the
  /// first magnetometer reading, which they then take; none comes: they go without.
  double magWaitS = 0.25;
};

/// A command response, key normalised (lower case, alphanumerics only:
/// "serialnumber"), value as JSON text ("\"0123ABCD\"", "1", "{...}").
struct Response {
  std::string key;
  std::string value;
  std::string error;  ///< `{"key":{"error":"..."}}`: the error text, else empty
};

class Decoder {
 public:
  explicit Decoder(DecoderOptions opts = {});

  /// Appends the samples complete so far to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& out);
  /// End of a file: the tail is counted and held samples are delivered.
  void finish(std::vector<ImuSample>& out);

  [[nodiscard]] const Counters& counters() const { return m_c; }
  [[nodiscard]] const Receiver& receiver() const { return m_rx; }
  [[nodiscard]] const DecoderOptions& options() const { return m_opts; }
  /// protocol, form, and what the responses said: device_name, serial_number,
  /// firmware_version, hardware_version, interface, inertial_rate_hz, ...
  [[nodiscard]] const Metadata& deviceInfo() const { return m_info; }
  /// The responses received since the last call (for the host's handshake).
  [[nodiscard]] std::vector<Response> takeResponses();
  /// Nominal inertial rate of the stream now: 400 Hz / divisor, the divisor
  /// read off the median timestamp step of the last inertial messages; 0 until
  /// eight steps were seen.
  [[nodiscard]] double rateHz() const { return m_rateHz; }
  /// The last temperature (deg C) and battery (%, V, status) messages, if any.
  [[nodiscard]] std::optional<float> temperatureC() const { return m_temperature; }
  [[nodiscard]] std::optional<std::array<float, 3>> battery() const { return m_battery; }
  /// Notification and error messages (N, F), the last 16, oldest first.
  [[nodiscard]] const std::deque<std::string>& notifications() const { return m_notes; }

 private:
  void handle(const Message& m, std::vector<ImuSample>& out);
  void inertial(const Message& m, std::vector<ImuSample>& out);
  void magnetometer(const Message& m, std::vector<ImuSample>& out);
  void response(const Message& m);
  void release(std::vector<ImuSample>& out);
  void noteStep(std::uint64_t dtUs);
  void syncCounters();

  DecoderOptions m_opts;
  Receiver m_rx;
  Counters m_c;
  Metadata m_info;
  std::vector<Message> m_msgs;
  std::vector<Response> m_responses;
  // Inertial clock.
  bool m_haveI = false;
  std::uint64_t m_lastIUs = 0;   ///< device time of the last inertial message kept
  double m_lastT = 0.0;          ///< its footnav t
  std::uint64_t m_anchorUs = 0;  ///< t = m_anchorT + (t_us - m_anchorUs) * 1e-6
  double m_anchorT = 0.0;
  std::array<std::uint64_t, 15> m_steps{};
  std::size_t m_nSteps = 0;
  double m_periodUs = 0.0;  ///< median step, us (0 until known)
  double m_rateHz = 0.0;
  // Magnetometer.
  bool m_haveM = false;
  bool m_magStarted = false;  ///< the start-up wait is over
  std::uint64_t m_lastMUs = 0;
  Vec3 m_mag = Vec3::Constant(kNaN);  ///< uT, body axes
  std::array<std::uint64_t, 15> m_magSteps{};
  std::size_t m_nMagSteps = 0;
  std::vector<std::pair<std::uint64_t, ImuSample>> m_waiting;  ///< start-up: (t_us, sample)
  std::optional<float> m_temperature;
  std::optional<std::array<float, 3>> m_battery;
  std::deque<std::string> m_notes;
};

/// Whether `bytes` (the start of a file) look like an x-IMU3 stream: of the
/// first complete frames, at least two are good data messages and they
/// outnumber the damaged ones.
[[nodiscard]] bool looksLikeStream(std::span<const std::uint8_t> bytes);

/// A whole recorded stream (what the port gave, or the device's microSD log)
/// as a walk log: meta = device info plus format/source, stats = the decoder's
/// counters (damaged frames as skipped rows, with a warning naming them).
/// Throws InputError when it holds no inertial message.
[[nodiscard]] WalkLog readStream(std::span<const std::uint8_t> bytes, const std::string& name,
                                 const DecoderOptions& opts = {});

// ------------------------------------------- encoders (virtual module, tests)

/// Normalises a command key as the device does: lower case, alphanumerics only.
[[nodiscard]] std::string normaliseKey(std::string_view key);
/// `<letter>,<t>,<a1>,...` with four decimals, LF-terminated.
[[nodiscard]] std::string encodeAscii(char type, std::uint64_t tUs, std::span<const float> args);
/// ID byte, u64 LE timestamp, float32 LE arguments, stuffed, LF.
[[nodiscard]] std::vector<std::uint8_t> encodeBinary(char type, std::uint64_t tUs,
                                                     std::span<const float> args);
/// N/F/S messages: ASCII `<letter>,<t>,<text>` or binary ID, timestamp, text.
[[nodiscard]] std::vector<std::uint8_t> encodeText(char type, std::uint64_t tUs,
                                                   std::string_view text, bool binary);

}  // namespace footnav::io::ximu3
