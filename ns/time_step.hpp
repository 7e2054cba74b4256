// Time-step selection: the cell Courant limit of thesis Eq. (5.15) within [min, max] bounds,
// and the stability limit of the explicit viscous term; or a fixed step.
#pragma once

#include "ns/face_topology.hpp"
#include "ns/fluid_properties.hpp"
#include "ns/grid.hpp"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace seaflood::ns {

struct TimeStepControl {
  double courant_limit = 0.25;  // Co_lim of Eq. (5.15); 0.25 as Ubbink recommends (Sec. 7.1.1)
  // The limit of the cells deep in air (deep_air_cells), whose momentum the predictor
  // advects first-order upwind: forward Euler with upwind values is bounded up to Co = 1,
  // with the van Leer TVD values only up to Co = 1 / (1 + psi_max / 2) = 0.5. So air that
  // is fast far from the water (a hold breathing through its damage) need not set the step.
  // 0: off, every cell takes courant_limit and the TVD scheme.
  double air_courant_limit = 0.0;
  double min_step = 1e-7;   // s; a Courant-limited step below this is a blow-up
  double max_step = 1e-2;   // s
  double fixed_step = 0.0;  // s; > 0: use this step (still checked against Co <= 1)
};

// Largest cell Courant rate max_q sum_f max(E_f, 0) / V_q (1/s) over outflows and inflows.
double max_courant_rate(const RectilinearGrid& grid, const FaceTopology& faces,
                        const std::array<Eigen::VectorXd, 3>& velocity);

// The same, split: over the cells flagged in deep_air, and over all the other fluid cells.
struct CourantRates {
  double other = 0.0;     // 1/s
  double deep_air = 0.0;  // 1/s
};
CourantRates courant_rates(const RectilinearGrid& grid, const FaceTopology& faces,
                           const std::array<Eigen::VectorXd, 3>& velocity,
                           const std::vector<unsigned char>& deep_air);

// Alpha below which a cell counts as air for deep_air_cells: 1% of water, a density under
// 11 kg/m^3 against the water's 1000, whose momentum carries no load. Not 1e-6: the air
// over the waves in a damage opening holds wisps of 1e-4 to 1e-3 (numerical diffusion of
// the interface), and at that bound the fastest air cells of the prr1-like case in waves
// were all "near water" (docs/validation/cfd-coupling.md).
inline constexpr double kDeepAirAlpha = 0.01;

// 1 for each fluid cell deep in air: its alpha and that of every face neighbour below
// no_water, and no open face (an open side may carry water in); 0 otherwise. Within one
// step that keeps the other cells at Co <= 0.5, no more than a wisp reaches such a cell.
std::vector<unsigned char> deep_air_cells(const RectilinearGrid& grid, const FaceTopology& faces,
                                          const Eigen::VectorXd& alpha,
                                          double no_water = kDeepAirAlpha);

// Explicit-diffusion limit dt <= h_min^2 / (2 D nu_max), D the number of resolved axes.
double viscous_step_limit(const RectilinearGrid& grid, const FluidProperties& fluids);

// Throws std::invalid_argument for a non-positive Courant limit or inconsistent bounds, and
// std::runtime_error when the step needed falls below min_step (a velocity blow-up).
// deep_air (deep_air_cells, used with control.air_courant_limit > 0): those cells take the
// air limit; without it every cell takes courant_limit.
double choose_time_step(const RectilinearGrid& grid, const FaceTopology& faces,
                        const std::array<Eigen::VectorXd, 3>& velocity,
                        const FluidProperties& fluids, const TimeStepControl& control,
                        const std::vector<unsigned char>* deep_air = nullptr);

}  // namespace seaflood::ns
