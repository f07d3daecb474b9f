#include "nav/map/floor_gen.hpp"

#include "nav/sim/random.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace footnav::map {
namespace {

constexpr double kWall = 0.15;                   // m, wall thickness
constexpr double kDoor = 1.0;                    // m, door width
constexpr std::uint64_t kStream = 0x666c6f6f72;  // "floor"

void addWall(SimFloor& f, double x0, double y0, double x1, double y1) {
  const double h = kWall / 2.0;
  f.walls.push_back(
      {std::min(x0, x1) - h, std::min(y0, y1) - h, std::max(x0, x1) + h, std::max(y0, y1) + h});
}

void addOutline(SimFloor& f, double x0, double y0, double x1, double y1) {
  addWall(f, x0, y0, x1, y0);
  addWall(f, x0, y1, x1, y1);
  addWall(f, x0, y0, x0, y1);
  addWall(f, x1, y0, x1, y1);
}

void addPoint(std::vector<Checkpoint>& route, double x, double y) {
  if (!route.empty() && std::hypot(route.back().x - x, route.back().y - y) < 0.3) return;
  route.push_back({x, y, ""});
}

/// A door: where the walker leaves the corridor, the opening, the room.
struct Door {
  int edge = 0;               // index of the corridor edge it opens onto
  double along = 0.0;         // position along that edge, from its first node, m
  double cx = 0.0, cy = 0.0;  // corridor centreline point in front of it
  double dx = 0.0, dy = 0.0;  // door centre
  Rect room;                  // the room's inside
};

struct Edge {
  int a = 0, b = 0;  // node indices
};

SimFloor makeOffice(std::uint64_t seed, double routeMetres) {
  sim::Rng rng(seed, kStream);
  SimFloor f;
  f.kind = "office";
  const double cw = rng.uniform(1.8, 2.2);            // corridor width
  const int nx = 3 + static_cast<int>(rng.below(2));  // vertical corridors
  const int ny = 2 + static_cast<int>(rng.below(2));  // horizontal corridors
  // Corridor centres: n corridors with blocks of [lo, hi) m between them.
  auto centres = [&rng, cw](int n, double lo, double hi) {
    std::vector<double> c;
    double at = cw / 2.0;
    for (int i = 0; i < n; ++i) {
      c.push_back(at);
      if (i + 1 < n) at += cw + rng.uniform(lo, hi);
    }
    return c;
  };
  const std::vector<double> xs = centres(nx, 9.0, 13.0);
  const std::vector<double> ys = centres(ny, 8.0, 12.0);
  f.width = xs.back() + cw / 2.0;
  f.height = ys.back() + cw / 2.0;
  addOutline(f, 0.0, 0.0, f.width, f.height);

  // Corridor graph: nodes at the intersections, edges along the corridors.
  auto node = [nx](int i, int j) { return j * nx + i; };
  std::vector<Edge> edges;
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(nx * ny));
  auto addEdge = [&](int a, int b) {
    edges.push_back({a, b});
    adjacent[static_cast<std::size_t>(a)].push_back(static_cast<int>(edges.size()) - 1);
    adjacent[static_cast<std::size_t>(b)].push_back(static_cast<int>(edges.size()) - 1);
    return static_cast<int>(edges.size()) - 1;
  };
  std::vector<int> hEdge(static_cast<std::size_t>(nx * ny), -1);  // from node (i, j) east
  std::vector<int> vEdge(static_cast<std::size_t>(nx * ny), -1);  // from node (i, j) north
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx)
        hEdge[static_cast<std::size_t>(node(i, j))] = addEdge(node(i, j), node(i + 1, j));
      if (j + 1 < ny)
        vEdge[static_cast<std::size_t>(node(i, j))] = addEdge(node(i, j), node(i, j + 1));
    }
  }
  auto nodeXY = [&](int n) {
    return std::pair{xs[static_cast<std::size_t>(n % nx)], ys[static_cast<std::size_t>(n / nx)]};
  };

  // Blocks between the corridors, split into two rows of 1-3 rooms each.
  std::vector<Door> doors;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const double bx0 = xs[static_cast<std::size_t>(i)] + cw / 2.0;
      const double bx1 = xs[static_cast<std::size_t>(i) + 1] - cw / 2.0;
      const double by0 = ys[static_cast<std::size_t>(j)] + cw / 2.0;
      const double by1 = ys[static_cast<std::size_t>(j) + 1] - cw / 2.0;
      addOutline(f, bx0, by0, bx1, by1);
      const double ymid = by0 + (by1 - by0) * rng.uniform(0.4, 0.6);
      addWall(f, bx0, ymid, bx1, ymid);
      for (int row = 0; row < 2; ++row) {
        const double ry0 = row == 0 ? by0 : ymid;
        const double ry1 = row == 0 ? ymid : by1;
        const int cols = 1 + static_cast<int>(rng.below(3));
        std::vector<double> cx{bx0};
        for (int c = 1; c < cols; ++c) {
          cx.push_back(bx0 + (bx1 - bx0) * (c + rng.uniform(-0.15, 0.15)) / cols);
        }
        cx.push_back(bx1);
        for (int c = 1; c < cols; ++c)
          addWall(f, cx[static_cast<std::size_t>(c)], ry0, cx[static_cast<std::size_t>(c)], ry1);
        for (int c = 0; c < cols; ++c) {
          const double rx0 = cx[static_cast<std::size_t>(c)];
          const double rx1 = cx[static_cast<std::size_t>(c) + 1];
          // Sides facing a corridor: the row's outer side, and the block's ends.
          std::vector<int> sides{row == 0 ? 0 : 1};  // 0 bottom, 1 top, 2 left, 3 right
          if (c == 0) sides.push_back(2);
          if (c == cols - 1) sides.push_back(3);
          const int side = sides[rng.below(sides.size())];
          Door d;
          d.room = {rx0 + 0.8, ry0 + 0.8, rx1 - 0.8, ry1 - 0.8};
          if (side <= 1) {
            d.dx = rng.uniform(rx0 + 0.9, rx1 - 0.9);
            d.dy = side == 0 ? ry0 : ry1;
            const int cj = side == 0 ? j : j + 1;
            d.cx = d.dx;
            d.cy = ys[static_cast<std::size_t>(cj)];
            d.edge = hEdge[static_cast<std::size_t>(node(i, cj))];
            d.along = d.dx - xs[static_cast<std::size_t>(i)];
            f.doors.push_back({d.dx - kDoor / 2, d.dy - kWall, d.dx + kDoor / 2, d.dy + kWall});
          } else {
            d.dx = side == 2 ? rx0 : rx1;
            d.dy = rng.uniform(ry0 + 0.9, ry1 - 0.9);
            const int ci = side == 2 ? i : i + 1;
            d.cx = xs[static_cast<std::size_t>(ci)];
            d.cy = d.dy;
            d.edge = vEdge[static_cast<std::size_t>(node(ci, j))];
            d.along = d.dy - ys[static_cast<std::size_t>(j)];
            f.doors.push_back({d.dx - kWall, d.dy - kDoor / 2, d.dx + kWall, d.dy + kDoor / 2});
          }
          doors.push_back(d);
        }
      }
    }
  }

  // The route: corridor to corridor, never straight back, into about half of
  // the rooms passed (in through the door, two points inside, out again).
  int at = static_cast<int>(rng.below(static_cast<std::uint64_t>(nx) * static_cast<std::uint64_t>(ny)));
  int cameBy = -1;
  {
    const auto [x0, y0] = nodeXY(at);
    addPoint(f.route, x0, y0);
  }
  auto length = [&f] { return f.routeLength(); };
  while (length() < routeMetres) {
    std::vector<int> choices;
    for (int e : adjacent[static_cast<std::size_t>(at)]) {
      if (e != cameBy) choices.push_back(e);
    }
    const int e = choices[rng.below(choices.size())];
    const Edge& ed = edges[static_cast<std::size_t>(e)];
    const bool forward = ed.a == at;
    const int to = forward ? ed.b : ed.a;
    std::vector<const Door*> on;
    for (const Door& d : doors) {
      if (d.edge == e) on.push_back(&d);
    }
    std::sort(on.begin(), on.end(), [forward](const Door* p, const Door* q) {
      return forward ? p->along < q->along : p->along > q->along;
    });
    for (const Door* d : on) {
      if (rng.uniform() >= 0.5) continue;
      addPoint(f.route, d->cx, d->cy);
      addPoint(f.route, d->dx, d->dy);
      const Rect& r = d->room;
      addPoint(f.route, rng.uniform(r.x0, r.x1), rng.uniform(r.y0, r.y1));
      addPoint(f.route, rng.uniform(r.x0, r.x1), rng.uniform(r.y0, r.y1));
      addPoint(f.route, d->dx, d->dy);
      addPoint(f.route, d->cx, d->cy);
    }
    const auto [tx, ty] = nodeXY(to);
    addPoint(f.route, tx, ty);
    at = to;
    cameBy = e;
  }
  return f;
}

