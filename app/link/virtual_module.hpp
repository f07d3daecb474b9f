// The virtual foot module (issue 4): FNB1 (or text) bytes of a simulated walk,
// or an x-IMU3's stream (x-imu3-protocol.md: binary or ASCII messages, JSON
// answers to the host's commands, rates set by its divisors),
// (footnav::sim::simulate along a route) or of a recorded log, paced by a
// monotonic clock at real time or `speed` times faster, looping, with optional
// injected faults. Three faces: VirtualModule (the byte generator, no I/O),
// VirtualModuleSource (in-process ByteSource: the window's demo) and PtyServer
// (a pseudo-terminal for `footnav-cli virtual-device`).
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/host_commands.hpp"
#include "nav/io/log_io.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QTimer>

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace footnav::link {

/// Injected faults, "garbage=0.01,badcrc=0.01,drop=0.005,unplug=10:2" (docs/link.md).
struct VirtualFaults {
  double garbage = 0.0;  ///< probability per frame of 1..32 random bytes before it
  double badCrc = 0.0;   ///< probability per frame of a broken CRC (text: a broken line)
  double drop = 0.0;     ///< probability per frame that it is never sent (seq gap)
  /// Unplugged cable: at module time `first` s, gone for `second` s (samples meanwhile lost).
  std::vector<std::pair<double, double>> unplugs;

  /// Throws std::invalid_argument with a sentence naming the bad part.
  [[nodiscard]] static VirtualFaults parse(const std::string& spec);
  [[nodiscard]] bool any() const {
    return garbage > 0 || badCrc > 0 || drop > 0 || !unplugs.empty();
  }
};

struct VirtualModuleConfig {
  /// Binary or Text: FNB1's two forms; XImu3: an x-IMU3 (binary messages, or
  /// ASCII with xImu3Ascii; the host may switch with binary_mode_enabled).
  io::Encoding encoding = io::Encoding::Binary;
  bool xImu3Ascii = false;
  bool loop = false;  ///< start over at the end (seq and t keep counting)
  VirtualFaults faults;
  std::uint64_t seed = 1;                  ///< of the fault generator
  std::string sourceName = "route:paper";  ///< for the device info
};

struct VirtualModuleCounters {
  std::uint64_t samplesSent = 0;  ///< sample frames (or lines) sent, corrupted ones included
  std::uint64_t bytesSent = 0;
  std::uint64_t garbageBytes = 0;
  std::uint64_t badCrcFrames = 0;      ///< frames sent with a broken CRC (text: broken lines)
  std::uint64_t droppedFrames = 0;     ///< samples never sent (fault "drop")
  std::uint64_t unpluggedSamples = 0;  ///< samples lost while "unplugged"
  std::uint64_t unplugs = 0;
  std::uint64_t loops = 0;  ///< completed passes
  std::uint64_t infoFrames = 0;
  std::uint64_t hostCommands = 0;
  std::uint64_t magnetometerSent = 0;  ///< x-IMU3: magnetometer messages
  std::uint64_t answers = 0;           ///< x-IMU3: JSON answers sent
};

/// The x-IMU3's settings as the virtual one keeps them (section 5 names).
struct VirtualXImu3State {
  int inertialDivisor = -1;  ///< -1 until set: the walk's own rate (as if saved that way); 0 off
  int magnetometerDivisor = 1;
  bool binary = true;
  bool pending = false;     ///< written, not yet in force
  double lastWriteS = 0.0;  ///< module time of the last write (in force 2 s later)
  int pendingInertial = -1;
  int pendingMagnetometer = 1;
  bool pendingBinary = true;
};

/// The byte generator. Module time is seconds since the module started; sample
/// n (over all loops) is due at (t_n - t_0) + loop * (duration).
class VirtualModule {
 public:
  VirtualModule(io::WalkLog walk, VirtualModuleConfig cfg);

  /// A simulated walk along `route` (sim::namedRoute) at `rateHz`.
  [[nodiscard]] static io::WalkLog simulatedWalk(const std::string& route, double rateHz,
                                                 std::uint64_t seed, int laps = 1);

  /// What a new connection sees first: the device-info frame (text: `#` metadata lines).
  void connectionStarted(std::string& out);
  /// Appends the bytes of every sample due before module time `untilS`.
  void produce(double untilS, std::string& out);
  /// Host-to-module bytes: 0x22 answers with the device info, 0x21 stops, 0x20 starts
  /// (x-IMU3: JSON commands, answered as the device does).
  void handleHostBytes(std::span<const std::uint8_t> bytes, std::string& out);

  [[nodiscard]] bool finished() const;  ///< not looping and every sample produced
  [[nodiscard]] bool streaming() const { return m_streaming; }   ///< false after a 0x21 stop
  [[nodiscard]] double durationS() const { return m_duration; }  ///< one pass
  [[nodiscard]] double rateHz() const { return m_rateHz; }
  [[nodiscard]] double nextSampleTime() const;
  /// Inside an unplug window at module time t: the window's end.
  [[nodiscard]] std::optional<double> unplugEnd(double t) const;
  [[nodiscard]] const VirtualModuleCounters& counters() const { return m_counters; }
  /// The face that carries the bytes tells the module it was unplugged (for the counters).
  void countUnplug() { ++m_counters.unplugs; }
  [[nodiscard]] const Metadata& deviceInfo() const { return m_info; }
  [[nodiscard]] const VirtualXImu3State& xImu3State() const { return m_x; }
  /// x-IMU3: the serial number it answers with.
  static constexpr const char* kXImu3Serial = "0F00DF00";
  [[nodiscard]] const io::WalkLog& walk() const { return m_walk; }

 private:
  void emitSample(std::size_t index, double moduleT, std::string& out);
  [[nodiscard]] bool isXImu3() const { return m_cfg.encoding == io::Encoding::XImu3; }
  void xImu3Sample(std::size_t index, double moduleT, bool corrupt, std::string& bytes);
  void xImu3Magnetometer(double untilS, std::string& out);
  void xImu3Command(std::string_view json, double moduleT, std::string& out);
  void xImu3ApplyPending();
  [[nodiscard]] bool inUnplug(double t) const { return unplugEnd(t).has_value(); }

  io::WalkLog m_walk;
  VirtualModuleConfig m_cfg;
  Metadata m_info;
  double m_rateHz = 100.0;
  double m_duration = 0.0;
  std::uint64_t m_next = 0;  ///< global index of the next sample
  bool m_streaming = true;
  std::mt19937_64 m_rng;
  HostCommandParser m_commands;
  VirtualModuleCounters m_counters;
  // x-IMU3.
  VirtualXImu3State m_x;
  std::string m_hostLine;        ///< host bytes up to the next LF
  double m_lastProduced = 0.0;   ///< module time produce() reached
  double m_nextMagT = 0.0;       ///< module time of the next magnetometer message
  std::size_t m_lastIndex = 0;   ///< walk index of the last sample produced (for its field)
  Vec3 m_sumGyr = Vec3::Zero();  ///< divisor > 1: the mean of the samples since the last message
  Vec3 m_sumAcc = Vec3::Zero();
  int m_summed = 0;
};

/// In-process virtual module (the window's demo): bytes in ~5 ms batches from a
/// QTimer paced by the monotonic clock. Unplug faults emit connectionChanged.
class VirtualModuleSource : public ByteSource {
  Q_OBJECT
 public:
  VirtualModuleSource(io::WalkLog walk, VirtualModuleConfig cfg, double speed = 1.0,
                      QObject* parent = nullptr);
  /// The demo: route "paper" at 100 Hz, looping, real time.
  [[nodiscard]] static VirtualModuleSource* demo(QObject* parent = nullptr);

  bool open() override;
  void close() override;
  [[nodiscard]] bool isOpen() const override { return m_open; }
  [[nodiscard]] QString description() const override;
  void write(const QByteArray& bytes) override;

  void setSpeed(double speed);
  [[nodiscard]] double speed() const { return m_speed; }
  [[nodiscard]] const VirtualModule& module() const { return m_module; }

 private:
  void tick();
  void flushPending(qint64 now);

  VirtualModule m_module;
  double m_speed = 1.0;
  QTimer m_timer;
  bool m_open = false;
  bool m_unplugged = false;
  bool m_finishedSent = false;
  double m_moduleTime = 0.0;
  qint64 m_lastUs = 0;
  std::string m_pending;
};

/// A pseudo-terminal whose slave side looks like a serial port (raw, no echo).
/// The master reports POLLHUP while no receiver has the slave open.
class PtyServer {
 public:
  PtyServer() = default;
  ~PtyServer();
  PtyServer(const PtyServer&) = delete;
  PtyServer& operator=(const PtyServer&) = delete;

  /// posix_openpt/grantpt/unlockpt, raw termios on the slave. False + *error on failure.
  bool open(std::string* error);
  void close();
  [[nodiscard]] bool isOpen() const { return m_master >= 0; }
  [[nodiscard]] const std::string& slavePath() const { return m_slave; }
  [[nodiscard]] int masterFd() const { return m_master; }
  /// A receiver has the slave side open.
  [[nodiscard]] bool readerConnected() const;
  /// Writes what the pty takes now; removes it from `data`. False on a hard error.
  bool writeSome(std::string& data);
  /// Appends the host's bytes available now.
  void readAvailable(std::string& out);
  /// Waits up to `timeoutMs` for host bytes or a state change.
  void wait(int timeoutMs) const;

 private:
  int m_master = -1;
  std::string m_slave;
};

/// Makes `link` a symlink to `target`, replacing an old symlink (never a regular file).
bool replaceSymlink(const std::string& link, const std::string& target, std::string* error);

}  // namespace footnav::link
