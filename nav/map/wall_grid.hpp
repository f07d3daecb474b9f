// The floor plan's walls as a grid (issue 14, "map matching"): one cell per
// plan pixel, built from the calibrated plan image (dark pixels below a
// threshold are walls), and the segment test the map filter asks thousands of
// times a stride: does the straight step from a to b touch a wall cell? Plain
// C++20, no Qt: app/ turns the image into grey levels, this file does the rest.
//
// Frames: image pixels (u right, v down, the pixel (i, j) covers
// [i, i+1) x [j, j+1)) and the plan's local metres (x east, y north),
// docs/export.md section 4:
//   local = R(rotation) * s * (u - u0, -(v - v0)).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace footnav::map {

using Vec2 = Eigen::Vector2d;

/// The plan calibration (docs/export.md section 4) without Qt.
struct PlanFrame {
  double metresPerPixel = 0.0;  ///< m/px, > 0
  double originU = 0.0;         ///< image point of local (0, 0), px
  double originV = 0.0;
  double rotationDeg = 0.0;  ///< CCW from local +x (east) to the image's +x axis

  [[nodiscard]] Vec2 toLocal(const Vec2& px) const;
  [[nodiscard]] Vec2 toPixel(const Vec2& local) const;
};

class WallGrid {
 public:
  WallGrid() = default;
  /// `walls` row-major, width * height cells, non-zero = wall. Throws
  /// std::invalid_argument on a size mismatch or an uncalibrated frame.
  WallGrid(int width, int height, std::vector<std::uint8_t> walls, const PlanFrame& frame);

  /// Walls are the grey levels (0 black .. 255 white, row-major) strictly below
  /// `threshold`.
  [[nodiscard]] static WallGrid fromGrey(int width, int height, std::span<const std::uint8_t> grey,
                                         int threshold, const PlanFrame& frame);

  [[nodiscard]] int width() const { return m_width; }
  [[nodiscard]] int height() const { return m_height; }
  [[nodiscard]] const PlanFrame& frame() const { return m_frame; }
  [[nodiscard]] bool empty() const { return m_cells.empty(); }
  [[nodiscard]] std::size_t wallCells() const { return m_wallCount; }
  /// Cells outside the image are walls (the plan is where one can walk).
  [[nodiscard]] bool cell(int i, int j) const {
    return i < 0 || j < 0 || i >= m_width || j >= m_height ||
           m_cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(m_width) +
                   static_cast<std::size_t>(i)] != 0;
  }

  /// Whether the local point lies in a wall cell (or outside the image).
  [[nodiscard]] bool wallAt(const Vec2& local) const;
  /// Whether the segment a -> b (local metres) touches any wall cell: every
  /// cell the segment passes through is visited (a supercover traversal, so a
  /// one-pixel diagonal wall is never jumped). Leaving the image is a crossing.
  [[nodiscard]] bool crosses(const Vec2& a, const Vec2& b) const;

 private:
  [[nodiscard]] bool crossesPx(const Vec2& a, const Vec2& b) const;

  int m_width = 0;
  int m_height = 0;
  std::vector<std::uint8_t> m_cells;
  std::size_t m_wallCount = 0;
  PlanFrame m_frame;
  // local -> pixel as an affine map: px = m_a * local + m_b
  Eigen::Matrix2d m_a = Eigen::Matrix2d::Identity();
  Vec2 m_b = Vec2::Zero();
};

}  // namespace footnav::map
