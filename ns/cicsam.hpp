// Volume-fraction transport, thesis Eq. (5.3), with CICSAM face values (Ubbink 1997;
// thesis App. B.7, Eqs. B.21-B.30) or HRIC ones (Muzaferija and Peric 1999, which the
// thesis names beside CICSAM in App. B.7), made bound-preserving by flux-corrected transport;
// explicit in time, or Crank-Nicolson as in the thesis (Eq. 5.13).
#pragma once

#include "ns/face_topology.hpp"
#include "ns/grid.hpp"
#include "ns/hydrostatic_side.hpp"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace seaflood::ns {

// Normalised face value of CICSAM, Eqs. (B.25)-(B.27): the HYPER-C and ULTIMATE-QUICKEST
// values blended with the weight of Eq. (B.28); alpha_tilde_donor from Eq. (B.21).
double cicsam_normalised_face_value(double alpha_tilde_donor, double courant_donor, double weight);

// Normalised face value of HRIC (Muzaferija and Peric 1999; in the notation of Eq. B.21):
// the bounded downwind value 2 a (a < 1/2), 1 (a >= 1/2), upwind outside [0, 1]; blended
// with the donor's value by sqrt(cos theta), theta the angle between the interface normal
// and the face normal, and switched towards upwind between the Courant numbers 0.3 and 0.7
// (here the donor-cell Courant number of Eq. 5.15, as in CICSAM).
double hric_normalised_face_value(double alpha_tilde_donor, double courant_donor, double cos_theta);

// Unsplit update of alpha over one time step with the face velocities (divergence-free, or
// not where compressible air changes volume: the flux form d alpha/dt + div(alpha u) = 0 is
// then still the exact volume balance of the incompressible water, with no alpha div u
// source; docs/validation/ns-trapped-air.md, Eq. 6),
// explicit (forward Euler on the face fluxes, the default) or Crank-Nicolson as the thesis
// has it (Eq. 5.13). The high-order (CICSAM) face fluxes of either are limited against
// explicit first-order upwind fluxes by Zalesak's flux-corrected transport, so that alpha
// stays within the local bounds of its neighbours and of [0, 1] whenever the cell Courant
// number (Eq. 5.15) is at most 1; the update is in flux form, so the water volume changes
// only by the fluxes through open boundaries, whichever time scheme and however far the
// Crank-Nicolson iteration converged.
class CicsamAdvection {
 public:
  // kCicsam: Eqs. (B.21)-(B.30). kHric: hric_normalised_face_value. kDownwind: the face takes the
  // acceptor's value, the most compressive (and unbounded) choice there is; it exists to show that
  // the limiter alone keeps alpha bounded, and is no scheme to run a case with. kUpwind: the
  // donor's value (kappa_f = 0 in Eq. B.23), first order and diffusive; a linear operator on
  // which the order of the time scheme can be measured, no scheme to run a case with either.
  enum class FaceScheme { kCicsam, kHric, kDownwind, kUpwind };
  // kExplicit: alpha_f from alpha^n only; first order in time.
  // kCrankNicolson: Eq. (5.13), the face value the mean of those at t^n and t^{n+1}, with
  // the face weights kappa_f of Eq. (B.23) frozen at their t^n values over the step (as
  // Ubbink and Issa 1999 do), solved by fixed-point sweeps; second order in time.
  // Both need Co <= 1 (Eq. 5.15): the explicit upwind fluxes the limiter falls back on are
  // bounded only there, and the sweeps contract by a factor of at most Co each. With CICSAM,
  // Crank-Nicolson is the sharper of the two up to Co = 0.5 (docs/validation/ns-vof-time.md).
  enum class TimeScheme { kExplicit, kCrankNicolson };

  CicsamAdvection(const RectilinearGrid& grid, const FaceTopology& faces,
                  FaceScheme scheme = FaceScheme::kCicsam,
                  TimeScheme time_scheme = TimeScheme::kExplicit);

  // open: the alpha of inflow through the open faces (nullptr: air through all of them).
  void advance(const std::array<Eigen::VectorXd, 3>& velocity, double dt, Eigen::VectorXd& alpha,
               const OpenBoundaryValues* open = nullptr);

  // The water volume (m^3, positive in +axis) that the last advance() moved through each
  // face: the low-order flux plus the limited antidiffusive one. Summed over a cell's faces
  // it is exactly that cell's change of alpha V, so an opening's flow taken from it closes
  // the water balance to round-off (where a face's donor alpha times its volume flux does
  // not, once the free surface crosses the face).
  const std::array<Eigen::VectorXd, 3>& passed_water() const { return low_flux_; }
  // Eq. (5.15) per cell: Co = dt / V * sum of the outward face fluxes (for a divergence-free
  // field equal to the inward ones), left from the last advance().
  const Eigen::VectorXd& cell_courant() const { return cell_courant_; }
  // Crank-Nicolson only: the fixed-point sweeps the last advance() took, and the largest
  // change of alpha in its last sweep (below kSweepTolerance unless kMaxSweeps ran out).
  int last_sweeps() const { return last_sweeps_; }
  double last_sweep_change() const { return last_sweep_change_; }

  static constexpr double kSweepTolerance = 1e-13;
  static constexpr int kMaxSweeps = 100;

 private:
  // A face with flow between two fluid cells, for the Crank-Nicolson sweeps: the volume
  // |u A dt| that crosses from donor to acceptor (forward: in +axis) and the frozen weight
  // kappa_f (Eq. B.23).
  struct ImplicitFace {
    int axis, face, donor, acceptor;
    bool forward;
    double volume, kappa;
  };

  void donor_courant_and_gradient(const std::array<Eigen::VectorXd, 3>& velocity, double dt,
                                  const Eigen::VectorXd& alpha);
  void face_fluxes(const std::array<Eigen::VectorXd, 3>& velocity, double dt,
                   const Eigen::VectorXd& alpha, const OpenBoundaryValues* open);
  void crank_nicolson_fluxes(const Eigen::VectorXd& alpha);
  void solve_crank_nicolson(const Eigen::VectorXd& alpha);
  void limit_and_update(Eigen::VectorXd& alpha);

  const RectilinearGrid& grid_;
  const FaceTopology& faces_;
  FaceScheme scheme_;
  TimeScheme time_scheme_;
  Eigen::VectorXd volume_;
  Eigen::VectorXd cell_courant_;
  Eigen::Matrix3Xd gradient_;
  // low_flux_: the first-order face fluxes, to which limit_and_update() adds the limited
  // antidiffusive ones (then passed_water()).
  std::array<Eigen::VectorXd, 3> low_flux_, antidiffusive_flux_;
  Eigen::VectorXd alpha_low_, positive_in_, negative_out_, upper_bound_, lower_bound_;
  std::vector<ImplicitFace> implicit_faces_;
  Eigen::VectorXd explicit_part_, iterate_, next_iterate_;
  int last_sweeps_ = 0;
  double last_sweep_change_ = 0.0;
};

}  // namespace seaflood::ns
