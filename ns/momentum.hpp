// Explicit momentum predictor on the staggered grid: the velocity form of thesis Eq. (E.1)
// (Eq. 5.1 in the moving frame) without the pressure gradient, which the projection adds.
#pragma once

#include "ns/boundary_conditions.hpp"
#include "ns/face_topology.hpp"
#include "ns/frame_motion.hpp"
#include "ns/grid.hpp"
#include "ns/mixture.hpp"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace seaflood::ns {

// rho* u* = rho^n u^n + dt [ -div(rho u u) + div(mu grad u) ] + rho* dt a(Eq. E.4) on every
// interior face: momentum in conservative form over the face-centred control volume
// (Eq. E.1), its mass rho* updated with the same mass fluxes that carry the momentum
// (mass-momentum consistent transport, which keeps the light air next to fast water from
// picking up spurious speed), the advected velocity from a van Leer TVD interpolation
// (second order where smooth, bounded at jumps; value ratios, exact on uniform spacing). Viscosity
// is the Laplacian form div(mu grad u) (the div(mu grad u^T) part, nonzero only where mu
// varies, is neglected). The external acceleration is per unit mass on the faces, the
// same rho_f-free form that the projection balances, so a fluid at rest stays at rest.
// Open (atmospheric and hydrostatic) faces take the predicted value of the face inside
// (zero gradient); walls keep zero.
class MomentumPredictor {
 public:
  MomentumPredictor(const RectilinearGrid& grid, const FaceTopology& faces,
                    const DomainBoundaries& boundaries);

  // mixture: the properties at t^n (before alpha was advanced); new_mixture: at t^{n+1}.
  // upwind_cells (per cell, optional): the faces of a flagged cell take first-order upwind
  // values, bounded up to Co = 1 (TimeStepControl::air_courant_limit), not the TVD ones.
  void predict(const std::array<Eigen::VectorXd, 3>& velocity, const MixtureProperties& mixture,
               const MixtureProperties& new_mixture, const FrameMotion& motion,
               const Eigen::Vector3d& frame_origin, double dt,
               std::array<Eigen::VectorXd, 3>& predicted,
               const std::vector<unsigned char>* upwind_cells = nullptr) const;

 private:
  // Velocity component `b` interpolated to the centre of face f of component a.
  double interpolate_component(const std::array<Eigen::VectorXd, 3>& velocity, int a, int b,
                               const std::array<int, 3>& ijk) const;

  const RectilinearGrid& grid_;
  const FaceTopology& faces_;
  DomainBoundaries boundaries_;
  bool has_plates_ = false;  // any blocked face in the grid (fixed once the solver is built)
};

}  // namespace seaflood::ns
