// The floor plan's tracks drawn without QPainter's wide stroker. An hour's
// walk gives the floor plan some 10^5 short pixel-to-pixel segments; through
// QPainter (antialiased, 1.8-2.4 px, round joins and caps) they cost ~1e9
// instructions, most of it outlining the joins and filling the outline.
// Here a run of segments (what was one QPainter::drawPolyline) is the union
// of round-capped segments ("capsules"): each pixel keeps the largest
// coverage any segment of the run gives it, 1 inside, falling linearly to 0
// over the pixel at the edge (what area coverage is for a straight edge), so
// round joins and caps come with the capsules and a run covers a pixel once,
// as one stroke does. Runs are then combined as blending each of them would
// combine them (1 - (1 - a)(1 - b)), and the colour is blended through the
// result once per flush.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace footnav::ui {

class TrackRaster {
 public:
  /// Starts drawing onto `target` (ARGB32 premultiplied); coordinates are the
  /// image's device pixels (pixel (x, y) covers [x, x+1) x [y, y+1)).
  void begin(QImage* target);
  /// Makes the coverage buffers for a w x h target now (else at the first
  /// segment after begin()).
  void prepare(int w, int h);
  /// Adds the segment a-b with round caps, `width` device pixels wide, to the current run.
  void segment(QPointF a, QPointF b, double width);
  /// Ends the current run (the next segment starts a new one).
  void endRun();
  /// Ends the run and blends `color` (opaque) through the coverage gathered
  /// since the last flush, then forgets it.
  void flush(const QColor& color);
  /// Draws a footfall straight onto the target: QPainter::drawEllipse(centre,
  /// radius, radius) with QPen(pen, penWidth) and brush `fill`, antialiased,
  /// through a small image of it drawn once per quarter-pixel phase.
  void disc(QPointF centre, double radius, const QColor& fill, const QColor& pen, double penWidth);
  /// Pixels blended by the last flush (tests, benchmarks).
  [[nodiscard]] std::size_t lastBlended() const { return m_lastBlended; }

 private:
  void setWidth(double width);

  const QImage& discSprite(double radius, const QColor& fill, const QColor& pen, double penWidth,
                           int phaseX, int phaseY);

  static constexpr int kPhases = 4;  // sub-pixel places of a footfall, per axis
  struct Sprite {
    double radius, penWidth;
    QColor fill, pen;
    int phaseX, phaseY;
    QImage image;
  };
  std::deque<Sprite> m_sprites;  // deque: references stay valid as it grows
  static constexpr int kLut = 1024;
  QImage* m_target = nullptr;
  double m_width = -1, m_R = 0, m_R2 = 0, m_inner2 = 0, m_lutScale = 0;
  std::uint8_t m_fullByte = 0;
  std::array<std::uint8_t, kLut + 1> m_lut{};  // coverage by squared distance
  int m_w = 0, m_h = 0;
  std::vector<std::uint8_t> m_run;               // the current run's coverage per device pixel
  std::vector<std::uint32_t> m_runPixels;        // pixels the current run touched
  std::vector<std::uint8_t> m_cover;             // the runs since the last flush, combined
  int m_x0 = 0, m_y0 = 0, m_x1 = -1, m_y1 = -1;  // touched box, inclusive
  std::size_t m_lastBlended = 0;
};

}  // namespace footnav::ui
