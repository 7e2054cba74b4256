// The NS solver's time step as a fixed sequence of named phases (DESIGN.md, ns/):
// time step (Eq. 5.15) -> alpha (CICSAM, Eq. 5.3; the bubbles' drift if asked) -> rho, mu ->
// momentum predictor (Eq. E.1 with the body force of Eq. E.4) -> variable-density pressure
// projection (with compressible trapped air and vents when the case asks:
// docs/validation/ns-trapped-air.md).
#pragma once

#include "ns/bubble_drift.hpp"
#include "ns/cicsam.hpp"
#include "ns/face_topology.hpp"
#include "ns/flow_fields.hpp"
#include "ns/hydrostatic_side.hpp"
#include "ns/mixture.hpp"
#include "ns/momentum.hpp"
#include "ns/ns_case.hpp"
#include "ns/projection.hpp"
#include "ns/vent_patch.hpp"

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace seaflood::ns {

class Solver {
 public:
  // Throws std::invalid_argument for a case it cannot run (no initial water function,
  // non-positive Courant limit, no fluid cell, a hydrostatic side on z or without a level,
  // a vent outside the grid or in a solid cell, non-positive p_atm, gamma, vent area or Cd).
  // The initial pressure is the one that balances the body force on the initial state
  // (initialise_pressure), so that pressure monitors at t = 0 read the hydrostatic value;
  // with compressible air, each air region that is sealed from the open faces then starts at
  // atmospheric pressure (start_trapped_air_at_atmospheric_pressure).
  explicit Solver(NsCase ns_case);
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // One step of the sequence; max_step caps the step (to land on an output time).
  // Throws std::runtime_error when the solution diverges (NaN velocity, a Courant limit
  // needing dt below min_step, alpha out of [0, 1] by more than 1e-6), saying when.
  void step(double max_step = std::numeric_limits<double>::infinity());
  // Steps until time() reaches end_time. What is left when it is under two steps of the
  // Courant limit (and more than one, beyond round-off) is taken as two equal steps, so
  // that no step is a sliver: with compressible air the pressure matrix's diagonal grows
  // as 1 / dt^2, and a step of 6e-6 s after one of 9e-4 s made every coupling weak, stalled
  // the multigrid's aggregation and had the whole matrix factorised (26 MB and one slow
  // step on the box barge; docs/validation/cfd-coupling.md).
  void advance_to(double end_time);

  double time() const { return time_; }
  double last_step() const { return last_step_; }
  // The instant whose forcing the last step took (NsCase::forcing_time): its start, middle
  // or end; time() before the first step. Its pressure balances the body force of then.
  double forced_at() const;
  long step_count() const { return step_count_; }
  const NsCase& ns_case() const { return case_; }
  const RectilinearGrid& grid() const { return case_.grid; }
  const FlowFields& fields() const { return fields_; }
  // Writable access for setting an initial velocity before the first step (the velocity
  // only: after changing alpha call restore()).
  FlowFields& fields() { return fields_; }
  // Continues from a saved state (a checkpoint): fields, time and step count; the mixture
  // properties are recomputed from alpha, so the next step is the one an unbroken run
  // would take. last_step: what last_step() then says (the step that ended at `time`).
  void restore(const FlowFields& fields, double time, long step_count, double last_step = 0.0);
  // Solves one projection without advancing: p from div((1/rho_f) grad p) = div(a), a the
  // external acceleration of Eq. (E.4) at time() on the faces, with the open-boundary
  // values; the velocity is left as it is. In a fluid at rest this is the hydrostatic
  // pressure (and, in an accelerating frame, its tilted counterpart).
  void initialise_pressure();
  // Every air region (cells with alpha < 1/2 joined through interior faces) that reaches
  // no open face is shifted to the atmosphere's pressure at its top cell: trapped air starts
  // at atmospheric pressure, as in a compartment closed in the open air and then flooded
  // (the constructor does it; call it again after setting alpha and initialise_pressure());
  // the water keeps its hydrostatic pressure. Nothing is shifted in a closed domain, whose
  // pressure the reference cell already fixes at p = 0 (atmospheric) in the air.
  void start_trapped_air_at_atmospheric_pressure();
  const MixtureProperties& mixture() const { return mixture_; }
  const PressureSolver& pressure_solver() const { return projection_.solver(); }
  const FaceTopology& face_topology() const { return faces_; }
  // The outflow of each of the case's vents in the last step (m^3/s, in NsCase::air.vents'
  // order; negative: air drawn in); zeros before the first step.
  std::vector<double> vent_flows() const;
  // With compressible air: the water volume that clipping alpha to [0, 1] has removed so
  // far (m^3; negative: added), the one departure from the flux form's exact balance.
  double clipped_water_volume() const { return clipped_water_; }
  // The water volume (m^3, positive in +axis) through each face summed over the steps since
  // the last reset_passed_water() (or the start, or a restore()): the VOF transport's own
  // fluxes, so the water an opening passed balances the volumes it joins to round-off.
  const std::array<Eigen::VectorXd, 3>& passed_water() const { return passed_water_; }
  void reset_passed_water();
  // Continues the sums from `passed` (a checkpoint's, SolverState::passed_water) after a
  // restore(), which zeroes them.
  void set_passed_water(const std::array<Eigen::VectorXd, 3>& passed);
  // Pressure and inflow alpha on the open faces at time t (hydrostatic sides).
  OpenBoundaryValues open_boundary_values(double t) const;
  OpenBoundaryValues open_boundary_values() const { return open_boundary_values(time_); }
  // The effective gravity g - dU/dt at time t for FaceWeight::kLevel, none otherwise.
  std::optional<Eigen::Vector3d> level_gravity(double t) const;
  std::optional<Eigen::Vector3d> level_gravity() const { return level_gravity(time_); }
  FrameMotion frame_motion(double time) const;

 private:
  // Sets the normal velocity of every stream face to the stream's at time t (factor: 0 for
  // the accelerations of initialise_pressure(), where the stream is steady).
  void impose_stream(std::array<Eigen::VectorXd, 3>& velocity, double t, double factor) const;
  // The air terms of the projection at time t (nullptr: incompressible air, no vents).
  const AirTerms* air_terms(double t);
  // Largest step that keeps each vent's outflow within the Courant limit of its cells,
  // from the orifice law at the present pressure (a function of the saved state, so a
  // restart takes the same steps).
  double vent_step_limit() const;
  // The cells deep in air (ns/time_step.hpp) when the case has an air Courant limit; empty
  // otherwise (every cell at the one limit, TVD momentum everywhere).
  std::vector<unsigned char> deep_air_flags() const;
  // The step step() takes when nothing caps it: the Courant limit (Eq. 5.15), the vents'.
  // deep_air: deep_air_flags() of the present state (one pass a step serves both calls).
  double step_limit(const std::vector<unsigned char>& deep_air) const;
  // One step of exactly dt (at most step_limit()), deep_air as for step_limit.
  void take_step(double dt, const std::vector<unsigned char>& deep_air);
  void clip_compressed_cells();

  NsCase case_;
  FaceTopology faces_;
  FlowFields fields_;
  MixtureProperties mixture_, old_mixture_;
  CicsamAdvection cicsam_;
  std::optional<BubbleDriftTransport> drift_;  // with NsCase::bubble_drift on
  MomentumPredictor momentum_;
  PressureProjection projection_;
  OpenBoundaryValues open_values_;
  std::array<Eigen::VectorXd, 3> predicted_;
  std::array<Eigen::VectorXd, 3> passed_water_;
  AirTerms air_terms_;
  std::vector<VentPatch> vent_patches_;
  // The faces of the stream sides: axis, index, centre and the z extent of their row (the
  // part below the sea's surface takes the wave's velocity, NsCase::sea_wave_velocity).
  struct StreamFace {
    int axis = 0, face = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double z_low = 0.0, z_high = 0.0;
  };
  std::vector<StreamFace> stream_faces_;
  double clipped_water_ = 0.0;
  double time_ = 0.0;
  double last_step_ = 0.0;
  long step_count_ = 0;
};

// Cell-average of a point water-fraction function over subsamples^D points per cell.
Eigen::VectorXd initial_volume_fraction(const RectilinearGrid& grid,
                                        const std::function<double(const Eigen::Vector3d&)>& water,
                                        int subsamples);

}  // namespace seaflood::ns
