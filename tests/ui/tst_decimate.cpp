// The one-pass decimation of several lines (ui/decimate.hpp, decimateMinMaxN)
// gives each line exactly the points the per-line min/max decimation gave it
// (kept here as the reference), over chunk boundaries, non-finite values,
// sparse and dense ranges, and ranges that start or end outside the data.
#include "app/chunked_store.hpp"
#include "ui/decimate.hpp"

#include <QtTest>

#include <cmath>
#include <random>

using footnav::app::ChunkedStore;
using namespace footnav::ui;

namespace {

struct Rec {
  double t = 0;
  float a = 0, b = 0, c = 0;
};

/// The per-line decimation as it was before the one-pass version.
template <typename Store, typename TimeOf, typename ValueOf>
void referenceMinMax(const Store& store, std::size_t n, double t0, double t1, int columns,
                     TimeOf timeOf, ValueOf valueOf, QList<QPointF>& out) {
  out.clear();
  if (n == 0 || columns <= 0 || !(t1 > t0)) return;
  const auto [first, last] = visibleRange(store, n, t0, t1, timeOf);
  if (last <= first) return;
  const std::size_t count = last - first;
  if (count <= static_cast<std::size_t>(2 * columns)) {
    for (std::size_t i = first; i < last; ++i) {
      const double v = valueOf(store[i]);
      if (std::isfinite(v)) out.append(QPointF(timeOf(store[i]), v));
    }
    return;
  }
  const double colWidth = (t1 - t0) / columns;
  std::size_t i = first;
  while (i < last) {
    const double ti = timeOf(store[i]);
    const double col = std::floor((ti - t0) / colWidth);
    const double colEnd = t0 + (col + 1) * colWidth;
    double vMin = INFINITY, vMax = -INFINITY, tMin = ti, tMax = ti;
    for (bool firstPoint = true; i < last; ++i, firstPoint = false) {
      const double t = timeOf(store[i]);
      if (!firstPoint && !(t < colEnd)) break;
      const double v = valueOf(store[i]);
      if (!std::isfinite(v)) continue;
      if (v < vMin) {
        vMin = v;
        tMin = t;
      }
      if (v > vMax) {
        vMax = v;
        tMax = t;
      }
    }
    if (vMin > vMax) continue;
    if (tMin <= tMax) {
      out.append(QPointF(tMin, vMin));
      if (tMax != tMin) out.append(QPointF(tMax, vMax));
    } else {
      out.append(QPointF(tMax, vMax));
      out.append(QPointF(tMin, vMin));
    }
  }
}

double timeOf(const Rec& r) { return r.t; }

}  // namespace

class TestDecimate : public QObject {
  Q_OBJECT

 private slots:
  void onePassEqualsPerLine() {
    ChunkedStore<Rec, 6> store;  // 64-slot chunks: many chunk boundaries
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> gap(0.001, 0.02);
    double t = 3.0;
    const std::size_t n = 20000;
    for (std::size_t i = 0; i < n; ++i) {
      t += (i % 997 == 0) ? 1.5 : gap(rng);  // a few gaps
      Rec r;
      r.t = t;
      r.a = static_cast<float>(std::sin(t) + 0.1 * noise(rng));
      r.b = (i % 13 < 4) ? NAN : static_cast<float>(noise(rng));  // runs of NaN
      r.c = (i % 5000 == 17) ? INFINITY : static_cast<float>(i % 7);
      QVERIFY(store.append(r));
    }
    const double tEnd = store[n - 1].t;
    struct Case {
      double t0, t1;
      int columns;
    };
    const Case cases[] = {{3.0, tEnd, 800},  {0.0, tEnd + 50, 1200},   {50.0, 60.0, 300},
                          {50.0, 52.0, 400}, {tEnd - 1, tEnd + 1, 50}, {-10, -5, 100},
                          {3.0, tEnd, 7},    {100.0, 100.5, 1}};
    for (const Case& c : cases) {
      QList<QPointF> a, b, cc;
      decimateMinMaxN<3>(store, n, c.t0, c.t1, c.columns, timeOf,
                         [](const Rec& r) {
                           return std::array<double, 3>{r.a, r.b, r.c};
                         },
                         {&a, &b, &cc});
      QList<QPointF> ra, rb, rc;
      referenceMinMax(
          store, n, c.t0, c.t1, c.columns, timeOf, [](const Rec& r) -> double { return r.a; }, ra);
      referenceMinMax(
          store, n, c.t0, c.t1, c.columns, timeOf, [](const Rec& r) -> double { return r.b; }, rb);
      referenceMinMax(
          store, n, c.t0, c.t1, c.columns, timeOf, [](const Rec& r) -> double { return r.c; }, rc);
      const QString what = QStringLiteral("[%1, %2] in %3").arg(c.t0).arg(c.t1).arg(c.columns);
      QVERIFY2(a == ra, qPrintable(what));
      QVERIFY2(b == rb, qPrintable(what));
      QVERIFY2(cc == rc, qPrintable(what));
      // A line nobody wants is skipped, the others are unchanged.
      QList<QPointF> b2;
      decimateMinMaxN<3>(store, n, c.t0, c.t1, c.columns, timeOf,
                         [](const Rec& r) {
                           return std::array<double, 3>{r.a, r.b, r.c};
                         },
                         {nullptr, &b2, nullptr});
      QVERIFY2(b2 == rb, qPrintable(what));
    }
  }

  void emptyAndDegenerate() {
    ChunkedStore<Rec, 6> store;
    QList<QPointF> a{QPointF(1, 1)};
    decimateMinMaxN<1>(store, 0, 0, 1, 100, timeOf,
                       [](const Rec& r) { return std::array<double, 1>{r.a}; }, {&a});
    QVERIFY(a.isEmpty());
    store.append(Rec{1.0, 2.0f, 0, 0});
    decimateMinMaxN<1>(store, 1, 1, 1, 100, timeOf,
                       [](const Rec& r) { return std::array<double, 1>{r.a}; }, {&a});
    QVERIFY(a.isEmpty());  // t1 == t0
    decimateMinMaxN<1>(store, 1, 0, 2, 100, timeOf,
                       [](const Rec& r) { return std::array<double, 1>{r.a}; }, {&a});
    QCOMPARE(a, QList<QPointF>{QPointF(1.0, 2.0)});
  }
};

QTEST_MAIN(TestDecimate)
#include "tst_decimate.moc"
