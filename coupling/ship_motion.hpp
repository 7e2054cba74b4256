// The 5-DOF Cummins equation of the ship in waves (thesis Eq. D.26 with C.5-C.14), linearised
// about the strip-theory reference point, integrated by CVODE onto a fixed output grid.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/floodwater_model.hpp"
#include "coupling/ode_integrator.hpp"
#include "coupling/radiation_memory.hpp"
#include "seakeeping/dof.hpp"
#include "seakeeping/hull.hpp"
#include "seakeeping/hydro_database.hpp"
#include "seakeeping/hydrostatics.hpp"
#include "seakeeping/ikeda_roll_damping.hpp"
#include "seakeeping/wave_field.hpp"

namespace seaflood::coupling {

// The equation and its linearisation
// -----------------------------------
// Unknowns x = (sway, heave, roll, pitch, yaw) of the reference point O of strip theory
// (strip_theory.hpp: centreline, design waterline, amidships; earth-aligned axes; roll port
// up, pitch bow down, yaw bow to port), as in the frequency-domain model
// (frequency_response.hpp). Surge is left out (Appendix D.3). Solved:
//   (M + A(inf)) x'' = F_B+FK(x, t) + F_G(x) + F_D(t) - mu(t) + F_visc(x') + F_W(t, x, x')
// - M = rigid_body_mass(hull) about O, A(inf) from the database (Eq. D.26 with the mass
//   matrix of Eq. 6.26 moved from G to O by the parallel-axis terms).
// - Linearisation: the Euler angles are small, so the angular velocity is the rate of the
//   angles and the gyroscopic term of Eq. 6.24 (lambda_jkl, second order in the rates) is
//   dropped; the equations are written in the earth-aligned frame at O, so M and A(inf) are
//   constant. The restoring and incident-wave loads are NOT linearised: F_B+FK is the
//   pressure integral on the instantaneous wetted surface (seakeeping::WaveLoads, Eqs.
//   6.19-6.21) at the pose x, its ship-axes force and moment about O turned to earth axes
//   by R(roll, pitch, yaw); F_G is the weight m g at G, its moment about O taken with the
//   turned arm R rG. At rest at the design condition F_B+FK + F_G = 0.
// - F_D: diffraction from the database, sum over wave components of
//   Re(F_D(w, heading) zeta e^{i (w t - s)}) with s the component's phase (wave_field.hpp:
//   eta at the origin is zeta cos(w t - s), so s = 0 puts a crest at O at t = 0, the
//   convention of strip_theory.hpp); F_D is linear in omega between database frequencies.
// - mu = int_0^t K(t - s) x'(s) ds (Eq. C.5, K from Eq. C.14) by the fitted state-space
//   model (radiation_memory.hpp) whose states are appended to the ODE state.
// - F_visc: roll moment -B1 phi' - B2 |phi'| phi' (Ikeda, Himeno 1981).
// - F_W: the floodwater model's load (floodwater_model.hpp).
//
// - The database condition: A(inf), K and F_D are interpolated at ONE (draft, heel)
//   condition given in the options, normally the run's equilibrium (database_condition.hpp);
//   they are held there during the run. Re-interpolating at the instantaneous draft and
//   heel would change the memory model's matrices along the run (a state-space fit per
//   step); for the small motions about an equilibrium that the RAO and decay cases study
//   the mean condition is the consistent linearisation (docs/architecture.md).
// - F_W may carry a mass matrix (the floodwater's inertia moving with the ship), added to
//   M + A(inf) at every evaluation (a 5x5 solve), and ODE states of its own.
//
// Forward speed U0 (ShipMotionOptions::speed; thesis Sec. 6.1: the reference frame moves
// with the ship at U0, the motions are oscillations about it): the speed terms of STF 1970
// that apply_forward_speed() adds to A(w) and B(w) (strip_theory.hpp; transom terms left
// out), carried into the time domain exactly. With T_v (heave <- pitch: +1, sway <- yaw: -1)
// and T_w (pitch <- heave: -1, yaw <- sway: +1) the frequency-domain force of a motion x is
//   -U [K(iw) T_v x + A(inf) T_v x'] - U T_w [K(iw) x + A(inf) x']
//   - U^2 T_w [A(inf) T_v x + K(iw) T_v x / (iw)],
// K(iw) = B(w) + iw (A(w) - A(inf)) the memory kernel's transform (Eq. C.11). The terms in
// A(inf) are a damping and a stiffness; the convolutions of K with x and with its integral
// are the same fitted state-space model driven by the displacement (T_v x, and x) instead of
// the velocity, and K(s)/s = (c a^-1)(s - a)^-1 b because K(0) = 0 (the fit's P(0) = 0), so
// the integral needs no states of its own. Displacements are taken from the initial pose.
// The wave is seen from the advancing frame (IncidentWave::frame_speed): the exact-surface
// Froude-Krylov load and the floodwater's sea meet each component at its encounter
// frequency w_e = w - K U cos(heading), the radiation memory is frequency-free, and the
// diffraction is solved at w_e by strip theory at the held condition (the sections at w_e,
// the incident potential at K, the w_j speed terms of Eq. D.21 for pitch and yaw), as the
// frequency domain's. A component met at w_e <= 0 (overtaken in following seas) is refused:
// STF's strip theory at speed is written for w_e > 0. The Ikeda
// damping takes the speed through IkedaInput::speed (its lift and eddy components). At
// speed the yaw has the Munk moment's negative stiffness U^2 A22 and potential flow no
// course stability: a free yaw needs a station-keeping yaw spring above it (refused
// otherwise).
//
// Not done here (documented limits):
// - Forward speed with held coefficients only (not the database approach), at a positive
//   encounter frequency.
// - The diffraction force is that of the ship at its current horizontal position, at zero
//   heel and angles (linear theory); with sway free it moves with the ship's drift.
// - Station keeping (optional): a soft spring-damper on sway and yaw, like the soft mooring
//   of a model basin, with a natural period far above the wave periods; it holds the ship
//   against the mean second-order drift that the exact-surface Froude-Krylov load carries.
//   The sway spring acts at the height of G, as a basin attaches its mooring lines near the
//   centre of gravity: attached at O (the waterline), its damper resists the sway that
//   rolling about a centre near G gives O, and shifts the roll phase by 10 deg.
// - Heading must be one of the database's headings.

using seakeeping::kDofs;
using seakeeping::Matrix5d;
using seakeeping::Vector5d;

struct ViscousRollDampingOptions {
  enum class Kind { none, ikeda, given };
  Kind kind = Kind::none;
  // kind == ikeda: B1, B2 from ikeda_roll_damping(hull, ikeda, omega, amplitude), the
  // tangent linearisation at the expected roll amplitude and frequency.
  double omega = 0.0;          // rad/s, e.g. the natural roll frequency
  double amplitude_rad = 0.0;  // expected roll amplitude
  seakeeping::IkedaInput ikeda;
  // kind == given: moment = -b1 phi' - b2 |phi'| phi'.
  double b1 = 0.0;  // N m s
  double b2 = 0.0;  // N m s^2
};

struct ShipMotionOptions {
  // Condition at which the database is interpolated: draft (m above the baseline at x = 0;
  // NaN: the hull's design draft) and heel (rad).
  double condition_draft = std::numeric_limits<double>::quiet_NaN();
  double condition_heel = 0.0;
  StateSpaceOptions radiation;  // fit of the memory kernel
  // A model fitted before (to the same condition) is used as given instead of fitting.
  std::optional<RadiationStateSpace> radiation_model;
  bool radiation_memory = true;  // false: mu = 0 (only for checks)
  bool diffraction = true;
  ViscousRollDampingOptions viscous;
  // Frozen DOFs keep their initial displacement and zero velocity.
  std::array<bool, kDofs> free = {true, true, true, true, true};
  // The wave amplitudes (incident and diffraction) are ramped from zero by
  // r(t) = (1 - cos(pi t / ramp)) / 2 over [0, ramp] (0: no ramp) to start without a
  // large transient.
  double wave_ramp_time = 0.0;  // s
  seakeeping::WaveLoadOptions wave_loads;
  // Soft station keeping of sway (at the height of G) and yaw (0: off): natural period T_s
  // (s) of each with its own mass (M + A(inf)), damping ratio zeta_s; F = -C (y - y0) - B y',
  // C = m (2 pi / T_s)^2, B = 2 zeta_s sqrt(C m). At wave frequency w it changes the sway
  // response by about (2 pi / (T_s w))^2 and 2 zeta_s 2 pi / (T_s w) (1.1% and 1.0% at
  // T_s = 200 s, zeta_s = 0.2, w = 0.3 rad/s).
  double station_keeping_period = 0.0;  // s
  double station_keeping_damping = 0.2;
  OdeOptions ode;  // state: x (5), x' (5), radiation states
  // The database approach (thesis Sec. 6.1; Letizia 1996, Jasionowski 2001): A(inf), the
  // memory kernel K(t) and the diffraction force at the instantaneous draft and heel,
  // bilinear between the database's conditions, instead of held at condition_draft/heel.
  // The memory of each condition is its own state-space model driven by the same velocity,
  // and the force is their outputs blended with the weights of the current condition:
  // mu(t) = sum_i w_i(c(t)) int K_i(t - tau) x'(tau) dtau, which is the convolution with the
  // bilinearly interpolated kernel K(t - tau; c(t)) exactly. The pose must stay inside the
  // database's drafts and heels (the weights are clamped at its edges; ShipSimulation stops
  // the run when an output sample leaves them).
  bool instantaneous_coefficients = false;
  // Memory model of each database condition, index HydroDatabase::condition_index (fitted
  // before); empty: fitted here from the untrimmed data.
  std::vector<RadiationStateSpace> condition_models;
  // BDF's Newton matrix from the structure of the equation (ShipMotion::jacobian) instead of
  // CVODE's difference quotients of the whole right-hand side; false only for checks. The
  // model and the solution are the same (to the solver's tolerance), only cheaper.
  bool analytic_jacobian = true;
  // Forward speed U0 (m/s, >= 0; the header's "Forward speed"): any heading met at a
  // positive encounter frequency, held coefficients. The wave must be given in the ship's
  // advancing frame (IncidentWave::frame_speed = speed).
  double speed = 0.0;
  // The section BEM (panels) for the diffraction at speed, solved here at the encounter
  // frequencies (the database's is at zero speed); rho and g are the hull's. As the
  // database's (DatabaseSpec::bem) for a consistent model.
  seakeeping::BemOptions bem;
};

struct ShipMotionInitial {
  Vector5d x = Vector5d::Zero();  // m, rad
  Vector5d v = Vector5d::Zero();  // m/s, rad/s
};

// Generalised loads (sway, heave force N; roll, pitch, yaw moment N m, about O, earth
// axes) split the way thesis Sec. 9.3.2 reports them; they sum to M x'' (M the ship's mass).
struct LoadBreakdown {
  Vector5d hydrostatic = Vector5d::Zero();      // buoyancy in calm water + weight
  Vector5d wave_excitation = Vector5d::Zero();  // Froude-Krylov (exact surface) + diffraction
  Vector5d radiation = Vector5d::Zero();        // -A(inf) x'' - mu + viscous roll
  Vector5d floodwater = Vector5d::Zero();       // F_W - M_W x''
};

// One output sample of the run.
struct ShipMotionSample {
  double t = 0.0;
  Vector5d x, v, a;  // displacement, velocity, acceleration (m, rad, /s, /s^2)
  LoadBreakdown loads;
  std::vector<double> floodwater;  // the model's output_columns() values
};

// Output on the fixed grid t_k = k dt, k = 0..n (whatever CVODE's internal steps).
struct ShipMotionResult {
  std::vector<double> t;
  std::array<std::vector<double>, kDofs> x;  // per DOF, m or rad
  std::array<std::vector<double>, kDofs> v;  // per DOF, m/s or rad/s
  long steps = 0;
  long rhs_evaluations = 0;       // CVODE's, without those of its difference-quotient Jacobians
  long jacobian_evaluations = 0;  // Jacobians of the Newton matrix
  // Steps repeated because the local error test failed, and Newton iterations that did
  // not converge: many of them point to a right-hand side that is not smooth.
  long error_test_failures = 0;
  long convergence_failures = 0;
};

// Checkpoints of a coupled run (a floodwater model with a solver of its own, CFD): at the
// end of a coupling step the ODE solver restarts anyway (run_coupled), so the ODE state,
// the last motion and the model's own state (FloodwaterModel::save_state) are all that a
// run needs to continue exactly as it would have.
struct CouplingState {
  std::size_t step = 0;     // coupling steps done: the time is step * coupling_step
  Eigen::VectorXd y;        // the ODE state (motions, radiation states, the model's states)
  ShipKinematics previous;  // the motion at that time (what the next advance starts from)
};
struct CouplingCheckpoint {
  // Called after every `every` coupling steps that end on an output sample (the sample
  // has been delivered) and after the last step; 0: only after the last.
  std::size_t every = 0;
  std::function<void(const CouplingState&)> write;
  // Continue from this state (the model's own state restored already) instead of t = 0:
  // no start(), and no sample at the state's time (it was delivered before).
  const CouplingState* resume = nullptr;
};

// Thrown for a free yaw at forward speed whose yaw spring is below the Munk moment's
// negative stiffness (see the forward-speed notes above): the case's station keeping, not
// its waves or database, is what to change.
class UnstableYawError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ShipMotion {
 public:
  // The hull, database and floodwater model must outlive the ShipMotion. Throws
  // std::invalid_argument on a database whose condition, heading or frequencies cannot
  // serve the wave, or a heading not in the database; UnstableYawError (one) for a free yaw
  // that the Munk moment makes unstable.
  ShipMotion(const seakeeping::Hull& hull, const seakeeping::HydroDatabase& db,
             const seakeeping::IncidentWave& wave, FloodwaterModel& floodwater,
             ShipMotionOptions options = {});
  ~ShipMotion();
  ShipMotion(const ShipMotion&) = delete;
  ShipMotion& operator=(const ShipMotion&) = delete;

