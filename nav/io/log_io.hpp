// Walk logs, truth, checkpoints and exported tracks (spec: log-format.md, cli.md).
// Readers never crash on bad input: they throw InputError naming the file and
// line, or (with skipBadRows) skip the row and count it. Nothing is silent.
#pragma once

#include "nav/types.hpp"

#include <cstddef>
#include <iosfwd>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::io {

/// Bad input: `what()` is a complete sentence "FILE:LINE: message".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, const std::string& message);
  [[nodiscard]] const std::string& file() const { return m_file; }
  [[nodiscard]] std::size_t line() const { return m_line; }
  [[nodiscard]] const std::string& message() const { return m_message; }

 private:
  std::string m_file;
  std::size_t m_line;
  std::string m_message;
};

enum class LogFormat {
  Auto,       ///< decide by the header
  FootnavV1,  ///< `# footnav log v1`
  XioNgimu,   ///< x-io NGIMU CSV (`Time (s)`, deg/s, g)
  Ucr,        ///< UCR imuMeasLeft/Right.csv (`time_index` at 60 Hz)
  Gaitmap,    ///< gaitmap two-row header (`sensor`/`axis`, both feet; m/s^2, deg/s)
  OpenShoe,   ///< OpenShoe MicroStrain `data_inert.txt` (g, rad/s, Gauss, host time stamps)
  Raw6,       ///< no header, no time: `ax,ay,az,gx,gy,gz` in m/s^2 and rad/s at a given rate
  XImu3,      ///< an x-IMU3 byte stream as received or logged (nav/io/ximu3.hpp), by content
  Fnb1,       ///< an FNB1 byte stream as a serial terminal captures it (nav/io/stream_file.hpp)
  Text,       ///< a text-protocol capture (serial-protocol.md 2), by content
  OpenShoeStream,  ///< an OpenShoe / oblu byte stream (nav/io/openshoe.hpp)
};

enum class Foot { Left, Right };

[[nodiscard]] std::string toString(LogFormat f);
/// Parses "auto", "footnav", "xio", "ucr", "gaitmap", "openshoe", "raw6",
/// "x-imu3"; throws std::invalid_argument otherwise.
[[nodiscard]] LogFormat logFormatFromString(std::string_view s);

/// What a reader met on the way, for the user and for the `log` JSON block.
struct LogStats {
  std::size_t rows = 0;               ///< data rows read (before any skip)
  std::size_t skippedRows = 0;        ///< rows skipped: non-increasing t, duplicates, bad rows
  std::size_t duplicateRows = 0;      ///< of which exact repeats of the previous row
  std::size_t nonIncreasingRows = 0;  ///< of which rows whose t did not increase
  std::size_t badRows = 0;            ///< of which unparsable rows (only with skipBadRows)
  std::size_t missingRows = 0;        ///< of which rows whose inertial cells are all nan (dropouts)
  std::size_t gaps = 0;               ///< gaps in t larger than 1.5 sample periods
  std::size_t lostSamples = 0;        ///< samples missing in those gaps (estimated from the rate)
  /// `# gap:` lines (outages the recorder wrote, docs/link.md); the gap they
  /// precede counts their lost_samples when seq does not show more.
  std::size_t recordedGaps = 0;
  std::size_t clippedSamples = 0;  ///< accelerometer at the sensor's range (x-IMU3 streams)
  /// Forward jumps of t (> 0.1 s and 10 periods) across which seq runs on with
  /// no `# gap:` record: the clock jumped, not the data. t after each is moved
  /// back so the step is one period (log-format.md notes, docs/decisions.md).
  std::size_t clockJumps = 0;
  /// Byte streams read as files: records the receiver could not use (frames
  /// with a bad CRC, text lines that did not parse, samples with impossible
  /// values). The link's damage, counted and never fatal; not rows of a log.
  std::size_t streamDamaged = 0;
  std::vector<std::string> warnings;  ///< first few messages "FILE:LINE: ...", capped
};

