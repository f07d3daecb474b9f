#include "ui/attitude_indicator.hpp"

#include "ui/theme.hpp"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace footnav::ui {

AttitudeIndicator::AttitudeIndicator(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void AttitudeIndicator::setAttitude(double rollDeg, double pitchDeg, double yawDeg, bool valid) {
  if (rollDeg == m_roll && pitchDeg == m_pitch && yawDeg == m_yaw && valid == m_valid) return;
  m_roll = rollDeg;
  m_pitch = pitchDeg;
  m_yaw = yawDeg;
  m_valid = valid;
  update();
}

void AttitudeIndicator::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const double side = std::min(height() - 22.0, width() / 2.0 - 12.0);
  const double top = 4.0;
  const double gap = (width() - 2 * side) / 3.0;
  paintHorizon(p, QRectF(gap, top, side, side));
  paintHeading(p, QRectF(2 * gap + side, top, side, side));
  p.setPen(palette().color(QPalette::WindowText));
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() - 1);
  p.setFont(f);
  const QString att =
      m_valid ? tr("roll %1°  pitch %2°").arg(theme::fixed(m_roll, 1), theme::fixed(m_pitch, 1))
              : tr("no attitude yet");
  double heading = std::fmod(90.0 - m_yaw + 720.0, 360.0);
  const QString hdg =
      m_valid ? tr("hdg %1°  yaw %2°").arg(theme::fixed(heading, 1), theme::fixed(m_yaw, 1))
              : QString();
  const double half = width() / 2.0;
  p.drawText(QRectF(0, top + side + 2, half, 16), Qt::AlignCenter, att);
  p.drawText(QRectF(half, top + side + 2, half, 16), Qt::AlignCenter, hdg);
}

void AttitudeIndicator::paintHorizon(QPainter& p, const QRectF& r) const {
  const QPointF c = r.center();
  const double rad = r.width() / 2.0;
  const double pxPerDeg = rad / 45.0;
  // No clip: sky and ground are the dial's circle intersected with each half
  // plane, and the ladder is drawn where it lies inside the circle. An SVG
  // export drops clip paths (QSvgGenerator), and the unclipped sky covered a
  // quarter of the window there (issue 15).
  QTransform t;
  t.translate(c.x(), c.y());
  t.rotate(-m_roll);
  t.translate(0, m_pitch * pxPerDeg);
  const QPointF o = t.inverted().map(c);  // the circle's centre in the horizon's frame
  QPainterPath circle;
  circle.addEllipse(o, rad, rad);
  const double big = rad * 4 + std::abs(o.y()) + std::abs(o.x());
  QPainterPath skyHalf, groundHalf;
  skyHalf.addRect(QRectF(-big, -big, 2 * big, big));
  groundHalf.addRect(QRectF(-big, 0, 2 * big, big));
  p.save();
  p.setTransform(t, true);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0x3D, 0x8B, 0xD6));
  p.drawPath(circle.intersected(skyHalf));
  p.setBrush(QColor(0x8B, 0x5A, 0x2B));
  p.drawPath(circle.intersected(groundHalf));
  p.setBrush(Qt::NoBrush);
  auto inside = [&](const QPointF& q, double margin) {
    return std::hypot(q.x() - o.x(), q.y() - o.y()) <= rad - margin;
  };
  if (std::abs(o.y()) < rad) {
    const double half = std::sqrt(rad * rad - o.y() * o.y());
    p.setPen(QPen(Qt::white, 1.5));
    p.drawLine(QPointF(o.x() - half, 0), QPointF(o.x() + half, 0));
  }
  QFont f;
  f.setPointSizeF(6.5);
  p.setFont(f);
  const QFontMetricsF fm(f);
  for (int deg = -60; deg <= 60; deg += 10) {
    if (deg == 0) continue;
    const double y = -deg * pxPerDeg;
    const double w = (deg % 20 == 0 ? 0.35 : 0.2) * rad;
    if (!inside(QPointF(-w, y), 1.0) || !inside(QPointF(w, y), 1.0)) continue;
    p.setPen(QPen(Qt::white, 1.0));
    p.drawLine(QPointF(-w, y), QPointF(w, y));
    const QString label = QString::number(deg);
    const QPointF at(w + 3, y + 3);
    if (deg % 20 == 0 && inside(at + QPointF(fm.horizontalAdvance(label), -fm.ascent()), 1.0))
      p.drawText(at, label);
  }
  p.restore();
  // Roll scale and the fixed reference symbol.
  p.save();
  p.translate(c);
  p.setPen(QPen(Qt::white, 1.2));
  for (int deg : {-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60}) {
    p.save();
    p.rotate(deg);
    p.drawLine(QPointF(0, -rad), QPointF(0, -rad + (deg % 30 == 0 ? 8 : 5)));
    p.restore();
  }
  p.save();
  p.rotate(-m_roll);
  p.setBrush(Qt::white);
  p.setPen(Qt::NoPen);
  const QPointF tri[3] = {{0, -rad + 9}, {-5, -rad + 17}, {5, -rad + 17}};
  p.drawPolygon(tri, 3);
  p.restore();
  p.setPen(QPen(QColor(0xFF, 0xC1, 0x07), 3.0, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(-rad * 0.55, 0), QPointF(-rad * 0.18, 0));
  p.drawLine(QPointF(rad * 0.18, 0), QPointF(rad * 0.55, 0));
  p.drawPoint(QPointF(0, 0));
  p.restore();
  p.setPen(QPen(QColor(0x30, 0x33, 0x38), 2.0));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(r);
}

