// Variable-density pressure projection on the staggered grid: solves
// div((1/rho_f) grad p) = div(u*) / dt for p at cell centres and corrects the face
// velocities, u = u* - dt / rho_f grad p, so that sum_f u_f A_f = 0 (thesis Eq. 5.12);
// with compressible air and vents (AirTerms) the air's volume change and the vents' outflow
// take the place of the 0 (docs/validation/ns-trapped-air.md).
#pragma once

#include "ns/face_topology.hpp"
#include "ns/grid.hpp"
#include "ns/hydrostatic_side.hpp"
#include "ns/mixture.hpp"
#include "ns/pressure_solver.hpp"

#include <Eigen/Sparse>

#include <array>
#include <memory>
#include <vector>

namespace seaflood::ns {

// What the air adds to one projection (docs/validation/ns-trapped-air.md, Eqs. 1-6). A
// barotropic ideal gas, p_abs V^kappa = const, has div u = -(1 / (kappa p_abs)) Dp/Dt; per
// cell, weighted by its air fraction (1 - alpha) so that the water stays incompressible,
// with Dp/Dt ~ (p^{n+1} - p^n) / dt and p_abs = p_atm + p^n lagged:
//   sum_f u_f A_f = -(1 - alpha) V (p^{n+1} - p^n) / (kappa p_abs dt).
// With u_f = u*_f - dt / rho_f grad p this adds c = (1 - alpha) V / (kappa p_abs dt^2) to
// the row's diagonal and c p^n to its right-hand side. A vent in the cell removes
// Q = G (p^{n+1} - p_out), the orifice law's secant G = (1 - alpha) Cd A sqrt(2 / (rho_air
// max(|p^n - p_out|, 1 Pa))) lagged at p^n (exact when p^{n+1} = p^n): G / dt on the diagonal,
// G p_out / dt on the right. Both keep the matrix symmetric positive definite with the same
// pattern (the CHOLMOD analysis stays valid).
struct AirTerms {
  struct VentCell {
    int cell = -1;                       // a fluid cell
    double area = 0.0;                   // m^2
    double discharge_coefficient = 0.6;  // Cd
    double outside_pressure = 0.0;       // Pa, gauge: the atmosphere's air column there
  };
  double polytropic_index = 0.0;           // kappa; 0: incompressible air (no compressibility term)
  double atmospheric_pressure = 101325.0;  // Pa, absolute, of p = 0
  double air_density = 1.0;                // kg/m^3, for the orifice law
  const Eigen::VectorXd* alpha = nullptr;  // the water fraction per cell (required)
  std::vector<VentCell> vents;
  // Below this gauge pressure difference the vent's secant is held at its 1 Pa value: the
  // law's slope is infinite at dp = 0, and a vent at rest must not make the matrix singular.
  static constexpr double kVentSmallPressure = 1.0;  // Pa
  // p_abs is bounded below by this fraction of p_atm, keeping c finite under suction.
  static constexpr double kMinAbsoluteFraction = 1e-3;
};

// The matrix is assembled as -div((1/rho_f) grad), symmetric positive definite: walls are
// zero-flux (Neumann); an open face is a Dirichlet condition half a cell beyond the centre,
// on the face: p = 0 (atmosphere) or the outside column's pressure p_b (hydrostatic side,
// hydrostatic_side.hpp), whose part A_f p_b / (rho_f d) goes to the right-hand side.
// In each connected set of fluid cells without an open face (the whole of a closed tank;
// each sealed compartment of a ship) the pressure is fixed by a penalty towards p = 0 in a
// reference cell (the set's last fluid cell: its top corner), added to its diagonal; for a
// compatible right-hand side (sum of div u* = 0 over the set) this leaves the solution
// otherwise unchanged, and a uniform pressure on a closed surface loads it with nothing. Not when
// the air terms add a diagonal (compressible air, vents): the air's mass, or the vent's
// outside pressure, then fixes the level and the matrix is already nonsingular.
class PressureProjection {
 public:
  // prescribed_sides: the sides whose open faces carry a given velocity (a stream side,
  // boundary_conditions.hpp): their flux enters the divergence, they have no Dirichlet
  // pressure, and project() leaves their velocity as it finds it.
  PressureProjection(const RectilinearGrid& grid, const FaceTopology& faces,
                     std::unique_ptr<PressureSolver> solver,
                     const std::array<bool, 6>& prescribed_sides = {});

