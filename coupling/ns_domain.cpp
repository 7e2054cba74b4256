// Compartments on the NS grid (see ns_domain.hpp).
#include "coupling/ns_domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/input_error.hpp"

namespace seaflood::coupling {

Eigen::VectorXd axis_nodes(double lo, double hi, std::vector<double> planes, double cell,
                           double min_gap, const AxisRefinement& refinement) {
  const bool refined = refinement.fine > 0.0 && refinement.fine < cell && !refinement.zones.empty();
  auto target = [&](double x) {
    if (!refined) return cell;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [from, to] : refinement.zones) {
      d = std::min(d, x < from ? from - x : x > to ? x - to : 0.0);
    }
    return std::min(cell, refinement.fine + (refinement.expansion - 1.0) * d);
  };
  planes.push_back(lo);
  planes.push_back(hi);
  std::sort(planes.begin(), planes.end());
  // Keep the planes inside [lo, hi], dropping any closer than the local gap to the one kept
  // before (the ends always kept: a plane near an end merges into it).
  std::vector<double> kept{lo};
  for (double p : planes) {
    if (p <= lo || p >= hi) continue;
    const double gap = min_gap * target(p) / cell;
    if (p - kept.back() >= gap && hi - p >= gap) kept.push_back(p);
  }
  kept.push_back(hi);
  std::vector<double> nodes{lo};
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const double a = kept[k - 1], length = kept[k] - a;
    if (!refined) {
      const int n = std::max(1, static_cast<int>(std::ceil(length / cell - 1e-9)));
      for (int c = 1; c <= n; ++c) nodes.push_back(a + length * c / n);
      continue;
    }
    // The number of target widths in the interval, I = integral of dx / target (trapezoids
    // on samples a twentieth of the fine width apart), rounded up to whole cells; the nodes
    // where the running integral reaches c I / n.
    const int m = std::max(64, static_cast<int>(std::ceil(20.0 * length / refinement.fine)));
    std::vector<double> running(static_cast<std::size_t>(m) + 1, 0.0);
    for (int s = 1; s <= m; ++s) {
      const double x0 = a + length * (s - 1) / m, x1 = a + length * s / m;
      running[s] = running[s - 1] + 0.5 * (x1 - x0) * (1.0 / target(x0) + 1.0 / target(x1));
    }
    const double total = running.back();
    const int n = std::max(1, static_cast<int>(std::ceil(total - 1e-6)));
    int s = 1;
    for (int c = 1; c < n; ++c) {
      const double want = total * c / n;
      while (running[s] < want) ++s;
      const double f = (want - running[s - 1]) / (running[s] - running[s - 1]);
      nodes.push_back(a + length * (s - 1 + f) / m);
    }
    nodes.push_back(kept[k]);
  }
  nodes.back() = hi;
  return Eigen::Map<const Eigen::VectorXd>(nodes.data(), static_cast<Eigen::Index>(nodes.size()));
}