  // Integrates from t = 0 (or the checkpoint's time) to t_end and samples every dt.
  ShipMotionResult run(const ShipMotionInitial& initial, double t_end, double dt);
  // The same, handing each sample to `observer` as it is reached (a run that stops on an
  // error has delivered every sample before it); returns the solver statistics in
  // ShipMotionResult with empty time series.
  ShipMotionResult run(const ShipMotionInitial& initial, double t_end, double dt,
                       const std::function<void(const ShipMotionSample&)>& observer,
                       const CouplingCheckpoint* checkpoint = nullptr);

  // Right-hand side pieces, public for checks: the generalised force at (t, x, x') with the
  // radiation memory force mu given.
  Vector5d restoring_and_froude_krylov(double t, const Vector5d& x);  // F_B+FK + F_G
  // At the ship's current sway position y (m): each component's phase follows the ship's
  // mean position, K y sin(heading) (linear theory about the current position).
  Vector5d diffraction(double t, double sway = 0.0) const;
  double viscous_roll_moment(double roll_rate) const;

  // M + A(inf) at the held condition (instantaneous_coefficients: at the initial pose).
  const Matrix5d& mass_matrix() const { return mass_; }
  // Draft (m above the baseline at x = 0) and heel (rad) of the pose x, as the database
  // and the equilibrium define them.
  std::pair<double, double> condition_of(const Vector5d& x) const;
  const Matrix5d& rigid_body_mass() const { return rigid_mass_; }
  const RadiationStateSpace& radiation() const { return ss_; }  // fitted memory model

