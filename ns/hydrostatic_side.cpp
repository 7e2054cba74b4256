// Open-boundary pressure and inflow alpha (see hydrostatic_side.hpp).
#include "ns/hydrostatic_side.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seaflood::ns {

void OpenBoundaryValues::column(const RectilinearGrid& grid, const FluidProperties& fluids,
                                double g, double level, double top_pressure,
                                Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> a) {
  const int nz = grid.cells(2);
  const Eigen::VectorXd& zn = grid.nodes(2);
  const Eigen::VectorXd& zc = grid.centres(2);
  for (int k = 0; k < nz; ++k) a[k] = std::clamp((level - zn[k]) / (zn[k + 1] - zn[k]), 0.0, 1.0);
  auto density = [&](int k) {
    return a[k] * fluids.water_density + (1.0 - a[k]) * fluids.air_density;
  };
  p[nz - 1] = top_pressure + density(nz - 1) * g * 0.5 * (zn[nz] - zn[nz - 1]);
  for (int k = nz - 2; k >= 0; --k) {
    p[k] = p[k + 1] + 0.5 * (density(k) + density(k + 1)) * g * (zc[k + 1] - zc[k]);
  }
}

double atmosphere_pressure(const RectilinearGrid& grid, const FluidProperties& fluids,
                           const Eigen::Vector3d& gravity, const Eigen::Vector3d& x) {
  const Eigen::Vector3d top(0.5 * (grid.nodes(0)[0] + grid.nodes(0)[grid.cells(0)]),
                            0.5 * (grid.nodes(1)[0] + grid.nodes(1)[grid.cells(1)]),
                            grid.nodes(2)[grid.cells(2)]);
  return fluids.air_density * gravity.dot(x - top);
}

OpenBoundaryValues::OpenBoundaryValues(const RectilinearGrid& grid,
                                       const DomainBoundaries& boundaries,
                                       const FluidProperties& fluids,
                                       const Eigen::Vector3d& gravity) {
  build(grid, boundaries, fluids, gravity, nullptr, 0.0, nullptr);
}

OpenBoundaryValues::OpenBoundaryValues(const RectilinearGrid& grid,
                                       const DomainBoundaries& boundaries,
                                       const FluidProperties& fluids,
                                       const Eigen::Vector3d& gravity, const SeaLevel& sea,
                                       double time, const SeaWavePressure& wave) {
  build(grid, boundaries, fluids, gravity, &sea, time, wave ? &wave : nullptr);
}

void OpenBoundaryValues::build(const RectilinearGrid& grid, const DomainBoundaries& boundaries,
                               const FluidProperties& fluids, const Eigen::Vector3d& gravity,
                               const SeaLevel* sea, double time, const SeaWavePressure* wave) {
  total_pressure_inflow_ = boundaries.inflow == OpenInflow::kTotalPressure;
  water_density_ = fluids.water_density;
  air_density_ = fluids.air_density;
  const int nz = grid.cells(2);
  const double g = -gravity.z();
  const bool oblique = std::hypot(gravity.x(), gravity.y()) > 1e-12 * gravity.norm();
  const Eigen::VectorXd& zn = grid.nodes(2);
  for (int side = 0; side < 4; ++side) {
    if (boundaries.kind[side] != BoundaryKind::kHydrostatic) continue;
    hydrostatic_[side] = true;
    if (sea == nullptr && !(boundaries.level[side] == boundaries.level[side])) {
      throw std::invalid_argument("hydrostatic side without a still-water level");
    }
  }
  if (sea == nullptr && !oblique) {
    // Gravity along z and fixed levels: one column per side.
    for (int side = 0; side < 4; ++side) {
      if (!hydrostatic_[side]) continue;
      inflow_alpha_[side].resize(nz);
      pressure_[side].resize(nz);
      column(grid, fluids, g, boundaries.level[side], 0.0, pressure_[side], inflow_alpha_[side]);
    }
    return;
  }
  // Per face: every open side's faces (the top's too when gravity is oblique: its air
  // pressure varies along it).
  const int axes = oblique ? 3 : 2;
  for (int axis = 0; axis < axes; ++axis) {
    face_pressure_[axis].setZero(grid.face_count(axis));
    face_alpha_[axis].setZero(grid.face_count(axis));
  }
  Eigen::VectorXd p(nz), a(nz);
  for (int side = 0; side < 2 * axes; ++side) {
    const BoundaryKind kind = boundaries.kind[side];
    if (!is_open(kind) || (kind == BoundaryKind::kAtmosphere && !oblique)) continue;
    const int axis = side / 2;
    const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
    std::array<int, 3> ijk{};
    ijk[axis] = side % 2 == 1 ? grid.cells(axis) : 0;
    Eigen::Vector3d x;
    x[axis] = grid.nodes(axis)[ijk[axis]];
    if (kind == BoundaryKind::kAtmosphere) {
      for (int m2 = 0; m2 < grid.cells(b2); ++m2)
        for (int m1 = 0; m1 < grid.cells(b1); ++m1) {
          ijk[b1] = m1;
          ijk[b2] = m2;
          x[b1] = grid.centres(b1)[m1];
          x[b2] = grid.centres(b2)[m2];
          face_pressure_[axis][grid.face_index(axis, ijk[0], ijk[1], ijk[2])] =
              atmosphere_pressure(grid, fluids, gravity, x);
        }
      continue;
    }
    const int other = 1 - axis;  // a hydrostatic side's horizontal axis
    for (int m = 0; m < grid.cells(other); ++m) {
      ijk[other] = m;
      x[other] = grid.centres(other)[m];
      const double level = sea != nullptr ? (*sea)(x.x(), x.y(), time) : boundaries.level[side];
      // (the column's top at the atmosphere's pressure there: 0 unless gravity is oblique)
      const double top = atmosphere_pressure(grid, fluids, gravity, {x.x(), x.y(), zn[nz]});
      column(grid, fluids, g, level, top, p, a);
      for (int k = 0; k < nz; ++k) {
        ijk[2] = k;
        const int f = grid.face_index(axis, ijk[0], ijk[1], ijk[2]);
        x[2] = grid.centres(2)[k];
        // (the wave's pressure is the water's: a row in the air of a trough keeps the air's)
        face_pressure_[axis][f] = p[k] + (wave != nullptr ? a[k] * (*wave)(x, time) : 0.0);
        face_alpha_[axis][f] = a[k];
      }
    }
  }
}

}  // namespace seaflood::ns
