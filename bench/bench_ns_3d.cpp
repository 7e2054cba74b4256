// Cost of a 3-D time step and of its pressure solve on the Kleefsman et al. (2005) dam break
// (thesis Sec. 7.1.2; tank 3.22 x 1 x 1 m, box obstacle) at a chosen cell count: a plain
// timing executable, one configuration per process so that its peak memory is its own.
//
//   bench_ns_3d --cells 100000 --solver cg_mg --steps 10 [--t-start 0.3] [--solve-only]
//               [--rolling]
//
// Prints: cells, the time of each phase, microseconds per cell per time step, pressure
// iterations per step, peak RSS above the process's start (KB per cell), and a
// comparison of the three pressure solvers on one system taken from the last step:
// time per solve from a warm start (the previous pressure) and from zero, iterations.
// --solve-only skips the time steps' timing; --compare lists the solvers to compare
// (default: the --solver one only, e.g. --compare cholmod,cg,cg_mg). --rolling puts the
// tank in a frame that rolls about its x axis (10 deg at 0.5 rad/s, about the tank's centre),
// so that the step pays for the rotating frame's terms of Eq. (E.4) as a ship's CFD does.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "ns/aggregation_multigrid.hpp"
#include "ns/projection.hpp"
#include "ns/solver.hpp"

namespace ns = seaflood::ns;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KB on Linux
}

ns::PressureSolverKind parse_kind(const std::string& name) {
  if (name == "cholmod") return ns::PressureSolverKind::kCholmod;
  if (name == "cg") return ns::PressureSolverKind::kConjugateGradient;
  if (name == "cg_mg") return ns::PressureSolverKind::kMultigridConjugateGradient;
  std::cerr << "unknown solver '" << name << "' (cholmod | cg | cg_mg)\n";
  std::exit(2);
}

