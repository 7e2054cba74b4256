#include "coupling/compartment_geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace seaflood::coupling {

namespace {

// Sums of the tetrahedra (r, p0, p_{k-1}, p_k) over a fan of each clipped face, with the
// points taken relative to the reference point r: 6 V, 6 V times 4 x the centroid, and
// 120 times the second moment, the integral of q q^T dV (for a tetrahedron on the origin with
// vertices a, b, c and signed volume V: (V / 20) (a a^T + b b^T + c c^T + s s^T), s = a + b + c).
struct VolumeSums {
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

// Streams the vertices of one (clipped, hence convex) face polygon into its fan.
class FaceFan {
 public:
  FaceFan(VolumeSums& sums, const Eigen::Vector3d& r, bool second = false)
      : sums_(sums), r_(r), second_(second) {}
  void add(const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - r_;
    if (count_ == 0) {
      first_ = q;
    } else if (count_ >= 2) {
      const double d = first_.dot(previous_.cross(q));
      sums_.six_volume += d;
      const Eigen::Vector3d sum = first_ + previous_ + q;
      sums_.moment += d * sum;
      if (second_) {
        sums_.second += d * (first_ * first_.transpose() + previous_ * previous_.transpose() +
                             q * q.transpose() + sum * sum.transpose());
      }
    }
    previous_ = q;
    ++count_;
  }

 private:
  VolumeSums& sums_;
  const Eigen::Vector3d& r_;
  bool second_;
  Eigen::Vector3d first_ = Eigen::Vector3d::Zero(), previous_ = Eigen::Vector3d::Zero();
  int count_ = 0;
};

// Green's-theorem sums over the directed edges of the free-surface polygon in the in-plane
// coordinates (u, v) about the reference point (e.g. Steger 1996, "On the calculation of
// arbitrary moments of polygons"): c = u0 v1 - u1 v0 per edge.
struct SurfaceSums {
  double two_area = 0.0, su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  void add(double u0, double v0, double u1, double v1) {
    const double c = u0 * v1 - u1 * v0;
    two_area += c;
    su += (u0 + u1) * c;
    sv += (v0 + v1) * c;
    suu += c * (u0 * u0 + u0 * u1 + u1 * u1);
    svv += c * (v0 * v0 + v0 * v1 + v1 * v1);
    suv += c * (u0 * v1 + 2.0 * u0 * v0 + 2.0 * u1 * v1 + u1 * v0);
  }
};

// The point where the edge from a (h_a <= 0, kept) to b (h_b > 0) meets the plane. Always
// called with the kept end first, so both faces that share an edge get the same point.
Eigen::Vector3d cut(const Eigen::Vector3d& a, double ha, const Eigen::Vector3d& b, double hb) {
  return a + (ha / (ha - hb)) * (b - a);
}

Eigen::Vector3d vertex_mean(const ConvexPolyhedron& poly) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : poly.vertices) mean += v;
  return mean / static_cast<double>(poly.vertices.size());
}

// Volume sums of the whole polyhedron about r.
VolumeSums whole_body(const ConvexPolyhedron& poly, const Eigen::Vector3d& r, bool second = false) {
  VolumeSums sums;
  for (const auto& face : poly.faces) {
    FaceFan fan(sums, r, second);
    for (int k : face) fan.add(poly.vertices[k]);
  }
  return sums;
}

// The inertia tensor of the volume about its centroid per unit density, integral of
// (|p|^2 I - p p^T) dV with p from the centroid (m^5), from the sums about r.
Eigen::Matrix3d volume_inertia(const VolumeSums& sums) {
  if (!(sums.six_volume > 0.0)) return Eigen::Matrix3d::Zero();
  const double v = sums.six_volume / 6.0;
  const Eigen::Vector3d d = sums.moment / (4.0 * sums.six_volume);  // centroid from r
  const Eigen::Matrix3d s = sums.second / 120.0 - v * d * d.transpose();
  return s.trace() * Eigen::Matrix3d::Identity() - s;
}

}  // namespace

