// footnav-cli denoise: MATLAB-style wden of chosen IMU columns of a log (cli.md
// "denoise"; algorithms.md 10; refvectors/README.md semantics).
#include "app/cli/common.hpp"
#include "nav/analysis/prefilter.hpp"
#include "nav/analysis/wavelet.hpp"
#include "nav/io/log_io.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace footnav::cli {
namespace {

namespace fa = footnav::analysis;

constexpr const char* kColumnNames[] = {"ax", "ay", "az", "gx", "gy", "gz"};

/// Parses --columns into channels; empty with `error` set on an unknown name.
std::vector<fa::Channel> parseColumns(const QString& text, QString* error) {
  std::vector<fa::Channel> out;
  for (const QString& c : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
    const std::string name = c.trimmed().toStdString();
    int found = -1;
    for (int i = 0; i < 6; ++i) {
      if (name == kColumnNames[i]) found = i;
    }
    if (found < 0) {
      *error = QStringLiteral("unknown column '%1' (ax,ay,az,gx,gy,gz)").arg(c);
      return {};
    }
    const auto ch = static_cast<fa::Channel>(found);
    if (std::find(out.begin(), out.end(), ch) == out.end()) out.push_back(ch);
  }
  if (out.empty()) *error = QStringLiteral("--columns names no column");
  return out;
}

/// algorithms.md 10.5: never denoise one axis of a triad alone; allowed, but said.
void warnPartialTriads(const std::vector<fa::Channel>& ch) {
  for (int triad = 0; triad < 2; ++triad) {
    int n = 0;
    for (auto c : ch) n += static_cast<int>(c) / 3 == triad ? 1 : 0;
    if (n == 1 || n == 2) {
      std::fprintf(stderr,
                   "footnav-cli denoise: warning: only %d of the three %s axes are denoised; "
                   "a partly filtered triad distorts its direction (algorithms.md 10.5)\n",
                   n, triad == 0 ? "accelerometer" : "gyroscope");
    }
  }
}

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption out("out", "Log to write (footnav CSV v1).", "LOG");
  const QCommandLineOption wavelet("wavelet", "db1..db20 or sym2..sym10.", "NAME", "db6");
  const QCommandLineOption level("level", "Decomposition level J (3: walking, 4: static).", "N",
                                 "3");
  const QCommandLineOption threshold("threshold", "rigrsure, heursure, sqtwolog or minimaxi.",
                                     "RULE", "rigrsure");
  const QCommandLineOption soft("soft", "Soft thresholding (default).");
  const QCommandLineOption hard("hard", "Hard thresholding.");
  const QCommandLineOption scaling("scaling", "Noise scaling: one, sln or mln.", "SCAL", "mln");
  const QCommandLineOption columns("columns", "Columns to denoise.", "ax,ay,az,gx,gy,gz",
                                   "ax,ay,az,gx,gy,gz");
  for (const auto* o : {&out, &wavelet, &level, &threshold, &soft, &hard, &scaling, &columns}) {
    p.addOption(*o);
  }
  p.addPositionalArgument("LOG", "Walk log to denoise.");
  if (auto rc = parseArgs(p, args,
                          QStringLiteral("Wavelet-denoises IMU columns as MATLAB wden (defaults: "
                                         "db6, rigrsure, soft, mln, level 3).")))
    return *rc;
  const QString cmd = QStringLiteral("denoise");
  if (p.positionalArguments().size() != 1) return usageError(cmd, "expected one LOG");
  if (!p.isSet(out)) return usageError(cmd, "--out LOG is required");
  if (p.isSet(soft) && p.isSet(hard))
    return usageError(cmd, "--soft and --hard exclude each other");
  PrefilterConfig cfg;
  cfg.wavelet = p.value(wavelet).toStdString();
  bool ok = false;
  cfg.level = p.value(level).toInt(&ok);
  if (!ok || cfg.level < 1) return usageError(cmd, "--level must be a positive integer");
  cfg.threshold = p.value(threshold).toStdString();
  cfg.scaling = p.value(scaling).toStdString();
  cfg.soft = !p.isSet(hard);
  try {
    (void)fa::wdenOptions(cfg);
    (void)fa::waveletByName(cfg.wavelet);
  } catch (const std::invalid_argument& e) {
    return usageError(cmd, QString::fromStdString(e.what()));
  }
  QString err;
  const auto channels = parseColumns(p.value(columns), &err);
  if (!err.isEmpty()) return usageError(cmd, err);
  warnPartialTriads(channels);

  const std::string in = p.positionalArguments().front().toStdString();
  try {
    io::WalkLog log = io::readLog(in);
    fa::denoiseSamples(log.samples, cfg, channels);
    std::string what = cfg.wavelet + " " + cfg.threshold + (cfg.soft ? " soft " : " hard ") +
                       cfg.scaling + " level " + std::to_string(cfg.level) + " on";
    for (auto c : channels) what += std::string(" ") + kColumnNames[static_cast<int>(c)];
    log.meta.emplace_back("denoised", what);  // the log says what was done to it
    io::writeLogFile(p.value(out).toStdString(), log);
  } catch (const io::InputError& e) {
    return inputError(cmd, e.what());
  } catch (const fa::InsufficientSamplesError& e) {
    return inputError(cmd, in + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    return inputError(cmd, in + ": " + e.what());
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  return kExitOk;
}

const Registrar kRegistrar("denoise", "Wavelet-denoise IMU columns of a log (MATLAB wden)", run);

}  // namespace
}  // namespace footnav::cli
