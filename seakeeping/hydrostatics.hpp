// Hydrostatics of a hull from its section polygons: volume, centres, waterplane, GM and
// the GZ curve; and the buoyancy + Froude-Krylov load on the instantaneous wetted surface.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "seakeeping/hull.hpp"
#include "seakeeping/section_clip.hpp"
#include "seakeeping/wave_field.hpp"

namespace seaflood::seakeeping {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// ---- Conventions -------------------------------------------------------------------
// Angles (radians) are right-handed about body axes (x forward, y port, z up):
//   heel / roll  phi   about x: positive = port side up (starboard down);
//   trim / pitch theta about y: positive = BOW DOWN (right-handed about +y, y to port);
//   yaw psi about z: positive = bow to port.
// Body-to-earth rotation R = Rz(psi) Ry(theta) Rx(phi) (roll first): r_earth = R r_body.
// The water surface's upward normal in body axes is n = R^T e_Z =
//   (-sin theta, cos theta sin phi, cos theta cos phi).
Eigen::Matrix3d body_to_earth(double roll, double pitch, double yaw = 0.0);

// ---- Hydrostatics in a plane waterline ----------------------------------------------
// Each station's polyline is closed by the deck line (port deck edge -> starboard deck
// edge) and clipped exactly by the waterplane; per station we get the submerged area, its
// first moments and the waterline chord moments. Along x, every section quantity is taken
// to vary LINEARLY between stations and is integrated exactly under that assumption:
// int P dx is the trapezoidal rule, int x P dx and int x^2 P dx use the exact weights for
// linear P (not the trapezoidal rule applied to x P). This is exact for prismatic parts at
// even keel (boxes, cylinders, any heel) and for everything that is linear along x (the
// area and the waterline breadth of a trimmed box); quantities quadratic in x (e.g. the
// vertical moment of a trimmed box, which gives KB) carry the trapezoidal error
// O(dx^2 tan^2 theta). Nothing finer is justified: the hull is known only at stations.
struct Waterplane {
  double draft = 0.0;  // m: height above the baseline where the waterplane cuts the body
                       //    z-axis at amidships on the centreline (x = 0, y = 0)
  double heel = 0.0;   // rad, + port up
  double trim = 0.0;   // rad, + bow down
};

struct Hydrostatics {
  Waterplane plane;
  double volume = 0.0;        // m^3
  double displacement = 0.0;  // kg, rho V
  // Centre of buoyancy in body axes: (LCB from amidships + fwd, TCB + port, KB above baseline).
  Eigen::Vector3d buoyancy_centre = Eigen::Vector3d::Zero();
  // Waterplane: the true area of the inclined plane's wetted cut, its centroid F (a body
  // point on the plane; LCF = flotation_centre.x()), and its second moments about the axes
  // through F that lie in the plane: IT about the plane's longitudinal axis (parallel to
  // earth X, the axis a further heel turns about), IL about its transverse axis (parallel
  // to earth Y). These are the inclined waterplane's axes, as the metacentric radii for a
  // further small inclination need; upright and at even keel they are the usual ones.
  double waterplane_area = 0.0;                                // m^2
  Eigen::Vector3d flotation_centre = Eigen::Vector3d::Zero();  // m, body axes
  double it = 0.0;                                             // m^4
  double il = 0.0;                                             // m^4
  double bmt = 0.0, bml = 0.0;                                 // m, IT / V, IL / V
  // Metacentric heights for G = hull.mass.cog: GM = BM - (G - B) . n, i.e. the heights of
  // B and G measured along the waterplane normal; upright this is KB + BM - KG.
  double gmt = 0.0, gml = 0.0;  // m
  // Levers between G and B perpendicular to the buoyancy force (earth-horizontal):
  // gz = righting lever, positive when the moment turns the ship back toward upright for a
  // positive heel (= -(B - G) . e_Y); trim_lever = (B - G) . e_X (zero in free-trim
  // equilibrium; positive = B forward of G, a bow-up moment).
  double gz = 0.0;                                    // m
  double trim_lever = 0.0;                            // m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // waterplane's upward normal, body axes
  int wetted_stations = 0;                            // stations with a submerged area > 0