  // df/dy of the ODE at (t, y) (fy = f(t, y), increment per component as OdeJacobian):
  // x' = v and the radiation states' rates (x_r' = A x_r + B v, their force -C x_r through
  // the mass matrix) exactly; the columns of x, v and the floodwater states by forward
  // differences of the accelerations and floodwater rates, so that the pose-dependent
  // floodwater mass is included. Valid once run() has sized the state (public for checks).
  void jacobian(double t, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<const Eigen::VectorXd> fy,
                Eigen::Ref<const Eigen::VectorXd> increment, Eigen::Ref<Eigen::MatrixXd> jac);
  // The station keeping as a linear spring and damper (force -K (x - x0) - B x', 5 x 5: sway
  // at the height of G, so with roll terms; yaw), for a frequency-domain twin
  // (seakeeping::RaoOptions::mooring_stiffness).
  Matrix5d station_stiffness() const { return station_matrix(station_c_); }
  Matrix5d station_damping() const { return station_matrix(station_b_); }
  double roll_b1() const { return b1_; }
  double roll_b2() const { return b2_; }

 private:
  struct DiffractionComponent {
    double amplitude, omega, phase, wavenumber, heading;
  };
  // The coefficients of one database condition (held: the one interpolated condition).
  struct ConditionNode {
    Matrix5d added_mass_inf = Matrix5d::Zero();
    std::vector<seakeeping::Vector5cd> diffraction;  // per wave component, per unit amplitude
    Eigen::Index first_state = 0, states = 0;        // its block of the radiation states
    Eigen::MatrixXd c;                               // 5 x states: mu_i = c x_r,i
  };
  // Bilinear weights of (up to four) nodes at a pose.
  struct Weights {
    std::array<std::size_t, 4> node{};
    std::array<double, 4> w{};
    int n = 0;
  };
  // The forward-speed terms (header, "Forward speed"), once the zero-speed model is built.
  void set_up_speed();
  Matrix5d station_matrix(const Vector5d& coefficient) const;
  Weights weights_for(double draft, double heel) const;
  Weights weights_at(const Vector5d& x) const;
  Vector5d diffraction(double t, double sway, const Weights& wts) const;
  // The generalised force's terms at a state and the free DOFs' accelerations they give.
  struct Terms {
    Vector5d diff, radiation, station;
    Matrix5d added_mass_inf = Matrix5d::Zero();  // at this pose
    FloodwaterLoads w;
    Vector5d a = Vector5d::Zero();  // acceleration (zero for frozen DOFs)
  };
  // Terms at (t, x, v, radiation states xr, floodwater states s) with F_B+FK + F_G =
  // restoring_fk given; writes the floodwater rates into sdot.
  void accelerations(double t, const Vector5d& x, const Vector5d& v, const Vector5d& restoring_fk,
                     Eigen::Ref<const Eigen::VectorXd> xr, Eigen::Ref<const Eigen::VectorXd> s,
                     Eigen::Ref<Eigen::VectorXd> sdot, Terms& terms);
  // ydot from y; `sample` (optional) receives the load breakdown at this state.
  void rhs(double t, Eigen::Ref<const Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> ydot,
           ShipMotionSample* sample = nullptr);
  double ramp(double t) const;
  ShipMotionResult run_coupled(CvodeIntegrator& ode, const Eigen::VectorXd& y0, std::size_t samples,
                               double dt,
                               const std::function<void(const ShipMotionSample&)>& observer,
                               const CouplingCheckpoint* checkpoint);

