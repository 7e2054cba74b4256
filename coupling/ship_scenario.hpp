// A case of kind "ship" (scenarios/*.toml): the ship's 5-DOF motion in calm water or waves
// with a floodwater model, read strictly from TOML; what `seaflood run` and `rao` execute.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seakeeping/dof.hpp"

namespace seaflood::coupling {

struct ShipWaveSpec {
  std::string type = "none";  // none | regular | jonswap | ittc
  double height = 0.0;        // m, regular: H = 2 zeta; irregular: Hs
  double omega = 0.0;         // rad/s (regular)
  double heading_deg = 90.0;  // deg, 90: beam seas from port (wave_field.hpp)
  double phase_deg = 0.0;     // deg (regular)
  double peak_period = 0.0;   // s, Tp (jonswap) or T1 (ittc)
  double gamma = 3.3;         // jonswap peak enhancement
  int components = 200;
  double omega_min = 0.2, omega_max = 2.0;  // rad/s, irregular band
  long seed = 1;
  double ramp = 0.0;  // s, waves ramped up over this time
};

struct ShipScenario {
  std::filesystem::path source;
  std::string title;
  std::filesystem::path hull;  // hull.toml
  // Database: read from `database_path` if given, else built at the start of the run over
  // `omegas` at the conditions the run needs.
  std::optional<std::filesystem::path> database_path;
  std::vector<double> omegas;  // rad/s
  int panels = 30;
  double memory_fit_error = 0.01;  // target relative L2 error of each state-space entry
  int memory_max_order = 10;       // even, per entry
  // "equilibrium": A(inf), memory and diffraction interpolated at the floating equilibrium
  // and held (the linearisation of RAO and decay studies); "instantaneous": the thesis's
  // database approach, interpolated at the current draft and heel between the conditions
  // equilibrium +- draft_step_m and +- heel_step_deg (a 3 x 3 database, one memory fit
  // each; the steps grow to 1.25 times an initial offset from the equilibrium), or those
  // of the database read from `database_path`.
  std::string coefficients = "equilibrium";
  double draft_step_m = 0.5;
  double heel_step_deg = 5.0;
  // Floodwater.
  std::string floodwater = "none";  // none | frozen | quasi_static | cfd
  std::optional<std::filesystem::path> compartments;
  std::string initial_water = "sea_level";                      // sea_level | given
  std::vector<std::pair<std::string, double>> initial_volumes;  // m^3, by compartment name
  std::vector<std::string> open_openings, closed_openings;      // override the file's flags
  // The cfd model's numerics ([floodwater.cfd]; cfd_floodwater.hpp).
  struct Cfd {
    double cell_m = 0.4;  // largest cell width (the thesis's coarse grid)
    // Local refinement (ns_domain.hpp): cells no wider than opening_cell_m over each open
    // opening of the domain and at the sea's calm surface, growing away by `expansion` per
    // cell up to cell_m. 0: none (a uniform grid of cell_m between the wall planes).
    double opening_cell_m = 0.0;
    double expansion = 1.2;
    double courant = 0.5;  // cell Courant limit (Eq. 5.15)
    // Limit of the cells deep in air, advected upwind (ns::TimeStepControl); 0: as courant.
    // On by default here, where a hold breathing through its damage has the fastest air:
    // 1.2 times fewer NS steps in the prr1-like case in waves, its roll the same to 2e-4 deg
    // (docs/validation/cfd-coupling.md).
    double air_courant = 0.9;
    // Largest NS step, s. On the prr1-like intact-with-water decay on 1 m cells NS steps of
    // 0.05 s give 10% less roll damping than 0.01 s (zeta 0.0198 against 0.0219, wherever in
    // the step the motion is felt; first measured, with the arithmetic face weight, as 0.005
    // against 0.017); on 0.4 m cells 0.02 s moves it by 1% (docs/validation/cfd-coupling.md).
    double max_step_s = 0.01;
    std::string pressure_solver = "cg_mg";  // cholmod | cg | cg_mg
    // Relative residual at which cg and cg_mg stop (not used by cholmod).
    double pressure_tolerance = 1e-8;
    std::vector<std::string> compartments;  // in the domain (empty: those holding water)
    // The sea box around the damage (thesis Fig. 6.1), when an open opening joins a domain
    // compartment to the sea: it reaches this far (m) beyond the damage openings outwards,
    // fore and aft and downwards, and above the design waterline.
    double sea_extent_m = 4.0;
    // The faces' weight (ns/mixture.hpp): "level" (at rest to round-off when heeled) or
    // "arithmetic" (the face density; spurious currents when gravity is oblique to the grid).
    std::string face_weight = "level";
    // The faces an opening's edge cuts (ns_domain.hpp partly_open_faces): "partly_open"
    // (default: open over the share the opening covers, so each opening keeps its own area)
    // or "whole" (open where the face's centre lies in the opening: the records before
    // 2026-12-25, docs/validation/cfd-coupling.md).
    std::string opening_faces = "partly_open";
    // When within each NS step the ship's motion is felt (ns::ForcingTime): "step_start"
    // (t^n), "step_middle" or "step_end" (t^n+1, the leapfrog's).
    std::string forcing = "step_start";
    // The hold's air (ns/ns_case.hpp AirModel): "isothermal" (default), "adiabatic" or
    // "incompressible" (the thesis's, Sec. 5.1). Incompressible air caught at the damage
    // opening's top corner of the damaged prr1-like blew the CFD decay up at 37 s; as an
    // isothermal gas it cushions (docs/validation/cfd-coupling.md).
    std::string air = "isothermal";
    // What inflow through the sea box's open sides meets (ns/boundary_conditions.hpp):
    // "total_pressure" (default: the sea at rest outside) or "static".
    std::string open_inflow = "total_pressure";
    // m/s, the rise of air entrained in the water through it in mixed cells
    // (ns/bubble_drift.hpp): 0 (default) is the thesis's one-fluid model, whose mixture stands.
    double bubble_rise_m_s = 0.0;
  } cfd;
  double coupling_step = 0.02;  // s, [time] coupling_step (cfd only)
  double vtk_every = 0.0;       // s, [time] vtk_every: CFD snapshots for ParaView (0: none)
  // s, [time] checkpoint_every (cfd only): checkpoint.bin, from which `seaflood run
  // --restart` continues (also written at the end; 0: only there).
  double checkpoint_every = 10.0;
  // Waves.
  ShipWaveSpec waves;
  // DOFs and start: free DOFs; initial displacement (NaN entries: the equilibrium's).
  std::array<bool, seakeeping::kDofs> free = {true, true, true, true, true};
  double station_keeping_period = 0.0;  // s, soft sway/yaw spring (0: off; ship_motion.hpp)
  double station_keeping_damping = 0.2;
  // m/s, forward speed U0 along the ship's x (bow): beam seas or calm water (ship_motion.hpp)
  double speed = 0.0;
  seakeeping::Vector5d initial_x;  // sway m, heave m, roll/pitch/yaw rad; NaN = equilibrium
  // Damping.
  std::string viscous_roll = "ikeda";   // ikeda | none | given
  double ikeda_amplitude_deg = 5.0;     // roll amplitude of the Ikeda linearisation
  std::optional<double> ikeda_omega;    // rad/s; default: the wave frequency, or for calm
                                        // water the natural frequency of the database condition
  double roll_b1 = 0.0, roll_b2 = 0.0;  // given: N m s, N m s^2
  bool radiation_memory = true;
  bool diffraction = true;
  // Time.
  double end_time = 100.0;    // s
  double output_every = 0.1;  // s
  // CVODE's tolerances. The absolute one is in the states' own SI units (m, rad, m/s,
  // rad/s; the radiation states have the units of the velocities; floodwater volumes m^3).
  // 1e-7 is far below any motion studied (the small-amplitude RAO checks use 0.01 m
  // waves) and 1e-6 relative moves the RAOs by < 1e-4; tighter, the steps were held by
  // the absolute error of states near zero, not by the motion (docs/architecture.md).
  double rel_tol = 1e-6;
  double abs_tol = 1e-7;
};

// Reads a ship case after the `--set key=value` overrides; paths are relative to the case
// file. core::InputError naming the file, line and key on any bad entry.
ShipScenario read_ship_scenario(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides = {});

// Every setting, defaults included, as TOML (resolved.toml); it reads back to the same case.
std::string resolved_toml(const ShipScenario& scenario);

}  // namespace seaflood::coupling
