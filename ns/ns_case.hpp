// Description of one NS computation as the solver takes it: grid, fluids, initial water,
// boundaries, body forces and numerics (the case-file reader fills this; no I/O here).
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/cicsam.hpp"
#include "ns/fluid_properties.hpp"
#include "ns/frame_motion.hpp"
#include "ns/grid.hpp"
#include "ns/pressure_solver.hpp"
#include "ns/time_step.hpp"

#include <Eigen/Dense>

#include <functional>
#include <utility>

namespace seaflood::ns {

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
  TimeStepControl time_step;
  // Face values of the volume-fraction transport: CICSAM (thesis App. B.7) or HRIC.
  CicsamAdvection::FaceScheme vof_scheme = CicsamAdvection::FaceScheme::kCicsam;
  // Time discretisation of the volume fraction: explicit (the default), or Crank-Nicolson
  // as in the thesis (Eq. 5.13; see CicsamAdvection::TimeScheme).
  CicsamAdvection::TimeScheme vof_time = CicsamAdvection::TimeScheme::kExplicit;
  PressureSolverKind pressure_solver = PressureSolverKind::kCholmod;
  double pressure_tolerance = 1e-10;  // relative residual, conjugate gradient only
};

}  // namespace seaflood::ns
