// Simulated floor plans for map matching (issue 14): an office floor of
// corridors, rooms and doors, or an open hall, with a walk route through them
// (through the doors), and the plan drawn as a grey image with its
// calibration. Seeded and deterministic. The walk itself is the simulator's
// (nav/sim) along `route`.
#pragma once

#include "nav/map/wall_grid.hpp"
#include "nav/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace footnav::map {

/// An axis-aligned rectangle in the plan's local metres.
struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  [[nodiscard]] bool contains(double x, double y) const {
    return x >= x0 && x <= x1 && y >= y0 && y <= y1;
  }
};

struct SimFloor {
  std::string kind;    ///< "office" or "hall"
  double width = 0.0;  ///< m, the building's outline [0, width] x [0, height]
  double height = 0.0;
  std::vector<Rect> walls;        ///< filled (drawn black)
  std::vector<Rect> doors;        ///< openings cut into the walls afterwards
  std::vector<Checkpoint> route;  ///< waypoints, first = start
  [[nodiscard]] double routeLength() const;
  /// Walking direction at the start (towards the second waypoint), deg CCW from east.
  [[nodiscard]] double startYawDeg() const;
};

/// Floor names makeFloor() knows: "office", "hall".
[[nodiscard]] std::vector<std::string> floorNames();
/// A floor of `kind` whose route is at least `routeMetres` long. Throws
/// std::invalid_argument on an unknown kind (listing the known ones).
[[nodiscard]] SimFloor makeFloor(const std::string& kind, std::uint64_t seed, double routeMetres);

/// Whether the point lies in a wall and not in a door (the geometry's own
/// answer, independent of any raster).
[[nodiscard]] bool inWall(const SimFloor& f, double x, double y);

/// A plan image: grey levels row-major (255 white floor, 0 black walls).
struct PlanImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> grey;
  PlanFrame frame;  ///< local (0, 0) is the building's lower-left corner
};

[[nodiscard]] PlanImage rasterize(const SimFloor& f, double metresPerPixel = 0.05,
                                  double marginM = 1.0);

}  // namespace footnav::map
