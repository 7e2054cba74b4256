// Compartment geometry: convex polyhedra in ship axes and the water body below a plane of
// any orientation (volume, centroid, inertia, free surface), with the inverse.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace seaflood::coupling {

// A convex polyhedron in ship axes (x forward from amidships, y to port, z up from the
// baseline; m). Each face lists vertex indices counter-clockwise seen from outside.
struct ConvexPolyhedron {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};

// The axis-aligned box between the opposite corners min and max (min < max on each axis).
ConvexPolyhedron make_box(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

// A convex polygon in the (y, z) plane, given in either orientation, extruded from x_aft to
// x_fore (x_aft < x_fore). The caller checks convexity (read_compartments does).
ConvexPolyhedron make_prism(double x_aft, double x_fore,
                            const std::vector<Eigen::Vector2d>& section_yz);

double volume(const ConvexPolyhedron& poly);  // m^3
// The axis-aligned box of the vertices (m, ship axes).
Eigen::AlignedBox3d bounding_box(const ConvexPolyhedron& poly);

// Outward unit normal of a face (Newell's method, exact for planar polygons).
Eigen::Vector3d face_normal(const ConvexPolyhedron& poly, const std::vector<int>& face);
// How far a point lies outside the polyhedron's face planes (<= 0 inside). For a point
// outside this is at most its distance to the body (equal off a face, less off an edge).
double outside_distance(const ConvexPolyhedron& poly, const Eigen::Vector3d& point);

// The part of a polyhedron below the plane up . p = level.
struct WaterBody {
  double volume = 0.0;                                 // m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // m, ship axes (zero when empty)
  double surface_area = 0.0;  // m^2, the cut (free-surface) polygon; 0 when full or empty
  Eigen::Vector3d surface_centroid = Eigen::Vector3d::Zero();
  // Second moment of the free-surface polygon about its centroid in tensor form,
  // integral of (|r|^2 I - r r^T) dA with r the in-plane offset, m^4. For an upright
  // rectangle L x B (x by y): (0, 0) = L B^3 / 12 (the i_T of the free-surface correction),
  // (1, 1) = B L^3 / 12, (2, 2) their sum.
  Eigen::Matrix3d surface_inertia = Eigen::Matrix3d::Zero();
  // The body's inertia tensor per unit density about its centroid, integral of
  // (|p|^2 I - p p^T) dV with p the offset from the centroid, m^5: times the density, the
  // frozen water's own moments of inertia. For a box L x B x H (x by y by z): (0, 0) =
  // L B H (B^2 + H^2) / 12, its roll inertia. Zero unless asked for (water_below's inertia).
  Eigen::Matrix3d volume_inertia = Eigen::Matrix3d::Zero();
};

// up: unit earth vertical in ship axes; level: height of the plane along up. The free
// surface is found from the clipped faces' cut edges (Green's theorem over the edges, no
// sorting) and the volume from tetrahedra on a reference point in the plane, so the cap
// adds nothing (divergence theorem). Exact for planes through vertices and edges; a plane
// at or above the top gives the whole body with no free surface, one at the bottom face
// an empty body whose free surface is that face.
// inertia: also the volume's inertia tensor (not needed by the hydrostatics and the
// quasi-static model, which call this in their inner loops).
WaterBody water_below(const ConvexPolyhedron& poly, const Eigen::Vector3d& up, double level,
                      bool inertia = false);

// The level at which water_below(poly, up, level).volume == volume, for 0 <= volume <=
// volume(poly) (clamped outside): bracketed by the vertex heights, then Newton with
// dV/dlevel = surface_area, falling back to bisection; relative tolerance 1e-13.
double level_for_volume(const ConvexPolyhedron& poly, const Eigen::Vector3d& up, double volume);

}  // namespace seaflood::coupling
