// What drives a ship's floodwater in regular waves (the heel of the apparent gravity) and the
// moment its free surface answers with: post-processing of a regular-wave record.
#pragma once

#include <vector>

#include "coupling/compartments.hpp"

namespace seaflood::coupling {

// Physics. In the ship's axes the floodwater feels gravity and the frame's acceleration (the
// non-inertial terms of Eq. E.4). To first order in the motions the lateral component of that
// apparent gravity at the water is -(g phi + a_y), with
//   a_y = y'' - h phi'',   h = z_w - z_O,
// the lateral acceleration of the point on the centreline at the water's centroid height z_w
// (y the sway of the motions' reference point O in earth-aligned axes, y to port; the roll phi,
// port up, moves a point a height h above O by -h phi). The water's surface is driven by the
// apparent heel
//   phi_a = phi + a_y / g,
// of which the roll can be the smaller part: in beam seas the sway's acceleration tilts the
// apparent gravity by 1.6 to 3.5 deg per metre of wave amplitude on prr1-like between 0.65
// and 0.95 rad/s, beside a roll of 0.2 to 1.2 deg/m
// (docs/validation/cfd-coupling.md). The quasi-static model keeps the surface level with the
// earth's gravity and so answers phi alone. phi_a is most of the drive, not all of it: a roll
// also forces the sloshing modes through its acceleration varying over the water's depth and
// the walls' turn, and the liquid turns less than a solid would (the linear theory of a
// rectangular tank, tests/ns/sloshing_roll_reference.hpp; for the prr1-like hold's section the
// roll's M_fs per apparent heel is 2% below the sway's at 0.3 rad/s and 8-12% below from 0.65
// to 0.95 rad/s), and `seaflood forced` on the hold measures both
// (docs/validation/cfd-coupling.md).
//
// The free surface's moment is what the floodwater's roll moment M holds beyond that of the
// same water frozen, a rigid body moving with the ship: linearised about the mean heel phi0,
// each compartment's water a body of mass m_i at its mean centroid, arm (r_y, r_z) from O in
// earth-aligned axes (turned by phi0), with its own roll inertia J_i about that centroid (the
// water below a flat surface at its mean volume and phi0; 0 where the compartment's shape is
// not given: a point mass),
//   M_frozen = sum_i [m_i g r_z phi - (m_i (r_y^2 + r_z^2) + J_i) phi''
//                     + m_i (r_z y'' - r_y z'')],
// its weight turned with the roll and the moment of its rigid inertia about O (z the heave).
// M_fs = M - M_frozen then holds the surface's tilt, the sloshing, the water that enters and
// leaves and, in roll, how much less the liquid turns with its walls than a solid would
// (the quasi-static model's water does not turn at all: its M_fs is (rho g i - sum J_i w^2)
// phi). The J_i matter in roll alone: without them (point masses, as the coupling's mass
// partition carries the water, cfd_floodwater.hpp) a forced roll of the prr1-like hold at
// 0.95 rad/s seemed to drive 2.6 times less M_fs per apparent heel than a forced sway. In the
// quasi-static limit of a closed tank M_fs = rho g i phi_a (i the surface's second moment of area
// about its centreline): the free-surface effect at the apparent heel. At higher frequency the
// tank's dynamics change it in magnitude and phase; for the moment about a point O above the water
// the lateral sloshing force's arm matters as well: the linear solution for a rectangular tank
// (tests/ns/sloshing_reference.hpp) falls from rho g i at w -> 0 through zero below the first mode,
// where it turns to antiphase, and is back in phase above the mode.
//
// Numerics: each signal's response at w is its harmonic fit over (t_start, t_end]
// (fit_harmonic_window, jointly with w / 2 as the RAO's fit is, so that a parametric roll at
// w / 2 does not leak in), X = c1 - i s1 for x ~ Re(X e^{i w t}), accelerations -w^2 X; every
// amplitude is divided by the wave's, every phase taken relative to phi_a.
struct FrozenWater {
  // Over the compartments, of the window's mean water: sum m_i, sum m_i r_y, sum m_i r_z and
  // sum m_i (r_y^2 + r_z^2) + J_i, the roll inertia about O (kg, kg m, kg m^2), arms from O
  // in earth-aligned axes.
  double mass = 0.0, first_y = 0.0, first_z = 0.0, second = 0.0;
};

// One compartment's water over a record (flooding.csv): mass (kg) and centroid in ship axes
// (y, z from the baseline; m; NaN or any value where the mass is 0); the compartment itself
// (optional: without it the water is a point mass) and the water's density (kg/m^3) for its
// own inertia.
struct CompartmentWaterSeries {
  std::vector<double> mass, y, z;
  const Compartment* compartment = nullptr;
  double density = 0.0;
};

// The water of a record's window (t > start) as rigid bodies, one per compartment at its mean
// centroid, arms from O (z_o: its height above the baseline, the design draft) turned into
// earth-aligned axes by the window's mean heel (roll in rad), each with its own roll inertia
// where its compartment is given. A compartment dry for part of the window counts as empty
// then. Throws std::invalid_argument for a compartment given without a positive density.
FrozenWater frozen_water(const std::vector<double>& t, const std::vector<double>& roll,
                         const std::vector<CompartmentWaterSeries>& compartments, double start,
                         double z_o);

struct FloodwaterDriveRecord {
  std::vector<double> t;       // s, strictly increasing
  std::vector<double> wave;    // m, the wave elevation at O
  std::vector<double> sway;    // m
  std::vector<double> heave;   // m
  std::vector<double> roll;    // rad
  std::vector<double> moment;  // N m, the floodwater's roll moment about O (loads.csv)
  FrozenWater frozen;
  double centroid_height = 0.0;  // h = z_w - z_O, m
};

struct FloodwaterDrive {
  // Per metre of wave amplitude.
  double roll = 0.0;                   // |phi|, rad/m
  double sway_heel = 0.0;              // |a_y| / g, rad/m
  double apparent_heel = 0.0;          // |phi_a|, rad/m
  double moment = 0.0;                 // |M|, N m/m
  double free_surface_moment = 0.0;    // |M_fs|, N m/m
  double free_surface_per_heel = 0.0;  // |M_fs / phi_a|, N m/rad
  double free_surface_phase = 0.0;     // arg(M_fs / phi_a), rad in [-pi, pi]; < 0: lagging
};

// Throws std::invalid_argument on series of unequal length, a window without samples, no wave,
// or an apparent heel under 1e-9 of the roll and sway heel that make it (nothing to relate to).
FloodwaterDrive floodwater_drive(const FloodwaterDriveRecord& record, double omega, double t_start,
                                 double t_end, double gravity);

}  // namespace seaflood::coupling
