// The seed paper's Figures 8-17 and Tables 2-4 from any walk (issue 17): the
// sensor error analysis of a still recording (or of the walk's long still
// start), the wavelet denoising, raw against fused attitude, the ZUPT
// intervals, velocity with and without the zero-velocity correction, the INS /
// KF / OEKF tracks and their east and north errors. `footnav-cli figures` and
// the window's File > Export paper figures both call buildPaperFigures (which
// runs the same pipeline as `process`) and writePaperFigures. QtGui only: safe
// on a worker thread.
#pragma once

#include "app/run_host.hpp"
#include "app/walk.hpp"
#include "nav/analysis/allan.hpp"
#include "nav/analysis/noise_fit.hpp"
#include "nav/io/log_io.hpp"
#include "ui/figures/figure_plot.hpp"

#include <QSize>
#include <QString>
#include <QStringList>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace footnav::ui::figures {

struct PaperInputs {
  QString walkName;                  ///< file name shown in the figures
  io::WalkLog walk;                  ///< the walk (raw, as recorded)
  std::optional<io::WalkLog> still;  ///< a recording at rest (Figures 8-9, Tables 2-3)
  QString stillName;
  app::RunSetup setup;           ///< config, truth, heading: as `process` takes them
  double minStillStartS = 60.0;  ///< a walk's still start this long stands in for --still
};

/// A table of the paper (2, 3 or 4), as text cells and as numbers for the CSV.
struct PaperTable {
  QString number;    ///< "Table 2"
  QString caption;   ///< what it holds
  QString fileStem;  ///< "table2"
  QStringList header;
  std::vector<QStringList> rows;  ///< display cells (units in the first columns)
  std::vector<QStringList> csv;   ///< machine-readable rows, header first
};

struct PaperFigures {
  std::vector<std::pair<QString, Figure>> figures;  ///< file stem ("fig08"), figure
  std::vector<PaperTable> tables;
  QStringList notMade;     ///< one sentence per figure or table that could not be made, and why
  QStringList notes;       ///< what was made from what (e.g. "Figures 8-9 from the still start")
  nlohmann::json metrics;  ///< footnav-metrics/1 of the walk (Table 4's source)
};

/// Runs the pipeline over the walk (as `process` does, with the heading@1m
/// alignment where cli.md asks for it), the Allan analysis over the still
/// recording, the prefilter's denoising over the walk, and assembles every
/// figure and table the inputs allow. Throws std::exception on bad input
/// (e.g. a walk too short to denoise is reported in notMade instead).
[[nodiscard]] PaperFigures buildPaperFigures(const PaperInputs& in);

/// The raw attitude measurement of one sample (Figure 12a): the alignment's own
/// tilt from gravity and tilt-compensated magnetometer heading (algorithms.md 1.3)
/// on that sample alone; roll, pitch, yaw in degrees, yaw NaN without a reading.
[[nodiscard]] Vec3 measuredRollPitchYawDeg(const ImuSample& s, const AlignmentConfig& cfg);

/// The inputs of a walk the window holds: its samples (up to the count seen now),
/// its timed reference (not the demo's looping one), start pose and the run's config.
[[nodiscard]] PaperInputs paperInputsFromWalk(const app::Walk& walk);

struct WriteOptions {
  QString dir;
  QString format = QStringLiteral("png");  ///< png, svg or pdf (one file per figure)
  QSize size{1200, 800};
};

struct WriteResult {
  bool ok = false;
  QString error;
  QStringList written;  ///< file names, in order
};

/// Writes DIR/figNN.<format>, DIR/tableN.csv, DIR/paper_figures.pdf (every
/// figure, the tables and a last page saying what was not made and why) and
/// DIR/README.txt (the same list in text).
[[nodiscard]] WriteResult writePaperFigures(const PaperFigures& figs, const WriteOptions& opt);

}  // namespace footnav::ui::figures