namespace {

// The planes of a compartment's faces that lie on a grid plane (their normal within about
// 2.6 deg of an axis: a box's six, a prism's ends, its section's flat bottom and vertical
// sides), at the face's outermost vertex (a nearly flat face's extreme: the shell's, the
// keel's). Not the extremes of an inclined face: the tip of a bilge is no wall, and a node
// there only cut the cells beside it in two (the prr1-like double bottom's 13.44 m beside
// the shell's 13.86 m halved the cells where the hold breathes through its damage, and
// with them the Courant step; docs/validation/cfd-coupling.md).
void add_wall_planes(const ConvexPolyhedron& shape, std::array<std::vector<double>, 3>& planes) {
  constexpr double kAligned = 0.999;  // |n_a| of a face taken as normal to axis a
  for (const auto& face : shape.faces) {
    const Eigen::Vector3d n = face_normal(shape, face);
    for (int a = 0; a < 3; ++a) {
      if (std::abs(n[a]) < kAligned) continue;
      double outer = n[a] > 0 ? -std::numeric_limits<double>::infinity()
                              : std::numeric_limits<double>::infinity();
      for (int v : face) {
        const double x = shape.vertices[static_cast<std::size_t>(v)][a];
        outer = n[a] > 0 ? std::max(outer, x) : std::min(outer, x);
      }
      planes[a].push_back(outer);
    }
  }
}

// The in-plane axes of an opening: its width along the first, its height along the second.
std::array<int, 2> in_plane_axes(const Opening& o) {
  if (o.kind == OpeningKind::kVertical) return {o.normal_axis == 0 ? 1 : 0, 2};
  return {0, 1};
}

// Whether the face centre c (on a plane normal to `axis`) lies inside the opening's extent:
// a vertical opening spans width along the horizontal axis of its wall and height along z;
// a horizontal one width along x and height along y; a circle its diameter.
// in_plane: the distance along the normal does not count (an opening to the sea through a
// staircase shell: its faces normal to the opening wherever the steps are).
bool opening_covers(const Opening& o, int axis, const Eigen::Vector3d& c, double half_cell,
                    bool in_plane = false) {
  if (axis != o.normal_axis) return false;
  if (!in_plane && std::abs(c[o.normal_axis] - o.centre[o.normal_axis]) > half_cell) return false;
  const auto [u, v] = in_plane_axes(o);
  const double du = c[u] - o.centre[u], dv = c[v] - o.centre[v];
  if (o.circular) {
    const double r = 0.5 * o.width;
    return du * du + dv * dv <= r * r;
  }
  return std::abs(du) <= 0.5 * o.width && std::abs(dv) <= 0.5 * o.height;
}

// Area of the disc x^2 + y^2 <= r^2 inside the rectangle [x0, x1] x [y0, y1]: the integral
// over x of the chord between max(y0, -s) and min(y1, s), s = sqrt(r^2 - x^2), split where
// s crosses |y0| and |y1| so that each piece is a constant or +-s, whose antiderivative is
// (x s + r^2 asin(x / r)) / 2.
double disc_in_rectangle(double r, double x0, double x1, double y0, double y1) {
  x0 = std::max(x0, -r);
  x1 = std::min(x1, r);
  if (!(x1 > x0) || !(y1 > y0)) return 0.0;
  auto s = [r](double x) { return std::sqrt(std::max(0.0, r * r - x * x)); };
  auto s_integral = [r, &s](double x) {
    return 0.5 * (x * s(x) + r * r * std::asin(std::clamp(x / r, -1.0, 1.0)));
  };
  std::vector<double> cuts{x0, x1};
  for (double y : {y0, y1}) {
    if (std::abs(y) < r) {
      const double x = std::sqrt(r * r - y * y);
      for (double c : {-x, x})
        if (c > x0 && c < x1) cuts.push_back(c);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double area = 0.0;
  for (std::size_t n = 0; n + 1 < cuts.size(); ++n) {
    const double a = cuts[n], b = cuts[n + 1];
    if (!(b > a)) continue;
    const double m = 0.5 * (a + b), sm = s(m);
    const bool top_is_s = sm < y1;
    const bool bottom_is_s = -sm > y0;
    if ((top_is_s ? sm : y1) <= (bottom_is_s ? -sm : y0)) continue;  // no chord on this piece
    const double top = top_is_s ? s_integral(b) - s_integral(a) : y1 * (b - a);
    const double bottom = bottom_is_s ? -(s_integral(b) - s_integral(a)) : y0 * (b - a);
    area += top - bottom;
  }
  return area;
}

// The share of a face's area (the face normal to `axis` at ijk) that the opening covers, in
// the opening's plane; 0 when the face is not in its plane (beyond half a cell along the
// normal, unless in_plane: a shell's staircase, as opening_covers).
double opening_share(const Opening& o, const ns::RectilinearGrid& g, int axis,
                     const std::array<int, 3>& ijk, double half_cell, bool in_plane) {
  if (axis != o.normal_axis) return 0.0;
  if (!in_plane && std::abs(g.nodes(axis)[ijk[axis]] - o.centre[axis]) > half_cell) return 0.0;
  const auto [u, v] = in_plane_axes(o);
  const double u0 = g.nodes(u)[ijk[u]] - o.centre[u], u1 = g.nodes(u)[ijk[u] + 1] - o.centre[u];
  const double v0 = g.nodes(v)[ijk[v]] - o.centre[v], v1 = g.nodes(v)[ijk[v] + 1] - o.centre[v];
  const double face = (u1 - u0) * (v1 - v0);
  double covered;
  if (o.circular) {
    covered = disc_in_rectangle(0.5 * o.width, u0, u1, v0, v1);
  } else {
    auto overlap = [](double a0, double a1, double half) {
      return std::max(0.0, std::min(a1, half) - std::max(a0, -half));
    };
    covered = overlap(u0, u1, 0.5 * o.width) * overlap(v0, v1, 0.5 * o.height);
  }
  // Edges on a node, to rounding: a whole face or none, never a sliver.
  const double share = covered / face;
  return share < 1e-9 ? 0.0 : share > 1.0 - 1e-9 ? 1.0 : share;
}

// Even-odd rule on a closed polygon.
bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    if ((poly[a].y() > p.y()) != (poly[b].y() > p.y()) &&
        p.x() < (poly[b].x() - poly[a].x()) * (p.y() - poly[a].y()) / (poly[b].y() - poly[a].y()) +
                    poly[a].x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

bool inside_hull(const seakeeping::Hull& hull, const Eigen::Vector3d& point) {
  if (hull.stations.empty()) return false;
  if (point.x() < hull.stations.front().x || point.x() > hull.stations.back().x) return false;
  const seakeeping::Station* nearest = &hull.stations.front();
  for (const auto& st : hull.stations) {
    if (std::abs(st.x - point.x()) < std::abs(nearest->x - point.x())) nearest = &st;
  }
  return inside_polygon(nearest->points, Eigen::Vector2d(point.y(), point.z()));
}

NsDomain build_ns_domain(const Compartments& compartments, const NsDomainOptions& options) {
  if (!(options.cell > 0.0)) throw std::invalid_argument("NS domain: the cell size must be > 0");
  const std::string file = compartments.file.string();
  std::vector<int> included;
  if (options.compartments.empty()) {
    for (std::size_t c = 0; c < compartments.compartments.size(); ++c)
      included.push_back(static_cast<int>(c));
  } else {
    for (const auto& name : options.compartments) {
      const int c = compartments.index_of(name);
      if (c < 0) throw core::InputError(file, 0, name, "no compartment of this name in the file");
      included.push_back(c);
    }
  }

  // Bounding box and the wall planes of the included compartments.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  std::array<std::vector<double>, 3> planes;
  for (int c : included) {
    const ConvexPolyhedron& shape = compartments.compartments[c].shape;
    const Eigen::AlignedBox3d box = bounding_box(shape);
    lo = lo.cwiseMin(box.min());
    hi = hi.cwiseMax(box.max());
    add_wall_planes(shape, planes);
  }
  if (options.sea) {
    lo = lo.cwiseMin(options.sea->min);
    hi = hi.cwiseMax(options.sea->max);
    for (int a = 0; a < 3; ++a) {
      planes[a].push_back(options.sea->min[a]);
      planes[a].push_back(options.sea->max[a]);
    }
  }
  // Local refinement: the open openings of the domain (internal ones between included
  // compartments, those to the sea when there is a sea box) on nodes and fine cells.
  std::array<AxisRefinement, 3> refine;
  if (options.opening_cell > 0.0 && options.opening_cell < options.cell) {
    if (!(options.expansion > 1.0 && options.expansion <= 2.0)) {
      throw std::invalid_argument("NS domain: the expansion ratio must be in (1, 2]");
    }
    for (auto& r : refine) {
      r.fine = options.opening_cell;
      r.expansion = options.expansion;
    }
    auto in_domain = [&](int c) {
      return c < 0 ? options.sea.has_value() : std::count(included.begin(), included.end(), c) > 0;
    };
    for (const Opening& op : compartments.openings) {
      if (!op.open || !in_domain(op.compartment[0]) || !in_domain(op.compartment[1])) continue;
      // A fine cell on each side of the opening's plate (a zone of zero width would leave
      // the cells beside it a tenth wider: they average the growing target).
      const double n = op.centre[op.normal_axis], f = options.opening_cell;
      refine[op.normal_axis].zones.emplace_back(n - f, n + f);
      const auto [u, v] = in_plane_axes(op);
      const double half[2] = {0.5 * op.width, 0.5 * (op.circular ? op.width : op.height)};
      const int axes[2] = {u, v};
      for (int q = 0; q < 2; ++q) {
        const double from = op.centre[axes[q]] - half[q], to = op.centre[axes[q]] + half[q];
        refine[axes[q]].zones.emplace_back(from, to);
        planes[axes[q]].push_back(from);
        planes[axes[q]].push_back(to);
      }
    }
    if (options.refine_level_z) {
      const double z = *options.refine_level_z, f = options.opening_cell;
      refine[2].zones.emplace_back(z - f, z + f);
    }
  }
  const double gap = options.merge_fraction * options.cell;
  NsDomain d(
      ns::RectilinearGrid(axis_nodes(lo.x(), hi.x(), planes[0], options.cell, gap, refine[0]),
                          axis_nodes(lo.y(), hi.y(), planes[1], options.cell, gap, refine[1]),
                          axis_nodes(lo.z(), hi.z(), planes[2], options.cell, gap, refine[2])));
  d.included = included;
  ns::RectilinearGrid& g = d.grid;

  // Each cell belongs to the compartment that holds its centre (walls shared by two
  // compartments pass through no centre: they lie on grid planes or between centres).
  d.cell_compartment.assign(static_cast<std::size_t>(g.cell_count()), -1);
  d.grid_volume.assign(included.size(), 0.0);
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < g.cells(1); ++j)
      for (int i = 0; i < g.cells(0); ++i) {
        const int cell = g.cell_index(i, j, k);
        const Eigen::Vector3d centre = g.cell_centre(i, j, k);
        for (std::size_t n = 0; n < included.size(); ++n) {
          if (outside_distance(compartments.compartments[included[n]].shape, centre) <= 0.0) {
            d.cell_compartment[cell] = included[n];
            d.grid_volume[n] += g.cell_volume(i, j, k);
            break;
          }
        }
        if (d.cell_compartment[cell] >= 0) continue;
        const bool in_sea_box = options.sea && (centre.array() >= options.sea->min.array()).all() &&
                                (centre.array() <= options.sea->max.array()).all();
        bool in_other_compartment = false;  // (one left out of the domain: not sea either)
        for (const auto& c : compartments.compartments)
          if (in_sea_box && outside_distance(c.shape, centre) <= 0.0) in_other_compartment = true;
        // The damaged zone: inside the footprint of an open opening to the sea of a domain
        // compartment the hull's structure is gone (a coarse grid's staircase may put a
        // layer of cells between a compartment's side and the shell there).
        bool damaged = false;
        for (const auto& o : compartments.openings) {
          if (!o.open || !o.to_sea()) continue;
          const int inside = o.compartment[0] >= 0 ? o.compartment[0] : o.compartment[1];
          if (std::count(included.begin(), included.end(), inside) == 0) continue;
          if (opening_covers(o, o.normal_axis, centre, 0.0, true)) damaged = true;
        }
        if (in_sea_box && !in_other_compartment &&
            (damaged || options.hull == nullptr || !inside_hull(*options.hull, centre))) {
          d.cell_compartment[cell] = NsDomain::kSea;
          d.has_sea = true;
        } else {
          g.set_solid(i, j, k);
        }
      }
  if (options.sea && !d.has_sea) {
    throw std::invalid_argument(
        "NS domain: the sea box holds no cell outside the hull and the "
        "compartments");
  }
  // Walls (no-slip: the ship's structure) except the open sides where the sea reaches the
  // domain's boundary (hydrostatic on x and y, the
  // atmosphere on top), and on those sides the faces of compartment cells blocked.
  d.boundaries.kind.fill(ns::BoundaryKind::kNoSlipWall);
  for (int side = 0; side < 6; ++side) {
    if (side == 4) continue;  // the bottom stays a wall
    const int axis = side / 2;
    const bool upper = side % 2 == 1;
    bool sea_reaches = false;
    std::array<int, 3> ijk{};
    ijk[axis] = upper ? g.cells(axis) - 1 : 0;
    const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
    for (ijk[b2] = 0; ijk[b2] < g.cells(b2); ++ijk[b2])
      for (ijk[b1] = 0; ijk[b1] < g.cells(b1); ++ijk[b1])
        if (d.cell_compartment[g.cell_index(ijk[0], ijk[1], ijk[2])] == NsDomain::kSea)
          sea_reaches = true;
    if (!sea_reaches) continue;
    d.boundaries.kind[side] =
        axis == 2 ? ns::BoundaryKind::kAtmosphere : ns::BoundaryKind::kHydrostatic;
    for (ijk[b2] = 0; ijk[b2] < g.cells(b2); ++ijk[b2])
      for (ijk[b1] = 0; ijk[b1] < g.cells(b1); ++ijk[b1]) {
        if (d.cell_compartment[g.cell_index(ijk[0], ijk[1], ijk[2])] < 0) continue;
        std::array<int, 3> f = ijk;
        if (upper) ++f[axis];
        g.set_blocked_face(axis, f[0], f[1], f[2]);
      }
  }
  for (std::size_t n = 0; n < included.size(); ++n) {
    if (d.grid_volume[n] == 0.0) {
      const auto& name = compartments.compartments[included[n]].name;
      throw core::InputError(file, 0, name,
                             "the compartment holds no cell centre of the NS grid at cell " +
                                 std::to_string(options.cell) + " m: refine the grid");
    }
  }

  // Plates between compartments, and the internal openings through them.
  std::vector<int> opening_slot(compartments.openings.size(), -1);
  for (std::size_t o = 0; o < compartments.openings.size(); ++o) {
    const Opening& op = compartments.openings[o];
    if (!op.open) continue;
    auto in = [&](int c) {
      return c < 0 ? d.has_sea : std::count(included.begin(), included.end(), c) > 0;
    };
    if (!in(op.compartment[0]) || !in(op.compartment[1])) continue;
    opening_slot[o] = static_cast<int>(d.openings.size());
    d.openings.push_back({static_cast<int>(o), op.normal_axis, {}, 0.0});
  }
  for (int axis = 0; axis < 3; ++axis) {
    const auto dims = g.face_dims(axis);
    const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          std::array<int, 3> ijk{i, j, k};
          if (ijk[axis] == 0 || ijk[axis] == g.cells(axis)) continue;
          std::array<int, 3> below = ijk;
          --below[axis];
          const int lower = d.cell_compartment[g.cell_index(below[0], below[1], below[2])];
          const int upper = d.cell_compartment[g.cell_index(i, j, k)];
          if (lower == NsDomain::kSolid || upper == NsDomain::kSolid || lower == upper) continue;
          Eigen::Vector3d centre;
          centre[axis] = g.nodes(axis)[ijk[axis]];
          centre[b1] = g.centres(b1)[ijk[b1]];
          centre[b2] = g.centres(b2)[ijk[b2]];
          const double half_cell =
              0.5 * std::max(g.widths(axis)[below[axis]], g.widths(axis)[ijk[axis]]);
          // The openings joining the two spaces, and the share of the face each covers:
          // whole (its centre inside the opening) or, with partly_open_faces, the
          // overlap of the face with the opening's rectangle or circle.
          int owner = -1;
          double owner_share = 0.0, share = 0.0;
          for (std::size_t o = 0; o < compartments.openings.size(); ++o) {
            if (opening_slot[o] < 0) continue;
            const Opening& op = compartments.openings[o];
            // (the sea is -1 in an Opening, kSea here)
            auto space = [](int c) { return c == NsDomain::kSea ? -1 : c; };
            const bool joins =
                (op.compartment[0] == space(lower) && op.compartment[1] == space(upper)) ||
                (op.compartment[0] == space(upper) && op.compartment[1] == space(lower));
            if (!joins) continue;
            const double s_o =
                options.partly_open_faces
                    ? opening_share(op, g, axis, ijk, half_cell, op.to_sea())
                    : (opening_covers(op, axis, centre, half_cell, op.to_sea()) ? 1.0 : 0.0);
            if (s_o > owner_share) {
              owner = static_cast<int>(o);
              owner_share = s_o;
            }
            share += s_o;
            if (!options.partly_open_faces && owner >= 0) break;  // the first covering one
          }
          share = std::min(share, 1.0);
          if (owner < 0) {
            g.set_blocked_face(axis, i, j, k);
            continue;
          }
          // The face, its flow and its open area go to the opening covering most of it.
          auto& of = d.openings[static_cast<std::size_t>(opening_slot[owner])];
          of.faces.push_back(g.face_index(axis, i, j, k));
          of.area += share * g.widths(b1)[ijk[b1]] * g.widths(b2)[ijk[b2]];
          if (share < 1.0) g.set_open_fraction(axis, i, j, k, share);
        }
  }
  for (const auto& of : d.openings) {
    if (of.faces.empty()) {
      const Opening& op = compartments.openings[static_cast<std::size_t>(of.opening)];
      throw core::InputError(
          file, 0, op.name,
          "the opening covers no face between " + op.connects[0] + " and " + op.connects[1] +
              " on the NS grid at cell " + std::to_string(options.cell) +
              (options.partly_open_faces ? " m (is it on their common wall?)"
                                         : " m (is it on their common wall? is it smaller than a "
                                           "cell? opening_faces = \"partly_open\" opens a share "
                                           "of a face)"));
    }
  }
  return d;
}

}  // namespace seaflood::coupling
