// Description of one NS computation as the solver takes it: grid, fluids, initial water,
// boundaries, body forces and numerics (the case-file reader fills this; no I/O here).
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/bubble_drift.hpp"
#include "ns/cicsam.hpp"
#include "ns/fluid_properties.hpp"
#include "ns/frame_motion.hpp"
#include "ns/grid.hpp"
#include "ns/hydrostatic_side.hpp"
#include "ns/mixture.hpp"
#include "ns/pressure_solver.hpp"
#include "ns/time_step.hpp"

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace seaflood::ns {

// The air of the one-fluid model (docs/validation/ns-trapped-air.md): incompressible (the
// thesis's model, Sec. 5.1) or a barotropic ideal gas, p V^kappa = const, isothermal
// (kappa = 1) or adiabatic (kappa = gamma), whose compressibility enters the projection.
enum class AirModel { kIncompressible, kIsothermal, kAdiabatic };

// A sub-grid opening from the fluid cell that contains `at` to the atmosphere (an air pipe,
// a small hole): it passes air by the orifice law Q = Cd A sign(dp) sqrt(2 |dp| / rho_air),
// dp the cell's gauge pressure less the outside air's at that height, times the cell's air
// fraction (1 - alpha): water does not leave through it, and it closes as its cell fills.
struct Vent {
  std::string name;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // m, in the grid's frame
  double area = 0.0;                             // m^2 (2-D: per metre of y)
  double discharge_coefficient = 0.6;            // Cd, in (0, 1]
};

struct AirSettings {
  AirModel model = AirModel::kIncompressible;
  double atmospheric_pressure = 101325.0;  // Pa, the absolute pressure of the datum p = 0
  double gamma = 1.4;                      // ratio of specific heats (adiabatic only)
  std::vector<Vent> vents;
  // kappa of p V^kappa = const: 0 for incompressible air (no compressibility term).
  double polytropic_index() const {
    return model == AirModel::kIsothermal ? 1.0 : model == AirModel::kAdiabatic ? gamma : 0.0;
  }
};

// When within a step the forcing that varies in time is taken: the frame's motion (the body
// force of Eq. E.4 and the gravity turned into the frame) and the sea's levels on the open
// sides. The step moves alpha with u^n and then updates u with the pressure of the new
// alpha: as a free-surface oscillator that is the kick-drift leapfrog (Stormer-Verlet) with
// the velocity half a step ahead, whose kick takes its force at the end of the step, the
// instant of the surface it balances. At the step's start t^n the forcing lags that by a
// whole step, which a sloshing coupled to the ship's motion feels as a negative damping
// (docs/validation/cfd-coupling.md); kStepMiddle lags by half a step.
enum class ForcingTime { kStepStart, kStepMiddle, kStepEnd };

struct NsCase {
  explicit NsCase(RectilinearGrid case_grid) : grid(std::move(case_grid)) {}

  RectilinearGrid grid;
  FluidProperties fluids;
  DomainBoundaries boundaries;
  // Water fraction at a point (1 water, 0 air, or a value between); each cell's initial
  // alpha is its average over initial_subsamples^D points.
  std::function<double(const Eigen::Vector3d&)> initial_water;
  int initial_subsamples = 4;
  // Gravity in a fixed frame; ignored when frame_motion is set (it carries the gravity).
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  FrameMotionFunction frame_motion;
  Eigen::Vector3d frame_origin = Eigen::Vector3d::Zero();  // R of Eq. (E.4)
  ForcingTime forcing_time = ForcingTime::kStepStart;
  // A sea that moves with respect to the grid (hydrostatic_side.hpp): when set, each column
  // of faces of the hydrostatic sides faces still water to its level z_s(x, y, t), and the
  // sides' fixed still-water levels are not used.
  SeaLevel sea;
  // With `sea`: the wave's pressure beyond the column to its level on the hydrostatic sides
  // (hydrostatic_side.hpp); empty: none (the long-wave limit).
  SeaWavePressure sea_wave_pressure;
  // With `sea` and stream sides: the incident wave's own velocity (grid axes, m/s) at a point
  // of a stream side under the sea's surface, added to the uniform stream there (a ship at
  // forward speed in waves that are not beam seas: the wave's velocity along the stream is
  // not zero). Empty: the stream alone. (The coupling leaves it empty: with it the sea's
  // surface rate comes out 12-16% off, tests/ns/verification_wave_inflow.cpp.)
  SeaWaveVelocity sea_wave_velocity;
  TimeStepControl time_step;
  // Face values of the volume-fraction transport: CICSAM (thesis App. B.7) or HRIC.
  CicsamAdvection::FaceScheme vof_scheme = CicsamAdvection::FaceScheme::kCicsam;
  // Time discretisation of the volume fraction: explicit (the default), or Crank-Nicolson
  // as in the thesis (Eq. 5.13; see CicsamAdvection::TimeScheme).
  CicsamAdvection::TimeScheme vof_time = CicsamAdvection::TimeScheme::kExplicit;
  // The density whose weight each face carries (mixture.hpp): kLevel keeps still water at
  // rest when gravity is oblique to the grid (a heeled ship's compartments).
  FaceWeight face_weight = FaceWeight::kLevel;
  PressureSolverKind pressure_solver = PressureSolverKind::kCholmod;
  double pressure_tolerance = 1e-10;  // relative residual, conjugate gradient only
  AirSettings air;
  // The slip of water against air in mixed cells (ns/bubble_drift.hpp); off by default, the
  // thesis's one-fluid model.
  BubbleDrift bubble_drift;
};

}  // namespace seaflood::ns