ConvexPolyhedron make_prism(double x_aft, double x_fore,
                            const std::vector<Eigen::Vector2d>& section_yz) {
  const int n = static_cast<int>(section_yz.size());
  // Shoelace area in (y, z): positive = counter-clockwise seen from +x (y right, z up).
  double two_area = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& a = section_yz[i];
    const auto& b = section_yz[(i + 1) % n];
    two_area += a.x() * b.y() - b.x() * a.y();
  }
  std::vector<Eigen::Vector2d> s = section_yz;
  if (two_area < 0.0) std::reverse(s.begin(), s.end());

  ConvexPolyhedron p;
  p.vertices.reserve(2 * n);
  for (const auto& q : s) p.vertices.emplace_back(x_aft, q.x(), q.y());
  for (const auto& q : s) p.vertices.emplace_back(x_fore, q.x(), q.y());
  std::vector<int> aft, fore;
  for (int i = 0; i < n; ++i) {
    fore.push_back(n + i);     // counter-clockwise seen from +x, i.e. from outside
    aft.push_back(n - 1 - i);  // reversed: seen from -x
  }
  p.faces.push_back(aft);
  p.faces.push_back(fore);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // Outward normal (0, dz, -dy) L for the counter-clockwise edge (dy, dz).
    p.faces.push_back({i, j, n + j, n + i});
  }
  return p;
}

ConvexPolyhedron make_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  return make_prism(
      min.x(), max.x(),
      {{min.y(), min.z()}, {max.y(), min.z()}, {max.y(), max.z()}, {min.y(), max.z()}});
}

double volume(const ConvexPolyhedron& poly) {
  if (poly.vertices.empty()) return 0.0;
  return whole_body(poly, vertex_mean(poly)).six_volume / 6.0;
}

WaterBody water_below(const ConvexPolyhedron& poly, const Eigen::Vector3d& up, double level,
                      bool inertia) {
  WaterBody w;
  if (poly.vertices.empty()) return w;
  double hmin = std::numeric_limits<double>::infinity();
  double hmax = -hmin;
  for (const auto& v : poly.vertices) {
    const double h = up.dot(v) - level;
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
  }
  if (hmin > 0.0) return w;  // the plane is below everything
  const Eigen::Vector3d mean = vertex_mean(poly);

  if (hmax <= 0.0) {  // the plane is at or above everything: the whole body, no surface
    const auto sums = whole_body(poly, mean, inertia);
    w.volume = sums.six_volume / 6.0;
    if (w.volume > 0.0) w.centroid = mean + sums.moment / (4.0 * sums.six_volume);
    if (inertia) w.volume_inertia = volume_inertia(sums);
    return w;
  }

  // Reference point in the plane: the free-surface cap then adds no volume or moment.
  const Eigen::Vector3d r = mean - (up.dot(mean) - level) * up;
  // In-plane axes: e1 along the ship's x where possible, e2 = up x e1 (right-handed).
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - up.x() * up;
  if (e1.squaredNorm() < 0.25) e1 = Eigen::Vector3d::UnitY() - up.y() * up;
  e1.normalize();
  const Eigen::Vector3d e2 = up.cross(e1);

  VolumeSums vol;
  SurfaceSums surf;
  for (const auto& face : poly.faces) {
    // Sutherland-Hodgman against h <= 0, streamed into the fan. The face's boundary leaves
    // the water at `exit` and comes back at `entry`; the cap, traversed the other way,
    // has the edge entry -> exit (counter-clockwise seen from above).
    FaceFan fan(vol, r, inertia);
    Eigen::Vector3d entry = Eigen::Vector3d::Zero(), exit = Eigen::Vector3d::Zero();
    bool has_entry = false, has_exit = false;
    const int n = static_cast<int>(face.size());
    const Eigen::Vector3d* s = &poly.vertices[face[n - 1]];
    double hs = up.dot(*s) - level;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d* e = &poly.vertices[face[k]];
      const double he = up.dot(*e) - level;
      if (he <= 0.0) {
        if (hs > 0.0) {
          entry = cut(*e, he, *s, hs);
          has_entry = true;
          fan.add(entry);
        }
        fan.add(*e);
      } else if (hs <= 0.0) {
        exit = cut(*s, hs, *e, he);
        has_exit = true;
        fan.add(exit);
      }
      s = e;
      hs = he;
    }
    if (has_entry && has_exit) {
      const Eigen::Vector3d a = entry - r, b = exit - r;
      surf.add(a.dot(e1), a.dot(e2), b.dot(e1), b.dot(e2));
    }
  }

  w.volume = std::max(0.0, vol.six_volume / 6.0);
  if (vol.six_volume > 0.0) w.centroid = r + vol.moment / (4.0 * vol.six_volume);
  if (inertia) w.volume_inertia = volume_inertia(vol);
  const double area = 0.5 * surf.two_area;
  if (area > 0.0) {
    w.surface_area = area;
    const double cu = surf.su / (3.0 * surf.two_area);
    const double cv = surf.sv / (3.0 * surf.two_area);
    w.surface_centroid = r + cu * e1 + cv * e2;
    const double juu = surf.suu / 12.0 - area * cu * cu;  // integral of u^2 about the centroid
    const double jvv = surf.svv / 12.0 - area * cv * cv;
    const double juv = surf.suv / 24.0 - area * cu * cv;
    w.surface_inertia = (juu + jvv) * Eigen::Matrix3d::Identity() -
                        (juu * e1 * e1.transpose() + jvv * e2 * e2.transpose() +
                         juv * (e1 * e2.transpose() + e2 * e1.transpose()));
  } else {
    w.surface_centroid = r;
  }
  return w;
}

