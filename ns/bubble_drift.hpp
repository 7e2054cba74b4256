// Relative motion of water and air in mixed cells (entrained bubbles rising, spray falling):
// a drift flux of the volume fraction along the apparent gravity, so that a mixture separates.
#pragma once

#include "ns/face_topology.hpp"
#include "ns/grid.hpp"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace seaflood::ns {

// Why: the one-fluid model (thesis Sec. 5.1) moves water and air with one velocity, so air
// that a jet mixes into the water on a coarse grid stays there as a uniform mixture in
// hydrostatic balance (CICSAM sharpens only where alpha has a gradient). The box barge's
// late stage showed it (docs/validation/flooding-vof.md, "A numerical emulsion"). In the
// drift-flux model (Zuber and Findlay 1965; Manninen, Taivassalo and Kallio 1996, the
// "mixture model") the water's volume flux relative to the mixture's is
//     j = alpha (1 - alpha) u_r,
// u_r the slip of the water against the air, here a constant speed along the apparent
// gravity g - dU/dt (the uniform part of Eq. E.4): about 0.2-0.3 m/s, the rise speed of air
// bubbles of a few millimetres in water (Clift, Grace and Weber 1978, Ch. 7). The equation
//     d alpha / dt + div(alpha u) + div(alpha (1 - alpha) u_r) = 0
// keeps the mixture's volume flux (the air's relative flux is -j), so u stays divergence
// free. j is zero in pure water and pure air, and at a free surface with the water below it:
// still water is left alone.
struct BubbleDrift {
  double slip_speed = 0.0;  // m/s, |u_r|; 0: off
};

// Advances alpha by the drift flux over dt along `gravity` (the apparent gravity in the
// grid's axes; the water moves along it), explicitly with the Godunov flux of f(alpha) =
// s alpha (1 - alpha) times the face's open area on every interior face between two fluid
// cells: the exact Riemann flux of that concave f, monotone, so alpha stays in [0, 1], in
// sub-steps whose cell rate dt s sum(A) / V is at most 1/2. Boundary and wall faces pass
// nothing. The water each face moved (m^3, positive in +axis) is added to `passed`, as
// CicsamAdvection::passed_water(), so an opening's flow still balances the volumes it joins.
// A still free surface oblique to the grid (a heeled ship's) is no mixture, and two things
// keep the drift off it:
// - the slip is taken along the grid axis nearest to gravity, at its full speed: such a
//   surface cuts a row of cells side by side, and a slip across their faces would carry
//   water down the slope within that row;
// - where the surface crosses a grid plane inside a column, the cells above and below it
//   are both cut. A plane normal to gravity rises by h = sum over the other axes of the
//   cell's width times |g_b / g_axis| across a cell, and then one of the two holds no more
//   than h / 8 of wrong fluid per unit of face area (water above the grid plane or air
//   below it). So each cell's alpha enters the flux as (alpha - e) / (1 - 2 e), clamped to
//   [0, 1], with e = min(h / (4 width along the axis), 0.2): a cell within twice that
//   bound of pure water or air counts as pure. Upright (h = 0) the flux is the plain one.
//   Measured: a 2-D tank tilted by 3 and 20 deg, the level face weight, stays at rest to
//   round-off with the drift on (tests/ns/verification_bubble_drift.cpp); without this
//   its currents reach 0.04 and 0.36 m/s.
class BubbleDriftTransport {
 public:
  BubbleDriftTransport(const RectilinearGrid& grid, const FaceTopology& faces);

  // Returns the sub-steps taken (0 with no slip or no gravity).
  int advance(const BubbleDrift& drift, const Eigen::Vector3d& gravity, double dt,
              Eigen::VectorXd& alpha, std::array<Eigen::VectorXd, 3>& passed);

 private:
  struct DriftFace {
    int face, lower, upper;
    double area;
    // Each cell's widths along the two other axes over its width along this one.
    std::array<double, 2> lower_aspect, upper_aspect;
  };
  std::array<std::vector<DriftFace>, 3> faces_;  // interior faces per axis
  std::array<double, 3> largest_rate_{};         // per axis: max over cells of sum(A) / V, 1/m
  Eigen::VectorXd volume_;
  std::vector<double> flux_;
};

// The Godunov flux of f(a) = a (1 - a) (times the slip) between the cell the drift leaves
// (`from`) and the one it enters (`to`): min of f over [from, to] if from <= to, its max
// over [to, from] otherwise (Godunov 1959; with this f, Kynch's 1952 batch settling).
double drift_godunov_flux(double from, double to);

}  // namespace seaflood::ns