struct WalkLog {
  std::vector<ImuSample> samples;
  Metadata meta;        ///< `# key: value` lines in order (foreign layouts: synthesized)
  double rateHz = 0.0;  ///< from `rate_hz` metadata, else the median sample interval
  LogFormat format = LogFormat::FootnavV1;
  bool hasMag = false;  ///< true when any sample has a magnetometer reading
  LogStats stats;
};

struct ReadOptions {
  LogFormat format = LogFormat::Auto;
  bool skipBadRows = false;  ///< skip (and count) unparsable rows instead of failing
  Foot foot = Foot::Left;    ///< which sensor of a two-foot layout (gaitmap)
  /// Hz; the sample rate of a layout without time stamps (raw6). 0: such a
  /// file is refused with a sentence that asks for it.
  double rateHz = 0.0;
};

/// 1 / the median sample interval (0 with fewer than two samples or no
/// interval): the one rate guess of every reader, the window and the CLI.
[[nodiscard]] double medianRateHz(std::span<const ImuSample> samples);

/// Reads a walk log from a file (any supported layout, and the byte streams
/// of nav/io/stream_file.hpp, told apart by content). Throws InputError.
[[nodiscard]] WalkLog readLog(const std::string& path, const ReadOptions& opts = {});
/// Same, from text already in memory; `name` is used in messages.
[[nodiscard]] WalkLog parseLog(std::string_view text, const std::string& name,
                               const ReadOptions& opts = {});

/// What the footnav log reader does to t after reading (LogStats::clockJumps),
/// for a WalkLog made elsewhere (a simulation, a test): a forward jump of t
/// across which seq runs on is read as one period. No recorded outages.
void foldClockJumps(WalkLog& log);

/// Writes footnav CSV v1 (9 significant digits; magnetometer columns when hasMag).
void writeLog(std::ostream& os, const WalkLog& log);
void writeLogFile(const std::string& path, const WalkLog& log);

/// Reads a truth file: footnav truth (`t,x,y,z[,yaw]`), UCR positionGt.csv
/// (`time_index,pos_left_x,...`; `foot` picks the columns, t = index / 60) or
/// gaitmap motion capture (`mocap_sample.csv`: the heel marker L_FCC/R_FCC
/// of `foot`, mm at 100 Hz, t = index / 100).
[[nodiscard]] std::vector<TruthPoint> readTruth(const std::string& path, Foot foot = Foot::Left);
[[nodiscard]] std::vector<TruthPoint> parseTruth(std::string_view text, const std::string& name,
                                                 Foot foot = Foot::Left);
void writeTruth(std::ostream& os, const std::vector<TruthPoint>& truth);
void writeTruthFile(const std::string& path, const std::vector<TruthPoint>& truth);

[[nodiscard]] std::vector<Checkpoint> readCheckpoints(const std::string& path);
[[nodiscard]] std::vector<Checkpoint> parseCheckpoints(std::string_view text,
                                                       const std::string& name);
void writeCheckpoints(std::ostream& os, const std::vector<Checkpoint>& cps);

/// One row of an exported track (log-format.md section 4).
struct TrackRow {
  double t = 0.0;
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 rpyDeg = Vec3::Zero();  ///< roll, pitch, yaw in degrees (z-y-x)
  bool zupt = false;
};

/// Writes `# key: value` comment lines, then the track CSV. Fast (to_chars):
/// one hour at 100 Hz is about 30 MB and must write well under a second.
void writeTrack(std::ostream& os, const std::vector<TrackRow>& rows, const Metadata& comments);
void writeTrackFile(const std::string& path, const std::vector<TrackRow>& rows,
                    const Metadata& comments);
/// Reads a track file back (for tests and for the window's "open track").
[[nodiscard]] std::vector<TrackRow> readTrack(const std::string& path);
/// Same, from text already in memory; `path` names it in messages.
[[nodiscard]] std::vector<TrackRow> parseTrack(std::string_view text, const std::string& path);

}  // namespace footnav::io
