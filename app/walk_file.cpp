#include "app/walk_file.hpp"

#include "app/link/raw_capture.hpp"

#include <QByteArray>
#include <QFile>
#include <QFileInfo>

#include <exception>
#include <future>
#include <stdexcept>
#include <string_view>

namespace footnav::app {
namespace {

std::string formatName(io::LogFormat f) {
  switch (f) {
    case io::LogFormat::FootnavV1:
      return "footnav CSV v1 log";
    case io::LogFormat::XioNgimu:
      return "x-io NGIMU log";
    case io::LogFormat::Ucr:
      return "UCR log";
    case io::LogFormat::Gaitmap:
      return "gaitmap log";
    case io::LogFormat::OpenShoe:
      return "OpenShoe data_inert log";
    case io::LogFormat::Raw6:
      return "raw6 log";
    case io::LogFormat::XImu3:
      return "x-IMU3 byte stream";
    case io::LogFormat::Fnb1:
      return "FNB1 byte stream";
    case io::LogFormat::Text:
      return "text-protocol capture";
    case io::LogFormat::OpenShoeStream:
      return "OpenShoe byte stream";
    case io::LogFormat::Auto:
      break;
  }
  return "log";
}

bool startsWithRawMagic(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) return false;
  return f.read(8) == QByteArray(link::kRawMagic, 8);
}

std::string firstExisting(const std::vector<QString>& candidates, const QString& self) {
  for (const QString& c : candidates) {
    if (QFileInfo::exists(c) && QFileInfo(c).absoluteFilePath() != self) return c.toStdString();
  }
  return {};
}

}  // namespace

io::WalkLog readWalkLog(const std::string& path, const io::ReadOptions& read, std::string* kind,
                        std::vector<std::string>* notices) {
  if (!startsWithRawMagic(path)) {
    io::WalkLog log = io::readLog(path, read);
    if (kind) *kind = formatName(log.format);
    return log;
  }
  // FNRAW1 (docs/link.md): the bytes as received, decoded as the link did.
  const link::RawCapture cap = link::readRawCapture(QString::fromStdString(path));
  if (!cap.error.isEmpty()) throw std::runtime_error(cap.error.toStdString());
  const QByteArray bytes = cap.bytes();
  io::ReadOptions opts = read;
  opts.skipBadRows = true;  // a capture's broken lines are the link's, counted as it counts them
  io::WalkLog log = io::parseLog(
      std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path, opts);
  if (kind) *kind = "FNRAW1 capture of a " + formatName(log.format);
  if (cap.truncated && notices) {
    notices->push_back(path +
                       " ends in a cut-off record; every complete record before it was read.");
  }
  return log;
}

std::string skippedRowsSentence(const io::LogStats& st) {
  std::string damaged;
  if (st.streamDamaged > 0) {
    damaged = std::to_string(st.streamDamaged) +
              " damaged stream records skipped (bad check sums, unparsable lines, impossible "
              "values)";
  }
  if (st.skippedRows == 0) return damaged;
  std::vector<std::string> causes;
  const auto add = [&](std::size_t n, const char* what) {
    if (n > 0) causes.push_back(std::to_string(n) + " " + what);
  };
  add(st.duplicateRows, "exact duplicates of the row before");
  add(st.nonIncreasingRows, "with a time that did not increase");
  add(st.badRows, "unparsable");
  add(st.missingRows, "with nan inertial cells (a gap)");
  const std::size_t named = st.duplicateRows + st.nonIncreasingRows + st.badRows + st.missingRows;
  if (named < st.skippedRows) add(st.skippedRows - named, "with impossible values");
  std::string s =
      std::to_string(st.skippedRows) + (st.skippedRows == 1 ? " row" : " rows") + " skipped: ";
  for (std::size_t i = 0; i < causes.size(); ++i) {
    if (i > 0) s += i + 1 == causes.size() ? " and " : ", ";
    s += causes[i];
  }
  return damaged.empty() ? s : s + "; " + damaged;
}

WalkFile loadWalkFile(const WalkFileRequest& req) {
  WalkFile w;
  const QFileInfo info(QString::fromStdString(req.path));
  const QString dir = info.absolutePath();
  const QString stem = info.completeBaseName();
  const QString self = info.absoluteFilePath();
  w.truthPath = req.truthPath;
  io::Foot foot = req.truthFoot.value_or(req.read.foot);
  if (w.truthPath.empty() && req.findReferences) {
    const QString lower = info.fileName().toLower();
    if (lower.startsWith(QLatin1String("imumeas"))) {  // the UCR layout
      w.truthPath = firstExisting({dir + QStringLiteral("/positionGt.csv")}, self);
      if (!req.truthFoot)
        foot = lower.contains(QLatin1String("right")) ? io::Foot::Right : io::Foot::Left;
    } else {
      w.truthPath = firstExisting(
          {dir + '/' + stem + QStringLiteral("_truth.csv"),
           dir + '/' + stem + QStringLiteral(".truth.csv"), dir + QStringLiteral("/truth.csv")},
          self);
    }
  }
  w.checkpointsPath = req.checkpointsPath;
  if (w.checkpointsPath.empty() && req.findReferences) {
    w.checkpointsPath = firstExisting({dir + '/' + stem + QStringLiteral("_checkpoints.csv"),
                                       dir + QStringLiteral("/checkpoints.csv")},
                                      self);
  }
  // The truth is parsed on a second thread while the log is (both are text of
  // tens of MB for an hour's walk); a log error still comes first.
  std::future<std::vector<TruthPoint>> truth;
  if (!w.truthPath.empty()) {
    truth = std::async(std::launch::async,
                       [path = w.truthPath, foot] { return io::readTruth(path, foot); });
  }
  try {
    w.log = readWalkLog(req.path, req.read, &w.kind, &w.notices);
  } catch (...) {
    if (truth.valid()) truth.wait();
    throw;
  }
  // A reference the user named must be read or the run refused (the CLI says
  // why); one found beside the log is a convenience: a notice when it fails.
  const auto guarded = [&](bool named, const std::string& what, const auto& read) {
    if (named) {
      read();
      return;
    }
    try {
      read();
    } catch (const std::exception& e) {
      w.notices.push_back("The " + what + " file was not used: " + e.what());
    }
  };
  if (truth.valid()) guarded(!req.truthPath.empty(), "truth", [&] { w.truth = truth.get(); });
  if (!w.checkpointsPath.empty()) {
    guarded(!req.checkpointsPath.empty(), "checkpoint",
            [&] { w.checkpoints = io::readCheckpoints(w.checkpointsPath); });
  }
  if (w.truth.empty() && req.truthPath.empty()) w.truthPath.clear();
  if (w.checkpoints.empty() && req.checkpointsPath.empty()) w.checkpointsPath.clear();
  return w;
}

}  // namespace footnav::app