SimFloor makeHall(std::uint64_t seed, double routeMetres) {
  sim::Rng rng(seed, kStream);
  SimFloor f;
  f.kind = "hall";
  f.width = rng.uniform(35.0, 45.0);
  f.height = rng.uniform(25.0, 35.0);
  addOutline(f, 0.0, 0.0, f.width, f.height);
  const double m = 3.0;
  double x = rng.uniform(m, f.width - m);
  double y = rng.uniform(m, f.height - m);
  double heading = rng.uniform(-kPi, kPi);
  addPoint(f.route, x, y);
  while (f.routeLength() < routeMetres) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double h = heading + rng.uniform(-1.75, 1.75);
      const double d = rng.uniform(6.0, 15.0);
      const double nx = x + d * std::cos(h);
      const double ny = y + d * std::sin(h);
      if (nx < m || ny < m || nx > f.width - m || ny > f.height - m) {
        heading += 0.5;  // turn away from the wall until a leg fits
        continue;
      }
      x = nx;
      y = ny;
      heading = h;
      addPoint(f.route, x, y);
      break;
    }
  }
  return f;
}

}  // namespace

double SimFloor::routeLength() const {
  double s = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    s += std::hypot(route[i].x - route[i - 1].x, route[i].y - route[i - 1].y);
  }
  return s;
}

