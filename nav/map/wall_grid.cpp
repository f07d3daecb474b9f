#include "nav/map/wall_grid.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace footnav::map {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Eigen::Matrix2d rotation(double deg) {
  return Eigen::Rotation2Dd(deg * kDegToRad).toRotationMatrix();
}

}  // namespace

Vec2 PlanFrame::toLocal(const Vec2& px) const {
  return rotation(rotationDeg) * (metresPerPixel * Vec2(px.x() - originU, -(px.y() - originV)));
}

Vec2 PlanFrame::toPixel(const Vec2& local) const {
  const Vec2 m = rotation(-rotationDeg) * local / metresPerPixel;
  return {originU + m.x(), originV - m.y()};
}

WallGrid::WallGrid(int width, int height, std::vector<std::uint8_t> walls, const PlanFrame& frame)
    : m_width(width), m_height(height), m_cells(std::move(walls)), m_frame(frame) {
  if (width <= 0 || height <= 0 ||
      m_cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("wall grid: " + std::to_string(m_cells.size()) +
                                " cells for an image of " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  if (!(frame.metresPerPixel > 0.0) || !std::isfinite(frame.metresPerPixel)) {
    throw std::invalid_argument("wall grid: the plan is not calibrated (metres per pixel " +
                                std::to_string(frame.metresPerPixel) + ")");
  }
  for (std::uint8_t& c : m_cells) {
    c = c != 0 ? 1 : 0;
    m_wallCount += c;
  }
  // px = (u0, v0) + diag(1, -1) * R(-rot) * local / s
  m_a = Eigen::DiagonalMatrix<double, 2>(1.0, -1.0) * rotation(-frame.rotationDeg) /
        frame.metresPerPixel;
  m_b = Vec2(frame.originU, frame.originV);
}

WallGrid WallGrid::fromGrey(int width, int height, std::span<const std::uint8_t> grey,
                            int threshold, const PlanFrame& frame) {
  if (width <= 0 || height <= 0 ||
      grey.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("wall grid: " + std::to_string(grey.size()) +
                                " grey levels for an image of " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  std::vector<std::uint8_t> walls(grey.size());
  for (std::size_t i = 0; i < grey.size(); ++i) walls[i] = grey[i] < threshold ? 1 : 0;
  return {width, height, std::move(walls), frame};
}

bool WallGrid::wallAt(const Vec2& local) const {
  if (m_cells.empty()) return false;
  const Vec2 px = m_a * local + m_b;
  if (!px.allFinite()) return true;
  return cell(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

bool WallGrid::crosses(const Vec2& a, const Vec2& b) const {
  if (m_cells.empty()) return false;
  return crossesPx(m_a * a + m_b, m_a * b + m_b);
}

bool WallGrid::crossesPx(const Vec2& a, const Vec2& b) const {
  if (!a.allFinite() || !b.allFinite()) return true;
  // Outside the image every cell is a wall: an end out there is a crossing.
  const auto outside = [this](const Vec2& p) {
    return p.x() < 0.0 || p.y() < 0.0 || p.x() >= m_width || p.y() >= m_height;
  };
  if (outside(a) || outside(b)) return true;
  const Vec2& p = a;
  const Vec2& q = b;
  // Amanatides & Woo's traversal; where the segment passes exactly through a
  // cell corner both side cells are tested (supercover).
  int i = static_cast<int>(std::floor(p.x()));
  int j = static_cast<int>(std::floor(p.y()));
  const int iEnd = static_cast<int>(std::floor(q.x()));
  const int jEnd = static_cast<int>(std::floor(q.y()));
  const Vec2 e = q - p;
  const int stepI = e.x() > 0 ? 1 : (e.x() < 0 ? -1 : 0);
  const int stepJ = e.y() > 0 ? 1 : (e.y() < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dtI = stepI != 0 ? 1.0 / std::abs(e.x()) : kInf;
  const double dtJ = stepJ != 0 ? 1.0 / std::abs(e.y()) : kInf;
  double tI = stepI > 0   ? (std::floor(p.x()) + 1.0 - p.x()) * dtI
              : stepI < 0 ? (p.x() - std::floor(p.x())) * dtI
                          : kInf;
  double tJ = stepJ > 0   ? (std::floor(p.y()) + 1.0 - p.y()) * dtJ
              : stepJ < 0 ? (p.y() - std::floor(p.y())) * dtJ
                          : kInf;
  if (cell(i, j)) return true;
  const int steps = std::abs(iEnd - i) + std::abs(jEnd - j);
  for (int n = 0; n < steps; ++n) {
    if (tI < tJ) {
      i += stepI;
      tI += dtI;
    } else if (tJ < tI) {
      j += stepJ;
      tJ += dtJ;
    } else {
      // Through a corner: both neighbours, then the diagonal cell.
      if (cell(i + stepI, j) || cell(i, j + stepJ)) return true;
      i += stepI;
      j += stepJ;
      tI += dtI;
      tJ += dtJ;
      ++n;
    }
    if (cell(i, j)) return true;
  }
  return false;
}

}  // namespace footnav::map
