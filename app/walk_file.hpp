// Opening a walk from a file (issue 13): one loader for the window's worker
// and for `footnav-cli process`. Every byte stream the link speaks opens as a
// file (FNRAW1 captures, FNB1 and OpenShoe byte streams, text-protocol and
// x-IMU3 captures) beside every log layout (footnav CSV v1, x-io, UCR,
// gaitmap, OpenShoe data_inert, raw6), told apart by content, never by the
// file's name. References come from the request, or (the window's Open)
// from the files beside the log.
#pragma once

#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace footnav::app {

struct WalkFileRequest {
  std::string path;
  io::ReadOptions read;         ///< format (auto), skipBadRows, foot, rate of raw6
  std::string truthPath;        ///< empty: none, or found beside (findReferences)
  std::string checkpointsPath;  ///< empty: none, or found beside (findReferences)
  /// Look beside the log for its truth and checkpoints (the window's Open):
  /// STEM_truth.csv, STEM.truth.csv, truth.csv; UCR imuMeas*.csv -> positionGt.csv
  /// (its foot from the name); STEM_checkpoints.csv, checkpoints.csv.
  bool findReferences = false;
  std::optional<io::Foot> truthFoot;  ///< default: read.foot (UCR found beside: by name)
};

struct WalkFile {
  io::WalkLog log;
  std::string kind;  ///< what the file was: "footnav CSV v1", "FNB1 byte stream", ...
  std::vector<TruthPoint> truth;
  std::vector<Checkpoint> checkpoints;
  std::string truthPath;        ///< the file the truth came from (empty: none)
  std::string checkpointsPath;  ///< the file the checkpoints came from (empty: none)
  /// Sentences for the user: a cut-off capture, a reference that was not used.
  std::vector<std::string> notices;
};

/// Reads the log (throws io::InputError or std::runtime_error with one
/// sentence naming the file and the reason), then its references: a
/// reference that fails is a notice, never a lost walk.
[[nodiscard]] WalkFile loadWalkFile(const WalkFileRequest& request);

/// The log alone, by content (an FNRAW1 capture decoded as the link would).
[[nodiscard]] io::WalkLog readWalkLog(const std::string& path, const io::ReadOptions& read,
                                      std::string* kind = nullptr,
                                      std::vector<std::string>* notices = nullptr);

/// One sentence on what a reader skipped, the causes adding up to the total
/// ("205 rows skipped: 205 exact duplicates"); empty when nothing was.
[[nodiscard]] std::string skippedRowsSentence(const io::LogStats& stats);

}  // namespace footnav::app