// Kleefsman et al. (2005) / SPHERIC Test 2 in the coordinates of
// scenarios/dambreak-kleefsman-3d.toml: water x in [1.992, 3.22], z < 0.55; box
// x in [0.6635, 0.8245], y in [0.2955, 0.6985], z < 0.161; open top. Uniform cells of the
// size that gives about `target_cells` cells.
ns::NsCase kleefsman_case(double target_cells, ns::PressureSolverKind kind, bool rolling) {
  const double cell = std::cbrt(3.22 / target_cells);
  const int nx = static_cast<int>(std::lround(3.22 / cell));
  const int ny = static_cast<int>(std::lround(1.0 / cell));
  ns::NsCase c{ns::RectilinearGrid::uniform({0, 0, 0}, {3.22, 1.0, 1.0}, {nx, ny, ny})};
  for (int k = 0; k < ny; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector3d p = c.grid.cell_centre(i, j, k);
        if (p.x() >= 0.6635 && p.x() <= 0.8245 && p.y() >= 0.2955 && p.y() <= 0.6985 &&
            p.z() <= 0.161)
          c.grid.set_solid(i, j, k);
      }
  c.boundaries[ns::Side::kZMax] = ns::BoundaryKind::kAtmosphere;
  c.initial_water = [](const Eigen::Vector3d& p) {
    return p.x() >= 1.992 && p.z() <= 0.55 ? 1.0 : 0.0;
  };
  c.initial_subsamples = 2;
  c.time_step.courant_limit = 0.25;
  c.time_step.max_step = 2e-3;
  c.pressure_solver = kind;
  if (rolling) {
    // phi(t) = phi0 sin(w t): angular velocity and acceleration about x, gravity turned.
    const double phi0 = 10.0 * 3.14159265358979 / 180.0, w = 0.5;
    c.frame_motion = [=](double t) {
      ns::FrameMotion m;
      const double phi = phi0 * std::sin(w * t);
      m.angular_velocity = Eigen::Vector3d(phi0 * w * std::cos(w * t), 0, 0);
      m.angular_acceleration = Eigen::Vector3d(-phi0 * w * w * std::sin(w * t), 0, 0);
      m.gravity = Eigen::Vector3d(0, -9.81 * std::sin(phi), -9.81 * std::cos(phi));
      return m;
    };
    c.frame_origin = Eigen::Vector3d(1.61, 0.5, 0.5);
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  double cells = 1e5, t_start = 0.0;
  int steps = 10;
  bool solve_only = false, rolling = false;
  std::string solver_name = "cg_mg", compare;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::cerr << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--cells") {
      cells = std::stod(value());
    } else if (arg == "--steps") {
      steps = std::stoi(value());
    } else if (arg == "--t-start") {
      t_start = std::stod(value());
    } else if (arg == "--solver") {
      solver_name = value();
    } else if (arg == "--compare") {
      compare = value();
    } else if (arg == "--solve-only") {
      solve_only = true;
    } else if (arg == "--rolling") {
      rolling = true;
    } else {
      std::cerr << "usage: bench_ns_3d --cells N --solver cholmod|cg|cg_mg --steps K"
                   " [--t-start T] [--solve-only] [--compare a,b,c] [--rolling]\n";
      return 2;
    }
  }
  if (compare.empty()) compare = solver_name;
  const long rss_start = peak_rss_kb();

  auto start = Clock::now();
  ns::Solver solver(kleefsman_case(cells, parse_kind(solver_name), rolling));
  const double setup_s = seconds_since(start);
  const auto& grid = solver.grid();
  const double n_cells = grid.cell_count();
  std::printf("grid %d x %d x %d = %.0f cells (dx = %.4f m), solver %s\n", grid.cells(0),
              grid.cells(1), grid.cells(2), n_cells, 3.22 / grid.cells(0), solver_name.c_str());
  std::printf("set-up incl. the t = 0 projection: %.2f s (pressure statistic %ld)\n", setup_s,
              solver.pressure_solver().statistic());

  if (t_start > 0.0) {
    start = Clock::now();
    solver.advance_to(t_start);
    std::printf("advanced to t = %.3f s: %ld steps in %.1f s\n", solver.time(), solver.step_count(),
                seconds_since(start));
  }
  if (!solve_only) {
    long iterations = 0;
    const long steps_before = solver.step_count();
    start = Clock::now();
    // CPU time as well as wall time: on a shared machine the wall time includes waits.
    const std::clock_t cpu_start = std::clock();
    for (int s = 0; s < steps; ++s) {
      solver.step();
      iterations += solver.pressure_solver().statistic();
    }
    const double wall = seconds_since(start);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double done = static_cast<double>(solver.step_count() - steps_before);
    std::printf("%d steps to t = %.4f s (dt %.2e s): %.3f s per step, %.3f us per cell-step", steps,
                solver.time(), solver.last_step(), wall / done, wall * 1e6 / (done * n_cells));
    std::printf(" (CPU time: %.3f us per cell-step)", cpu * 1e6 / (done * n_cells));
    if (solver_name != "cholmod")
      std::printf(", %.1f pressure iterations per step", iterations / done);
    std::printf("\n");
    std::fflush(stdout);
  }
  const long rss_solver = peak_rss_kb();
  std::printf("peak RSS %ld KB, above start %ld KB = %.3f KB per cell\n", rss_solver,
              rss_solver - rss_start, static_cast<double>(rss_solver - rss_start) / n_cells);

  // One pressure system from the current state: u* = u + dt g on the z faces (the body
  // force the predictor adds), the current pressure as the warm start.
  std::array<Eigen::VectorXd, 3> predicted = solver.fields().velocity;
  const double dt = solver.last_step() > 0.0 ? solver.last_step() : 1e-3;
  for (int f = 0; f < grid.face_count(2); ++f) {
    if (solver.face_topology().kind(2, f) != ns::FaceKind::kWall) predicted[2][f] -= 9.81 * dt;
  }
  std::stringstream list(compare);
  std::string name;
  while (std::getline(list, name, ',')) {
    const auto kind = parse_kind(name);
    ns::PressureProjection projection(
        grid, solver.face_topology(),
        ns::make_pressure_solver(kind, solver.ns_case().pressure_tolerance));
    for (int warm = 1; warm >= 0; --warm) {
      // Twice each: the first CHOLMOD solve includes the symbolic analysis.
      for (int repeat = 0; repeat < 2; ++repeat) {
        std::array<Eigen::VectorXd, 3> velocity = predicted;
        Eigen::VectorXd pressure =
            warm ? solver.fields().pressure : Eigen::VectorXd::Zero(grid.cell_count());
        start = Clock::now();
        projection.project(solver.mixture(), dt, velocity, pressure);
        const double t = seconds_since(start);
        std::printf("solve %-8s %s start, pass %d: %.3f s, %.3f us per cell, statistic %ld\n",
                    name.c_str(), warm ? "warm" : "zero", repeat + 1, t, t * 1e6 / n_cells,
                    projection.solver().statistic());
        std::fflush(stdout);
      }
    }
    if (kind == ns::PressureSolverKind::kMultigridConjugateGradient) {
      ns::AggregationMultigrid mg;
      start = Clock::now();
      mg.setup(projection.matrix());
      const double t = seconds_since(start);
      std::printf("multigrid set-up %.3f s, levels", t);
      for (long size : mg.level_sizes()) std::printf(" %ld", size);
      std::printf(", operator complexity %.2f, hierarchy %.1f bytes per cell\n",
                  mg.operator_complexity(), static_cast<double>(mg.memory_bytes()) / n_cells);
    }
    const long rss = peak_rss_kb();
    std::printf("peak RSS after %s: %ld KB (%.3f KB per cell above start)\n", name.c_str(), rss,
                static_cast<double>(rss - rss_start) / n_cells);
  }
  return 0;
}