  double kb() const { return buoyancy_centre.z(); }
  double lcb() const { return buoyancy_centre.x(); }
  double tcb() const { return buoyancy_centre.y(); }
  double lcf() const { return flotation_centre.x(); }
};

// Hydrostatics of the hull at the given waterplane, with G = hull.mass.cog for GM and GZ.
// A waterplane that wets no section returns volume 0 (the caller decides if that is an
// error; the CLI reports it naming --draft).
Hydrostatics compute_hydrostatics(const Hull& hull, const Waterplane& plane);

// ---- Free-floating equilibrium and GZ ----------------------------------------------------
struct EquilibriumOptions {
  bool free_trim = true;  // false: hold the trim at `trim`
  double trim = 0.0;      // rad, the held trim, or the first guess when free
  int max_iterations = 60;
};

// The waterplane at heel `heel` where rho V = hull.mass.mass (free sinkage) and, with
// free trim, B and G lie on one vertical in the ship's longitudinal plane (trim_lever = 0).
// Draft: safeguarded Newton (dV/dc = Awp, with bisection) to |V - V_target| <= 1e-12 V;
// trim: secant on trim_lever to |trim_lever| <= 1e-10 L. Throws std::runtime_error if the
// hull cannot float at that heel (mass above the full displacement) or trim fails to converge.
Hydrostatics free_floating(const Hull& hull, double heel, const EquilibriumOptions& options = {});

// GZ curve at constant displacement: one free_floating() per heel (radians), each starting
// from the previous solution.
std::vector<Hydrostatics> gz_curve(const Hull& hull, const std::vector<double>& heels,
                                   const EquilibriumOptions& options = {});

// ---- Buoyancy + Froude-Krylov load on the instantaneous wetted surface (Eqs. 6.19-6.21) --
// Position of the ship-fixed frame (origin on the calm design waterline amidships, so
// z_ship = z_body - hull.draft) in the earth frame of wave_field.hpp: the origin is at
// (surge, sway, heave) and the orientation is roll, pitch, yaw as above. All zero = floating
// at the design waterline. At forward speed the earth frame here is the one advancing with
// the ship (IncidentWave::frame_speed carries the advance), so surge is an offset about it.
struct ShipPose {
  double surge = 0.0, sway = 0.0, heave = 0.0;  // m
  double roll = 0.0, pitch = 0.0, yaw = 0.0;    // rad
};

struct WaveLoadOptions {
  // How each section is cut by the incident-wave surface (the wave elevation varies across
  // the section): the crossings of the contour with eta are found on the true surface by
  // regula falsi (`crossing_refinement` steps after the linear guess); the cut between
  // them is the straight chord PLUS the closed-form first-order correction for the sliver
  // between the chord and eta (eta along a straight line is a sum of cosines of linear
  // phase), so the cut differs from the true wave surface only at second order in the
  // amplitude. Measured on a box in beam seas, zeta = 1 mm: heave force within 6e-5 of
  // the linear closed form at K B = 1 (1.1e-1 with the bare chord). `profile_points` > 0
  // additionally puts that many points on eta between crossings (a polyline cut, each
  // segment corrected the same way); not needed with the correction, kept for checks.
  int profile_points = 0;
  int crossing_refinement = 3;
};

// Evaluates, every time step,
//   F = -oint_{S_wet} p n dS,  M = -oint_{S_wet} (r - r_ref) x p n dS,
//   p = rho g (-Z + sum_k zeta_k e^{K_k Z} cos(K_k (X cos b_k - Y sin b_k) - w_k t + s_k)),
// the hydrostatic pressure of Eq. 6.19 up to the incident-wave surface eta (Eqs. 6.20,
// 6.21) plus the linear Froude-Krylov pressure. The Airy pressure is extrapolated above
// Z = 0 as written (no Wheeler stretching): on the surface it leaves
// p = rho g zeta (e^{K eta} - 1) cos = O(rho g K zeta^2), second order, the order linear
// theory neglects. By Gauss the surface integral is evaluated as the volume integral of
// -grad p over the hull volume below eta (exact where p = 0 on eta, so up to that
// second-order term): the hydrostatic part is rho g V_wet up, and the Froude-Krylov part
// is integrated exactly over each clipped section polygon (closed-form edge integrals of
// e^{a . q} with complex a), then along x with the linear-variation rule above. Hence
// accurate while K dx is small (relative error ~ (K dx)^2 / 12 of the wave part; dx the
// station spacing). Returned: (Fx, Fy, Fz, Mx, My, Mz) in SHIP axes (the body axes turned
// with the ship) about the point `about` given in the ship frame (e.g. G at
// (LCG, TCG, KG - draft)), as the Cummins equation needs; earth axes: R F, R M.
// No heap allocation after the first call (the workspace keeps its buffers).
class WaveLoads {
 public:
  explicit WaveLoads(const Hull& hull, const WaveLoadOptions& options = {});

  Vector6d compute(const ShipPose& pose, const IncidentWave& wave, double t,
                   const Eigen::Vector3d& about);

  // Of the last compute(): volume below the wave surface (m^3) and its centroid (ship frame).
  double wetted_volume() const { return wetted_volume_; }
  const Eigen::Vector3d& wetted_centroid() const { return wetted_centroid_; }

 private:
  struct Section {
    double x = 0.0;
    std::vector<Eigen::Vector2d> points;  // (y, z_ship), closed by the deck line
    double w0 = 0.0, w1 = 0.0;            // weights of int P dx and int x P dx
  };
  struct Component {
    double amplitude, K, cos_b, sin_b, phase_t;  // phase_t = phase - omega t
  };
  std::vector<Section> sections_;
  WaveLoadOptions options_;
  double rho_g_ = 0.0;
  // Workspace, reused between calls.
  std::vector<double> g_;
  ClippedPolygon clipped_;
  ClippedPolygon profiled_;
  std::vector<Component> components_;
  std::vector<std::complex<double>> f_;
  double wetted_volume_ = 0.0;
  Eigen::Vector3d wetted_centroid_ = Eigen::Vector3d::Zero();
};

}  // namespace seaflood::seakeeping