  // pressure: cell values (initial guess in, solution out; solid cells 0); with `air` the
  // value in is p^n, which the compressibility term uses. open: the pressure on the open
  // faces (nullptr: p = 0 on all of them). air: nullptr, incompressible and no vents.
  // last_velocity: u^n, whose inflow through the open faces meets the total pressure
  // (OpenBoundaryValues::projection_pressure; lagged a step, as u^{n+1} is the unknown);
  // nullptr: the static pressure on every open face (the initialising projection, whose
  // "velocity" is an acceleration over 1 s).
  void project(const MixtureProperties& mixture, double dt,
               std::array<Eigen::VectorXd, 3>& velocity, Eigen::VectorXd& pressure,
               const OpenBoundaryValues* open = nullptr, const AirTerms* air = nullptr,
               const std::array<Eigen::VectorXd, 3>* last_velocity = nullptr);

  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  const PressureSolver& solver() const { return *solver_; }
  // Fills matrix() and rhs() for the given state without solving (for tests); old_pressure
  // is p^n per cell (needed with `air`).
  void assemble(const MixtureProperties& mixture, double dt,
                const std::array<Eigen::VectorXd, 3>& velocity,
                const OpenBoundaryValues* open = nullptr, const AirTerms* air = nullptr,
                const Eigen::VectorXd* old_pressure = nullptr,
                const std::array<Eigen::VectorXd, 3>* last_velocity = nullptr);
  // The outflow Q of each vent of the last project() (m^3/s, in AirTerms::vents' order;
  // negative: air drawn in); empty without vents.
  const std::vector<double>& vent_flows() const { return vent_flows_; }
  // Whether the last assemble() pinned a reference cell (a closed component without air
  // terms).
  bool pinned() const { return pinned_; }

 private:
  struct FaceEntry {
    int axis, face, lower_row, upper_row;        // rows -1 outside the domain
    double area, distance;                       // distance between the pressure points
    int lower_diag, upper_diag, off_lu, off_ul;  // positions in valuePtr, -1 unused
    bool prescribed;                             // a stream face: given flux, no coefficient
  };
  // An open face on an x or y side (where a hydrostatic side may put p_b != 0).
  struct SideEntry {
    int entry, side, row_k;  // index in entries_, Side, cell row
    double pressure;         // p_b of the last assemble()
  };

  const RectilinearGrid& grid_;
  std::unique_ptr<PressureSolver> solver_;
  std::vector<int> row_of_cell_;
  std::vector<int> cell_of_row_;
  std::vector<FaceEntry> entries_;
  std::vector<SideEntry> side_entries_;
  // Each set of fluid cells joined by interior faces is its own pressure system (separate
  // compartments, pools either side of a plate): one without an open face needs its own
  // reference cell (its last row), pinned unless its air terms fix its level.
  std::vector<int> component_of_row_;
  std::vector<int> reference_rows_, reference_diags_;        // per closed component
  std::vector<int> reference_of_component_;                  // index into reference_rows_, or -1
  std::vector<double> component_air_, component_laplacian_;  // workspace of assemble()
  bool pinned_ = false;
  std::vector<double> row_volume_;
  std::vector<int> diagonal_slot_;  // position of (r, r) in valuePtr
  std::vector<double> vent_secant_, vent_flows_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::VectorXd rhs_, solution_;
};

}  // namespace seaflood::ns
