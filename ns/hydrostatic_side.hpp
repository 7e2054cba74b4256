// Values on the open boundary faces: the Dirichlet pressure of the projection and the water
// fraction that inflow carries, for atmospheric sides and hydrostatic sides (still water).
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/face_topology.hpp"
#include "ns/fluid_properties.hpp"
#include "ns/grid.hpp"

#include <Eigen/Dense>

#include <array>
#include <functional>

namespace seaflood::ns {

// The pressure datum is the solver's: p = 0 on the atmospheric open top, z = z_max, and the
// gauge pressure grows downwards with the weight of the column above. An atmospheric face
// has p = 0 and lets air in. A hydrostatic side (x or y) faces still water up to the level
// h: outside, row k of cells holds water to the fraction a_k = clamp((h - z_k) / dz_k, 0, 1)
// (z_k its lower node), and its pressure is that column's, integrated down from p = 0 at
// z_max with the solver's discrete weights: p_top = rho_top g dz_top / 2, then
// p_k = p_{k+1} + (rho_k + rho_{k+1}) / 2 g (zc_{k+1} - zc_k), rho_k = a_k rho_w +
// (1 - a_k) rho_a. This is the continuous p = rho_w g (h - z) + rho_a g (z_max - h) below
// the level and rho_a g (z_max - z) above it wherever the level lies on a node, and in any
// case it is the pressure that the projection (arithmetic face densities, body force per
// unit mass on the faces, thesis Eq. 5.12) puts inside a tank at rest with the same alpha
// column, so that still water inside at the outside level stays exactly at rest.
//
// A sea that moves with respect to the grid (the sea around a ship's damage opening, in the
// ship-fixed frame: heeled, heaving, in waves) is given instead by its surface (SeaLevel):
// the height z_s(x, y, t) of the sea's surface above the point (x, y) of the grid, in the
// grid's frame. Each column of faces of a hydrostatic side then takes the values above with
// its own level z_s at the column's (x, y).
//
// Gravity oblique to the grid (a heeled ship): the datum stays p = 0 at the centre of the
// domain's top, the air is hydrostatic, p_air(x) = rho_a g . (x - x_top), on every
// atmospheric face (the top included), and each column of a hydrostatic side is the
// discrete column above from p_air at its top, with |g_z|: exact in its full and empty rows
// for a surface normal to g, which is what a face there balances (with
// FaceWeight::kLevel, mixture.hpp; a face at the cut row balances whatever value it has).
using SeaLevel = std::function<double(double x, double y, double time)>;

// A wave's pressure less the column above to its level, at the point x of a hydrostatic side
// (grid frame) at time t, Pa. The column to the local elevation is the long-wave limit: a
// linear wave's dynamic pressure decays as e^{K Z} below the calm surface (thesis Eq. 6.20's
// potential), and it is this decay that gives the inflow the wave's velocity profile; the
// coupling (coupling/cfd_floodwater.cpp) supplies rho g eta (e^{K Z} - 1) below Z = 0. A face
// takes it in proportion to the water of its row outside: a row in the air of a trough
// (below Z = 0, above the surface) keeps the air's pressure.
using SeaWavePressure = std::function<double(const Eigen::Vector3d& x, double time)>;
// A wave's velocity (grid axes, m/s) at the point x of a stream side at time t
// (NsCase::sea_wave_velocity).
using SeaWaveVelocity = std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double time)>;

// The atmosphere's hydrostatic pressure at x (Pa): rho_a g . (x - x_top), x_top the centre of
// the domain's top face, where the solver's datum p = 0 lies.
double atmosphere_pressure(const RectilinearGrid& grid, const FluidProperties& fluids,
                           const Eigen::Vector3d& gravity, const Eigen::Vector3d& x);

class OpenBoundaryValues {
 public:
  OpenBoundaryValues() = default;
  // gravity: in the grid's frame (m/s^2); the hydrostatic sides' fixed still-water levels.
  OpenBoundaryValues(const RectilinearGrid& grid, const DomainBoundaries& boundaries,
                     const FluidProperties& fluids, const Eigen::Vector3d& gravity);
  // Every face of the hydrostatic sides from the sea's level at time t, plus the wave's
  // pressure when `wave` is set.
  OpenBoundaryValues(const RectilinearGrid& grid, const DomainBoundaries& boundaries,
                     const FluidProperties& fluids, const Eigen::Vector3d& gravity,
                     const SeaLevel& sea, double time, const SeaWavePressure& wave = {});