  const seakeeping::Hull& hull_;
  seakeeping::IncidentWave wave_;
  seakeeping::IncidentWave ramped_wave_;  // workspace
  FloodwaterModel& floodwater_;
  ShipMotionOptions options_;
  seakeeping::WaveLoads wave_loads_;
  Matrix5d mass_ = Matrix5d::Zero();
  RadiationStateSpace ss_;
  // Forward speed: the input of the radiation states from the displacement x - x0 (states x
  // 5; empty at zero speed), and the speed terms in A(inf): force -speed_damping_ x' -
  // speed_stiffness_ (x - x0).
  Eigen::MatrixXd speed_input_;
  Matrix5d speed_damping_ = Matrix5d::Zero(), speed_stiffness_ = Matrix5d::Zero();
  std::vector<DiffractionComponent> diffraction_;
  std::vector<ConditionNode> nodes_;  // held: one; instantaneous: every database condition
  std::vector<double> node_drafts_, node_heels_;  // the instantaneous grid (m, rad)
  double b1_ = 0.0, b2_ = 0.0;
  std::vector<int> free_dofs_;
  Eigen::MatrixXd free_mass_inverse_;  // (M + A(inf)) restricted to the free DOFs, inverted
  Matrix5d rigid_mass_ = Matrix5d::Zero();
  Matrix5d added_mass_inf_ = Matrix5d::Zero();
  Vector5d station_c_ = Vector5d::Zero(), station_b_ = Vector5d::Zero();  // per DOF
  Vector5d x0_ = Vector5d::Zero();  // initial position (station-keeping reference)
  double station_height_ = 0.0;     // m, G above O (the sway spring's point)
  std::size_t flood_offset_ = 0;    // index of the floodwater states in the ODE state
};

}  // namespace seaflood::coupling
