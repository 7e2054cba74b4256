// A case of kind "tank" (scenarios/*.toml): the NS solver alone on a fixed or prescribed-
// moving tank, with its monitors and output settings, read strictly from TOML.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ns/ns_case.hpp"
#include "ns/solver.hpp"

namespace seaflood::coupling {

// A monitor written to monitors.csv, one column per value, named after the monitor.
struct MonitorSpec {
  enum class Kind {
    kHeight,       // water height on the vertical line at (x, y): integral of alpha dz, m
    kPressure,     // pressure at the point (x, y, z), Pa
    kVolume,       // water volume, m^3 (per metre of y in 2-D)
    kFront,        // foremost wetted point on the floor (alpha > 0.5), m
    kForce,        // pressure force on a wall side within a box, N (columns .fx .fy .fz)
    kWallLoad,     // force and moment about `about` on the wall faces in a box (on `side` if
                   // given): N and N m, columns .fx .fz .my in 2-D, .fx .fy .fz .mx .my .mz in 3-D
    kWater,        // water volume and centroid (of the cells whose centres lie in the box, if
                   // one is given): .volume (m^3), .xc (.yc in 3-D) .zc (m)
    kFlow,         // flow into the domain through an open side (box): .q (volume), .qw (water),
                   // m^3/s
    kSectionFlow,  // flow along +`normal` through the interior faces of the grid plane
                   // nearest `at` (box on the other axes), e.g. an opening in a plate: .q
                   // (volume), .qw (water, donor-cell alpha), m^3/s
    kVent,         // air outflow through the named [[vent]], m^3/s (negative: drawn in)
  };
  std::string name;
  Kind kind = Kind::kHeight;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  ns::Side side = ns::Side::kXMax;  // kForce, kFlow; kWallLoad when has_side
  bool has_side = true;
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(-1e300),
                  upper = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d about = Eigen::Vector3d::Zero();  // kWallLoad, m
  int axis = 2;                                     // kSectionFlow: the plane's normal
  double at = 0.0;                                  // kSectionFlow: the plane's position, m
  std::string vent;                                 // kVent: the vent's name
};

// A box of initial water (the initial water is the union of the boxes), m.
struct WaterBox {
  Eigen::Vector3d lower, upper;
};

// A box of solid cells (bulkheads, decks, obstacles): every cell whose centre lies in it, m.
struct SolidBox {
  Eigen::Vector3d lower, upper;
};

// A zero-thickness wall ([[plate]]): the faces normal to `axis` on the grid's node plane
// nearest `at`, whose centres lie in the box [lower, upper] on the two other axes.
struct PlateSpec {
  int axis = 2;
  double at = 0.0;
  Eigen::Vector3d lower, upper;
};

// Prescribed frame motion: none, or the horizontal oscillation x_frame = amplitude sin(w t)
// (Liu and Lin's sloshing: amplitude -0.005 m for x = -a sin(w t)).
struct MotionSpec {
  std::string type = "none";
  double amplitude = 0.0;  // m
  double omega = 0.0;      // rad/s
};

// [waves]: a regular deep-water wave of the sea beyond the hydrostatic sides (thesis Sec.
// 6.1.6, Eq. 6.20; issue 5's incident-wave side): each side's column faces the wave's
// elevation above the calm level (the sides' common *_level) and, below it, the wave's
// pressure decaying as e^{K Z}, so the water it drives in moves as the wave does
// (hydrostatic_side.hpp, tests/ns/verification_wave_inflow.cpp). Height 0: none.
struct WaveSpec {
  double height = 0.0;      // m, crest to trough
  double omega = 0.0;       // rad/s
  double heading = 0.0;     // rad, 0: travelling towards +x, pi: towards -x
  double ramp = 0.0;        // s, the half-cosine ramp of its amplitude from t = 0
  double calm_level = 0.0;  // m, z of the calm surface (the hydrostatic sides' level)
};

struct TankScenario {
  std::filesystem::path source;
  std::string title;
  // Grid: per-axis extents and cell counts (2-D: y has one cell of width 1 m), equally
  // spaced unless `nodes` gives an axis's node coordinates (m, strictly increasing; then
  // lower/upper/cells are its first and last node and its interval count).
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero();
  std::array<int, 3> cells{1, 1, 1};
  std::array<std::vector<double>, 3> nodes;
  ns::FluidProperties fluids;
  ns::DomainBoundaries boundaries;
  std::vector<WaterBox> water;
  std::vector<SolidBox> solids;
  std::vector<PlateSpec> plates;
  MotionSpec motion;
  WaveSpec waves;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  ns::TimeStepControl time_step;
  ns::PressureSolverKind pressure_solver = ns::PressureSolverKind::kCholmod;
  ns::CicsamAdvection::FaceScheme vof_scheme = ns::CicsamAdvection::FaceScheme::kCicsam;
  ns::CicsamAdvection::TimeScheme vof_time = ns::CicsamAdvection::TimeScheme::kExplicit;
  ns::FaceWeight face_weight = ns::FaceWeight::kLevel;
  ns::ForcingTime forcing_time = ns::ForcingTime::kStepStart;  // [numerics] forcing
  ns::BubbleDrift bubble_drift;  // [numerics] bubble_rise_m_s (ns/bubble_drift.hpp; 0: off)
  // [air] (model, atmospheric_pressure_pa, gamma) and [[vent]] tables: trapped air
  // (ns/ns_case.hpp, docs/validation/ns-trapped-air.md).
  ns::AirSettings air;
  double end_time = 1.0;          // s
  double output_every = 0.01;     // s, monitors.csv
  double vtk_every = 0.0;         // s, 0 = no VTK
  double checkpoint_every = 0.0;  // s, 0 = only at the end
  std::vector<MonitorSpec> monitors;

  // The NS case this scenario describes.
  ns::NsCase ns_case() const;
  ns::RectilinearGrid grid() const;  // uniform, or from `nodes`
};

// Reads a scenario file, after applying the `--set key=value` overrides. Unknown keys,
// wrong types, negative sizes, a probe outside the domain, an unknown scheme or boundary
// name: core::InputError naming the file, line and key.
TankScenario read_tank_scenario(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides = {});

// Every setting, defaults included, as a commented TOML document (resolved.toml): it
// reads back to the same scenario.
std::string resolved_toml(const TankScenario& scenario);

// The monitors.csv columns after "t": one per single-valued monitor, `<name>.<value>` for
// the others (force: .fx .fy .fz; wall_load, water, flow: see MonitorSpec::Kind).
std::vector<std::string> monitor_columns(const TankScenario& scenario);
// The values of those columns for the solver's present state.
std::vector<double> evaluate_monitors(const TankScenario& scenario, const ns::Solver& solver);

// The kind of a scenario file ("tank" or "ship"), for the command line to dispatch on.
std::string scenario_kind(const std::filesystem::path& file);

}  // namespace seaflood::coupling
