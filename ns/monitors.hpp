// Monitors of the NS solution: water height on a vertical line, pressure at a point,
// pressure force and moment on a set of wall faces, flow through an open side, water
// volume and centroid, and the surge front.
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/face_topology.hpp"
#include "ns/grid.hpp"
#include "ns/hydrostatic_side.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace seaflood::ns {

// Integral of alpha dz over the column of cells containing (x, y) (solid cells count as
// dry). Throws std::invalid_argument when (x, y) lies outside the grid.
double water_height(const RectilinearGrid& grid, const Eigen::VectorXd& alpha, double x, double y);

// Pressure at a point by (bi/tri)linear interpolation between cell centres, held constant
// between the outermost centres and the boundary. Throws std::invalid_argument outside.
double pressure_at(const RectilinearGrid& grid, const Eigen::VectorXd& pressure,
                   const Eigen::Vector3d& point);

// Pressure force sum p A n on the boundary faces of `side` whose centres lie in the box
// [lower, upper], n the outward normal of the fluid (the force the fluid puts on the
// wall), p the adjacent cell-centre pressure. Viscous stress is not included.
Eigen::Vector3d wall_pressure_force(const RectilinearGrid& grid, const Eigen::VectorXd& pressure,
                                    Side side, const Eigen::Vector3d& lower,
                                    const Eigen::Vector3d& upper);

// Pressure load on a set of wall faces: every wall face (domain walls and the faces between
// fluid and solid cells, and plates: blocked faces, loaded from both sides) whose centre lies in
// the box [lower, upper], on the domain side `side` only when side >= 0 (a Side as int). Force F =
// sum p_w A n over the faces, n the normal out of the fluid (the force of the fluid on the wall;
// thesis Eq. 6.22 without the viscous stress), and moment M = sum (r_f - about) x p_w A n
// (Eq. 6.23), r_f the face centre. The wall pressure p_w is the fluid cell's centre pressure
// carried over the half cell to the wall by the wall-normal momentum balance with u_n = 0 on the
// wall, dp/dn = rho (a . n): p_w = p_c + rho_c (a . n) w / 2, a the uniform external acceleration
// (gravity less the frame's translation acceleration, Eq. E.4; the rotational terms are left out).
// That makes a floor's load rho g h A, not rho g (h - dz/2) A. In 2-D the slab's y faces carry no
// load (they are the symmetry planes of the x-z flow).
struct WallLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N (per metre of y in 2-D)
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m
};
// With `wetted_by` given, only the fluid cells c with (*wetted_by)[c] != 0 load the faces
// (a ship's compartments, not the sea outside its shell), and the interior faces between
// those cells and the other fluid cells load too, from the wetted side, as a wall: a
// compartment's damage opening to the sea. The intact hull's buoyancy, which strip theory
// gives, includes the opening's area, so the floodwater's load on the ship (Eqs. 6.22-6.23
// over the whole S_C) is the pressure on the opening as well; without it the prr1-like's
// floodwater heeled it with 60% more moment than its weight at its centroid gives.
WallLoad wall_load(const RectilinearGrid& grid, const FaceTopology& faces,
                   const Eigen::VectorXd& pressure, const Eigen::VectorXd& density,
                   const Eigen::Vector3d& acceleration, const Eigen::Vector3d& lower,
                   const Eigen::Vector3d& upper, int side, const Eigen::Vector3d& about,
                   const std::vector<std::uint8_t>* wetted_by = nullptr);

// Flow into the domain through the open faces of `side` whose centres lie in the box
// [lower, upper]: the volume flow sum u_f A_f (sign: positive inwards) and the water volume
// flow, each face's flux times the alpha that the volume-fraction transport gives it (the
// inside cell's on outflow, the outside's from `open` on inflow). With the velocity and
// alpha at the start of a step, water_flow times dt is the water the step lets in.
// With `passed` (Solver::passed_water), also the water the transport itself moved through
// the faces since the solver's start (or what a restore gave it), with the same sign: exact,
// where the flows above are estimates.
struct OpenSideFlow {
  double volume = 0.0;        // m^3/s
  double water = 0.0;         // m^3/s
  double passed_water = 0.0;  // m^3
};
OpenSideFlow open_side_flow(const RectilinearGrid& grid, const FaceTopology& faces,
                            const std::array<Eigen::VectorXd, 3>& velocity,
                            const Eigen::VectorXd& alpha, const OpenBoundaryValues& open, Side side,
                            const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                            const std::array<Eigen::VectorXd, 3>* passed = nullptr);

struct WaterInventory {
  double volume = 0.0;  // m^3 (per metre of y in 2-D if the y extent is 1 m)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};
WaterInventory water_inventory(const RectilinearGrid& grid, const Eigen::VectorXd& alpha);
// The same over the fluid cells whose centres lie in the box [lower, upper] (a compartment).
WaterInventory water_inventory(const RectilinearGrid& grid, const Eigen::VectorXd& alpha,
                               const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);

// Flow through a grid plane inside the domain (an opening in a deck or bulkhead): the faces
// normal to `axis` on the node plane nearest `at`, whose centres lie in the box [lower,
// upper] and that join two fluid cells (kInterior); sign: positive along +axis. The volume
// flow is sum u_f A_f; the water flow weights each face's flux with its donor (upwind)
// cell's alpha, an estimate: CICSAM's face alpha is bounded by, but not equal to, the
// donor's (Ubbink 1997), so the water flow is exact only where the face is all water or all
// air, as in a submerged opening.
OpenSideFlow section_flow(const RectilinearGrid& grid, const FaceTopology& faces,
                          const std::array<Eigen::VectorXd, 3>& velocity,
                          const Eigen::VectorXd& alpha, int axis, double at,
                          const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                          const std::array<Eigen::VectorXd, 3>* passed = nullptr);
// The node index of that plane (the node nearest `at` on `axis`).
int nearest_node(const RectilinearGrid& grid, int axis, double at);

// The foremost wetted point on the floor (cell row k = 0, j = 0) in +x: the right face of
// the last cell with alpha > 0.5 plus the alpha-weighted width of the cell after it.
double surge_front(const RectilinearGrid& grid, const Eigen::VectorXd& alpha);

}  // namespace seaflood::ns
