// Floor plans for the map estimator (issue 14): the walls of a calibrated plan
// image (dark pixels below a threshold) as a nav/map WallGrid, read by the CLI
// (`process --plan`) and the worker; and the simulated plans written as PNG
// with their calibration sidecar (docs/export.md section 4).
#pragma once

#include "app/export/geo_export.hpp"
#include "nav/map/floor_gen.hpp"
#include "nav/map/wall_grid.hpp"

#include <QImage>
#include <QString>
#include <QTransform>

#include <memory>
#include <optional>

namespace footnav::app {

inline constexpr int kDefaultWallThreshold = 128;  ///< grey level below which a pixel is a wall

/// The calibration saved beside `planPath` (PLAN.footnav.json): the scale,
/// origin and rotation. nullopt and a sentence naming the file and the key
/// when it is missing, unreadable or not calibrated.
[[nodiscard]] std::optional<map::PlanFrame> readPlanFrame(const QString& planPath, QString* error);

/// The plan's anchor on the globe (the sidecar's optional `anchor`, docs/export.md
/// section 4): nullopt without one; `error` set only when it is there but unreadable.
[[nodiscard]] std::optional<GeoAnchor> readPlanAnchor(const QString& planPath, QString* error);

/// Plan pixels -> local metres of a calibration (the PDF report draws the plan with it).
[[nodiscard]] QTransform planToLocal(const map::PlanFrame& frame);

/// The plan's walls: pixels whose grey level (alpha-blended on white) is
/// below `threshold`.
[[nodiscard]] std::shared_ptr<map::WallGrid> wallsFromImage(const QImage& plan,
                                                            const map::PlanFrame& frame,
                                                            int threshold);

/// readPlanFrame + the image + wallsFromImage; nullptr and the reason on error.
[[nodiscard]] std::shared_ptr<map::WallGrid> loadPlanWalls(const QString& planPath, int threshold,
                                                           QString* error);

/// The simulated plan as an image.
[[nodiscard]] QImage planImage(const map::PlanImage& img);
/// Writes the simulated plan to `pngPath` and its calibration sidecar.
bool writePlan(const map::PlanImage& img, const QString& pngPath, QString* error);

}  // namespace footnav::app