  // Dirichlet pressure on the open face (Pa) and the alpha of fluid entering through it.
  double pressure(const OpenFace& face) const {
    return at_face(pressure_, face_pressure_, face.axis, face.face, face.lower >= 0, face.ijk[2]);
  }
  double inflow_alpha(const OpenFace& face) const {
    return at_face(inflow_alpha_, face_alpha_, face.axis, face.face, face.lower >= 0, face.ijk[2]);
  }
  // The same for the open face `face` (index in the face array of `axis`) at height row k
  // of the side (upper: the face's fluid cell is on its lower side, i.e. a max side).
  double pressure(int axis, int face, bool upper, int k) const {
    return at_face(pressure_, face_pressure_, axis, face, upper, k);
  }
  double inflow_alpha(int axis, int face, bool upper, int k) const {
    return at_face(inflow_alpha_, face_alpha_, axis, face, upper, k);
  }
  // The Dirichlet pressure the projection puts on the open face for the face velocity u
  // (along +axis; the last step's): pressure(...) for outflow and, with OpenInflow::kTotalPressure,
  // that less the dynamic pressure rho_in u^2 / 2 of inflow, rho_in the density of what enters
  // (boundary_conditions.hpp).
  double projection_pressure(int axis, int face, bool upper, int k, double u) const {
    const double p = pressure(axis, face, upper, k);
    const bool inflow = upper ? u < 0.0 : u > 0.0;
    if (!total_pressure_inflow_ || !inflow) return p;
    const double a = inflow_alpha(axis, face, upper, k);
    return p - 0.5 * (a * water_density_ + (1.0 - a) * air_density_) * u * u;
  }
  // The same for the face of `side` in cell row k (x and y sides), for monitors.
  double pressure(int side, int k) const { return row(pressure_, side, k); }
  double inflow_alpha(int side, int k) const { return row(inflow_alpha_, side, k); }
  // Whether `side` is a hydrostatic side (its faces carry values, by rows or by face).
  bool is_hydrostatic(int side) const { return hydrostatic_[side]; }
  // Number of cell rows with values on `side`: nz on a hydrostatic side, 0 elsewhere.
  int pressure_rows(int side) const { return static_cast<int>(pressure_[side].size()); }

 private:
  static double row(const std::array<Eigen::VectorXd, 6>& rows, int side, int k) {
    return rows[side].size() > 0 ? rows[side][k] : 0.0;
  }
  void build(const RectilinearGrid& grid, const DomainBoundaries& boundaries,
             const FluidProperties& fluids, const Eigen::Vector3d& gravity, const SeaLevel* sea,
             double time, const SeaWavePressure* wave);
  // The pressure and inflow fraction of a column of nz faces facing still water to `level`
  // (the discrete column of the header's first paragraph, from top_pressure at z_max).
  static void column(const RectilinearGrid& grid, const FluidProperties& fluids, double g,
                     double level, double top_pressure, Eigen::Ref<Eigen::VectorXd> pressure,
                     Eigen::Ref<Eigen::VectorXd> alpha);
  static double at_face(const std::array<Eigen::VectorXd, 6>& rows,
                        const std::array<Eigen::VectorXd, 3>& faces, int axis, int face, bool upper,
                        int k) {
    if (faces[axis].size() > 0) return faces[axis][face];
    return row(rows, side_index(axis, upper), k);
  }

  // Per side, per cell row k; empty (value 0) on atmospheric, wall and z sides.
  std::array<Eigen::VectorXd, 6> pressure_, inflow_alpha_;
  // Per face of each axis (with a SeaLevel, or gravity oblique to the grid; 0 on faces that
  // are not open); empty otherwise.
  std::array<Eigen::VectorXd, 3> face_pressure_, face_alpha_;
  std::array<bool, 6> hydrostatic_{};
  bool total_pressure_inflow_ = false;
  double water_density_ = 0.0, air_density_ = 0.0;
};

}  // namespace seaflood::ns
