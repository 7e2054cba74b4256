// The cells a vent draws its air from: the horizontal square of the vent's own area, centred
// on its point, in the layer of cells that holds that point (not the one cell it lies in).
#pragma once

#include "ns/face_topology.hpp"
#include "ns/grid.hpp"

#include <Eigen/Dense>

#include <vector>

namespace seaflood::ns {

// A vent of area A at point p is an orifice (Q = Cd A sqrt(2 dp / rho_air), thesis Sec. 8.4
// and docs/validation/ns-trapped-air.md) whose air comes from under the whole of A: the
// fluid cells of p's cell layer (along z) whose footprint overlaps the square of side
// sqrt(A) centred on p (2-D, one cell across y: the slot of width A per metre of y along x),
// reached from p's cell through interior faces within the layer (a wall or plate bounds
// it). Each takes A in proportion to its footprint's overlap. Drawing all of a large vent's
// air through the one cell holding p would make that cell's inflow, hence its Courant rate,
// as many times too fast as the vent is larger than the cell: R22's top of 0.01 m^2 in a
// 7.5 mm cell limited the box barge's whole step to 0.4 ms.
struct VentPatch {
  std::vector<int> cells;     // fluid cells, the one holding p first
  std::vector<double> areas;  // m^2 (2-D: per metre of y), summing to the vent's area
};

// Throws std::invalid_argument when p lies outside the grid or in a solid cell, or the
// area is not positive.
VentPatch vent_patch(const RectilinearGrid& grid, const FaceTopology& faces,
                     const Eigen::Vector3d& at, double area);

}  // namespace seaflood::ns