double level_for_volume(const ConvexPolyhedron& poly, const Eigen::Vector3d& up, double volume) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& v : poly.vertices) {
    lo = std::min(lo, up.dot(v));
    hi = std::max(hi, up.dot(v));
  }
  if (poly.vertices.empty()) return 0.0;
  const double total = coupling::volume(poly);
  if (!(volume > 0.0)) return lo;
  if (volume >= total) return hi;

  // f(level) = V(level) - volume is continuous and increasing, f(lo) < 0 < f(hi), and
  // f' = surface_area. Newton from the linear guess, kept inside the bracket; a step that
  // leaves it, or one that did not halve |f|, is replaced by bisection.
  const double tol = 1e-13 * total;
  const double width = hi - lo;
  double level = lo + width * (volume / total);
  double previous_f = 0.0;
  for (int it = 0; it < 200; ++it) {
    const auto w = water_below(poly, up, level);
    const double f = w.volume - volume;
    if (std::abs(f) <= tol) return level;
    if (f < 0.0) {
      lo = level;
    } else {
      hi = level;
    }
    if (hi - lo <= 1e-15 * width) return 0.5 * (lo + hi);
    double next = 0.5 * (lo + hi);
    if (w.surface_area > 0.0 && (it == 0 || std::abs(f) <= 0.5 * std::abs(previous_f))) {
      const double newton = level - f / w.surface_area;
      if (newton > lo && newton < hi) next = newton;
    }
    previous_f = f;
    level = next;
  }
  return level;
}

// Outward unit normal of a face (Newell's method, exact for planar polygons).
Eigen::Vector3d face_normal(const ConvexPolyhedron& p, const std::vector<int>& face) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const int m = static_cast<int>(face.size());
  for (int k = 0; k < m; ++k) {
    const auto& a = p.vertices[face[k]];
    const auto& b = p.vertices[face[(k + 1) % m]];
    n += a.cross(b);
  }
  return n.normalized();
}

// How far p lies outside the polyhedron's face planes (<= 0 inside). For a point outside
// this is at most its distance to the body (equal off a face, less off an edge or corner).
double outside_distance(const ConvexPolyhedron& p, const Eigen::Vector3d& point) {
  double d = -std::numeric_limits<double>::infinity();
  for (const auto& face : p.faces) {
    d = std::max(d, face_normal(p, face).dot(point - p.vertices[face[0]]));
  }
  return d;
}

Eigen::AlignedBox3d bounding_box(const ConvexPolyhedron& poly) {
  Eigen::AlignedBox3d box;
  for (const auto& v : poly.vertices) box.extend(v);
  return box;
}

}  // namespace seaflood::coupling