double SimFloor::startYawDeg() const {
  if (route.size() < 2) return 0.0;
  return std::atan2(route[1].y - route[0].y, route[1].x - route[0].x) * kRadToDeg;
}

std::vector<std::string> floorNames() { return {"office", "hall"}; }

SimFloor makeFloor(const std::string& kind, std::uint64_t seed, double routeMetres) {
  SimFloor f;
  if (kind == "office") {
    f = makeOffice(seed, routeMetres);
  } else if (kind == "hall") {
    f = makeHall(seed, routeMetres);
  } else {
    throw std::invalid_argument("unknown floor \"" + kind + "\" (known floors: office, hall)");
  }
  if (!f.route.empty()) {
    f.route.front().label = "start";
    f.route.back().label = "end";
  }
  return f;
}

bool inWall(const SimFloor& f, double x, double y) {
  for (const Rect& d : f.doors) {
    if (d.contains(x, y)) return false;
  }
  for (const Rect& w : f.walls) {
    if (w.contains(x, y)) return true;
  }
  return false;
}

PlanImage rasterize(const SimFloor& f, double metresPerPixel, double marginM) {
  if (!(metresPerPixel > 0.0)) {
    throw std::invalid_argument("rasterize: metres per pixel must be positive");
  }
  PlanImage img;
  img.width = static_cast<int>(std::ceil((f.width + 2.0 * marginM) / metresPerPixel));
  img.height = static_cast<int>(std::ceil((f.height + 2.0 * marginM) / metresPerPixel));
  img.frame.metresPerPixel = metresPerPixel;
  img.frame.originU = marginM / metresPerPixel;
  img.frame.originV = static_cast<double>(img.height) - marginM / metresPerPixel;
  img.frame.rotationDeg = 0.0;
  img.grey.assign(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height), 255);
  // Pixel (i, j) is a wall when its centre is; rectangles fill the pixel spans.
  auto fill = [&](const Rect& r, std::uint8_t value) {
    const Vec2 a = img.frame.toPixel(Vec2(r.x0, r.y1));  // top-left in the image
    const Vec2 b = img.frame.toPixel(Vec2(r.x1, r.y0));
    const int i0 = std::max(0, static_cast<int>(std::ceil(a.x() - 0.5)));
    const int i1 = std::min(img.width - 1, static_cast<int>(std::floor(b.x() - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(a.y() - 0.5)));
    const int j1 = std::min(img.height - 1, static_cast<int>(std::floor(b.y() - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        img.grey[static_cast<std::size_t>(j) * static_cast<std::size_t>(img.width) +
                 static_cast<std::size_t>(i)] = value;
      }
    }
  };
  for (const Rect& w : f.walls) fill(w, 0);
  for (const Rect& d : f.doors) fill(d, 255);
  return img;
}

}  // namespace footnav::map