void AttitudeIndicator::paintHeading(QPainter& p, const QRectF& r) const {
  const QPointF c = r.center();
  const double rad = r.width() / 2.0;
  p.save();
  p.setPen(QPen(QColor(0x30, 0x33, 0x38), 2.0));
  p.setBrush(QColor(0x22, 0x25, 0x2A));
  p.drawEllipse(r);
  const double heading = 90.0 - m_yaw;  // clockwise from north
  p.translate(c);
  p.rotate(-heading);
  QFont f;
  f.setPointSizeF(7.0);
  f.setBold(true);
  p.setFont(f);
  for (int deg = 0; deg < 360; deg += 10) {
    p.save();
    p.rotate(deg);
    const bool major = deg % 30 == 0;
    p.setPen(QPen(Qt::white, major ? 1.5 : 0.8));
    p.drawLine(QPointF(0, -rad + 2), QPointF(0, -rad + (major ? 9 : 5)));
    if (deg % 90 == 0) {
      static const char* kCardinal[] = {"N", "E", "S", "W"};
      p.setPen(deg == 0 ? QColor(0xFF, 0x6B, 0x6B) : QColor(Qt::white));
      p.drawText(QRectF(-10, -rad + 10, 20, 14), Qt::AlignCenter,
                 QString::fromLatin1(kCardinal[deg / 90]));
    }
    p.restore();
  }
  p.restore();
  // Fixed lubber line and a foot-shaped pointer (toes up).
  p.save();
  p.translate(c);
  p.setPen(Qt::NoPen);
  p.setBrush(m_valid ? QColor(0xFF, 0xC1, 0x07) : QColor(0x80, 0x80, 0x80));
  QPainterPath foot;
  foot.moveTo(0, -rad * 0.55);
  foot.lineTo(rad * 0.16, rad * 0.3);
  foot.lineTo(0, rad * 0.18);
  foot.lineTo(-rad * 0.16, rad * 0.3);
  foot.closeSubpath();
  p.drawPath(foot);
  p.setPen(QPen(QColor(0xFF, 0xC1, 0x07), 2));
  p.drawLine(QPointF(0, -rad - 1), QPointF(0, -rad + 6));
  p.restore();
}

}  // namespace footnav::ui
