#include "seakeeping/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace seaflood::seakeeping {

namespace {

using cplx = std::complex<double>;

// Weights of the station values P_s in int P dx, int x P dx and int x^2 P dx when P is
// linear between stations: on [x0, x0 + h] with P = P0 (1 - t) + P1 t,
//   int x^k P dx = h (P0 int (x0 + t h)^k (1 - t) dt + P1 int (x0 + t h)^k t dt).
struct StationWeights {
  std::vector<double> w0, w1, w2;
};

StationWeights station_weights(const std::vector<Station>& st) {
  StationWeights w;
  const std::size_t n = st.size();
  w.w0.assign(n, 0.0);
  w.w1.assign(n, 0.0);
  w.w2.assign(n, 0.0);
  for (std::size_t s = 0; s + 1 < n; ++s) {
    const double x0 = st[s].x, h = st[s + 1].x - st[s].x;
    w.w0[s] += 0.5 * h;
    w.w0[s + 1] += 0.5 * h;
    w.w1[s] += h * (x0 / 2.0 + h / 6.0);
    w.w1[s + 1] += h * (x0 / 2.0 + h / 3.0);
    w.w2[s] += h * (x0 * x0 / 2.0 + x0 * h / 3.0 + h * h / 12.0);
    w.w2[s + 1] += h * (x0 * x0 / 2.0 + 2.0 * x0 * h / 3.0 + h * h / 4.0);
  }
  return w;
}

Eigen::Vector3d upward_normal(double heel, double trim) {
  return {-std::sin(trim), std::cos(trim) * std::sin(heel), std::cos(trim) * std::cos(heel)};
}

// Integrals along an edge q(s) = q0 + s (q1 - q0), s in [0, 1], of f = e^{c + a.q}:
// I0 = int f ds, I1 = int s f ds, from the end values f0, f1 and w = a.(q1 - q0).
// Closed forms (e^w = f1 / f0) lose digits as w -> 0, so small |w| uses the series
// E(w) = sum w^n / (n + 1)!, E1(w) = sum w^n / (n! (n + 2)) (truncation < 1e-14 there).
inline void edge_integrals(cplx f0, cplx f1, cplx w, cplx& I0, cplx& I1) {
  if (std::norm(w) > 0.0025) {  // |w| > 0.05
    const cplx iw = std::conj(w) * (1.0 / std::norm(w));
    I0 = (f1 - f0) * iw;
    I1 = (f1 * (w - 1.0) + f0) * (iw * iw);
  } else {
    const cplx E =
        1.0 + w * (1.0 / 2 + w * (1.0 / 6 + w * (1.0 / 24 + w * (1.0 / 120 + w / 720.0))));
    const cplx E1 =
        0.5 + w * (1.0 / 3 + w * (1.0 / 8 + w * (1.0 / 30 + w * (1.0 / 144 + w * (1.0 / 840)))));
    I0 = f0 * E;
    I1 = f0 * E1;
  }
}

inline cplx cexp(cplx z) {
  const double m = std::exp(z.real());
  return {m * std::cos(z.imag()), m * std::sin(z.imag())};
}

// Re(a x b) for complex 3-vectors given as components.
inline Eigen::Vector3d re_cross(const cplx a[3], const cplx b[3]) {
  return {(a[1] * b[2] - a[2] * b[1]).real(), (a[2] * b[0] - a[0] * b[2]).real(),
          (a[0] * b[1] - a[1] * b[0]).real()};
}

}  // namespace

Eigen::Matrix3d body_to_earth(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Hydrostatics compute_hydrostatics(const Hull& hull, const Waterplane& plane) {
  Hydrostatics r;
  r.plane = plane;
  const double sp = std::sin(plane.heel), cp = std::cos(plane.heel);
  const double st = std::sin(plane.trim), ct = std::cos(plane.trim);
  const Eigen::Vector3d n = upward_normal(plane.heel, plane.trim);
  r.normal = n;
  // The plane n . p = c passes through (0, 0, draft); in a station plane x = const it is
  // the line n_y y + n_z z = c - n_x x, running along dir = (cos phi, -sin phi), and the
  // arc length along it is v = dir . (y, z).
  const double c = n.z() * plane.draft;
  const Eigen::Vector2d dir(cp, -sp);
  const StationWeights w = station_weights(hull.stations);

  std::vector<double> g;
  ClippedPolygon clip;
  double V = 0, Vx = 0, Vy = 0, Vz = 0;            // int A, x A, Qy, Qz dx
  double W0 = 0, Wx = 0, Wxx = 0, W1 = 0, W2 = 0;  // waterline: int w0, x w0, x^2 w0, w1, w2 dx
  const auto no_refine = [](const Eigen::Vector2d&) { return 0.0; };
  for (std::size_t s = 0; s < hull.stations.size(); ++s) {
    const Station& stn = hull.stations[s];
    const double h = c - n.x() * stn.x;
    g.resize(stn.points.size());
    for (std::size_t i = 0; i < stn.points.size(); ++i) {
      g[i] = n.y() * stn.points[i].x() + n.z() * stn.points[i].y() - h;
    }
    clip_below(stn.points, g, no_refine, 0, clip);
    if (clip.points.size() < 3) continue;
    const AreaMoments am = area_moments(clip.points);
    const WaterlineMoments wl = waterline_moments(clip, dir);
    if (am.area > 0.0) ++r.wetted_stations;
    V += w.w0[s] * am.area;
    Vx += w.w1[s] * am.area;
    Vy += w.w0[s] * am.qy;
    Vz += w.w0[s] * am.qz;
    W0 += w.w0[s] * wl.w0;
    Wx += w.w1[s] * wl.w0;
    Wxx += w.w2[s] * wl.w0;
    W1 += w.w0[s] * wl.w1;
    W2 += w.w0[s] * wl.w2;
  }
  if (!(V > 0.0)) return r;
  r.volume = V;
  r.displacement = hull.water_density * V;
  r.buoyancy_centre = Eigen::Vector3d(Vx, Vy, Vz) / V;
  if (W0 > 0.0) {
    // Waterplane coordinates (u, v): u = e1 . p = (x + c sin theta) / cos theta is constant
    // along a station's chord, so dA = w0 du = w0 dx / cos theta.
    const double xF = Wx / W0, vF = W1 / W0;
    r.waterplane_area = W0 / ct;
    r.it = (W2 - vF * vF * W0) / ct;
    r.il = (Wxx - xF * xF * W0) / (ct * ct * ct);
    // F: the plane point at station xF whose arc coordinate along the chord is vF.
    const double hF = (c - n.x() * xF) / ct;  // sin phi y + cos phi z on the plane at xF
    r.flotation_centre = Eigen::Vector3d(xF, cp * vF + sp * hF, -sp * vF + cp * hF);
    r.bmt = r.it / V;
    r.bml = r.il / V;
  }
  const Eigen::Vector3d BG = r.buoyancy_centre - hull.mass.cog;  // B - G
  const Eigen::Vector3d e1(ct, st * sp, st * cp);                // earth X in body axes
  const Eigen::Vector3d e2(0.0, cp, -sp);                        // earth Y in body axes
  r.gz = -e2.dot(BG);
  r.trim_lever = e1.dot(BG);
  r.gmt = r.bmt + n.dot(BG);
  r.gml = r.bml + n.dot(BG);
  return r;
}

namespace {

// Draft at (heel, trim) where V = target: safeguarded Newton on the plane offset c
// (dV/dc = Awp, the true waterplane area) inside the bracket [min n.p, max n.p].
Hydrostatics solve_draft(const Hull& hull, double heel, double trim, double target,
                         double draft_guess) {
  const Eigen::Vector3d n = upward_normal(heel, trim);
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& s : hull.stations) {
    for (const auto& q : s.points) {
      const double d = n.x() * s.x + n.y() * q.x() + n.z() * q.y();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  const auto at = [&](double c) { return compute_hydrostatics(hull, {c / n.z(), heel, trim}); };
  const Hydrostatics full = at(hi);
  if (!(full.volume > target)) {
    throw std::runtime_error("the hull cannot float at heel " +
                             std::to_string(heel * 180.0 / std::numbers::pi) + " deg: mass " +
                             std::to_string(target * hull.water_density) +
                             " kg exceeds the displacement of the whole hull " +
                             std::to_string(full.displacement) + " kg");
  }
  const double span = hi - lo;
  double c = std::clamp(draft_guess * n.z(), lo + 1e-3 * span, hi - 1e-3 * span);
  Hydrostatics h;
  for (int it = 0; it < 200; ++it) {
    h = at(c);
    const double res = h.volume - target;
    if (std::abs(res) <= 1e-12 * target) return h;
    (res < 0.0 ? lo : hi) = c;
    double next = h.waterplane_area > 0.0 ? c - res / h.waterplane_area : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-15 * span) return h;
    c = next;
  }
  return h;
}

}  // namespace

Hydrostatics free_floating(const Hull& hull, double heel, const EquilibriumOptions& options) {
  if (!(hull.mass.mass > 0.0)) throw std::runtime_error("hull mass must be positive for GZ");
  const double target = hull.mass.mass / hull.water_density;
  double guess = hull.draft;
  if (!options.free_trim) return solve_draft(hull, heel, options.trim, target, guess);

  // Secant on trim for trim_lever = 0, each trial at its own equilibrium draft.
  const double tol = 1e-10 * std::max(hull.length(), 1.0);
  double t0 = options.trim;
  Hydrostatics h0 = solve_draft(hull, heel, t0, target, guess);
  if (std::abs(h0.trim_lever) <= tol) return h0;
  double t1 = t0 + 1e-3;
  Hydrostatics h1 = solve_draft(hull, heel, t1, target, h0.plane.draft);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (std::abs(h1.trim_lever) <= tol) return h1;
    const double den = h1.trim_lever - h0.trim_lever;
    if (den == 0.0) break;
    double step = -h1.trim_lever * (t1 - t0) / den;
    step = std::clamp(step, -0.1, 0.1);  // a trim step beyond ~6 deg is never a good guess
    t0 = t1;
    h0 = h1;
    t1 += step;
    h1 = solve_draft(hull, heel, t1, target, h1.plane.draft);
  }
  throw std::runtime_error("free trim did not converge at heel " +
                           std::to_string(heel * 180.0 / std::numbers::pi) + " deg (trim lever " +
                           std::to_string(h1.trim_lever) + " m)");
}

std::vector<Hydrostatics> gz_curve(const Hull& hull, const std::vector<double>& heels,
                                   const EquilibriumOptions& options) {
  std::vector<Hydrostatics> out;
  out.reserve(heels.size());
  EquilibriumOptions o = options;
  for (double heel : heels) {
    out.push_back(free_floating(hull, heel, o));
    if (o.free_trim) o.trim = out.back().plane.trim;  // continuation along the curve
  }
  return out;
}

// ---- WaveLoads ---------------------------------------------------------------------------

WaveLoads::WaveLoads(const Hull& hull, const WaveLoadOptions& options)
    : options_(options), rho_g_(hull.water_density * hull.gravity) {
  const StationWeights w = station_weights(hull.stations);
  std::size_t nmax = 0;
  sections_.resize(hull.stations.size());
  for (std::size_t s = 0; s < hull.stations.size(); ++s) {
    Section& sec = sections_[s];
    sec.x = hull.stations[s].x;
    sec.w0 = w.w0[s];
    sec.w1 = w.w1[s];
    sec.points.reserve(hull.stations[s].points.size());
    for (const auto& q : hull.stations[s].points)
      sec.points.emplace_back(q.x(), q.y() - hull.draft);
    nmax = std::max(nmax, sec.points.size());
  }
  const std::size_t cap = 2 * nmax + 2;
  g_.reserve(nmax);
  clipped_.points.reserve(cap);
  clipped_.on_surface.reserve(cap);
  const std::size_t pcap =
      cap * (1 + static_cast<std::size_t>(std::max(0, options_.profile_points)));
  profiled_.points.reserve(pcap);
  profiled_.on_surface.reserve(pcap);
  f_.reserve(pcap);
  components_.reserve(16);
}

Vector6d WaveLoads::compute(const ShipPose& pose, const IncidentWave& wave, double t,
                            const Eigen::Vector3d& about) {
  const Eigen::Matrix3d R = body_to_earth(pose.roll, pose.pitch, pose.yaw);
  const Eigen::Vector3d r0(pose.surge, pose.sway, pose.heave);
  const Eigen::Vector3d nb = R.row(2).transpose();  // earth up in ship axes

  components_.clear();
  double zeta_max = 0.0;  // bound on |eta|
  for (const auto& c : wave.components) {
    if (c.amplitude == 0.0) continue;
    components_.push_back({c.amplitude, c.wavenumber, std::cos(c.heading), std::sin(c.heading),
                           c.phase - wave.encounter_omega(c) * t});
    zeta_max += std::abs(c.amplitude);
  }
  const auto eta = [&](double X, double Y) {
    double e = 0.0;
    for (const auto& c : components_)
      e += c.amplitude * std::cos(c.K * (X * c.cos_b - Y * c.sin_b) + c.phase_t);
    return e;
  };
  // Gradient of earth Z in a station plane (y, z), length cos(pitch): the direction in
  // which profile points are moved onto the wave surface.
  const Eigen::Vector2d gradZ(R(2, 1), R(2, 2));
  const Eigen::Vector2d gdir = gradZ.normalized();
  const double gnorm = gradZ.norm();
  const int profile = (zeta_max > 0.0) ? std::max(0, options_.profile_points) : 0;

  double V = 0, Vx = 0, Vy = 0, Vz = 0;
  Eigen::Vector3d Fd = Eigen::Vector3d::Zero(), Md = Eigen::Vector3d::Zero();
  for (const Section& sec : sections_) {
    const Eigen::Vector3d base = r0 + R.col(0) * sec.x;
    const auto earth = [&](const Eigen::Vector2d& q) {
      return Eigen::Vector3d(base + R.col(1) * q.x() + R.col(2) * q.y());
    };
    const auto gfun = [&](const Eigen::Vector2d& q) {
      const Eigen::Vector3d e = earth(q);
      return e.z() - eta(e.x(), e.y());
    };
    // g = Z - eta; where |Z| > max |eta| its sign is that of Z and its value matters only
    // as the first guess of a crossing, which regula falsi on the true g then refines.
    g_.resize(sec.points.size());
    for (std::size_t i = 0; i < sec.points.size(); ++i) {
      const Eigen::Vector3d e = earth(sec.points[i]);
      g_[i] = std::abs(e.z()) > zeta_max ? e.z() : e.z() - eta(e.x(), e.y());
    }
    clip_below(sec.points, g_, gfun, zeta_max > 0.0 ? options_.crossing_refinement : 0, clipped_);
    if (clipped_.points.size() < 3) continue;

    const std::vector<Eigen::Vector2d>* poly = &clipped_.points;
    if (profile > 0) {
      // Replace each cut chord by the wave profile through `profile` points on eta: from
      // the chord point, a Newton step along grad Z, then one secant step on g.
      profiled_.clear();
      const std::size_t n = clipped_.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1 == n) ? 0 : i + 1;
        profiled_.push(clipped_.points[i], clipped_.on_surface[i]);
        if (!clipped_.on_surface[i] || !clipped_.on_surface[j]) continue;
        const Eigen::Vector2d a = clipped_.points[i], d = clipped_.points[j] - a;
        if (d.squaredNorm() == 0.0) continue;
        for (int k = 1; k <= profile; ++k) {
          const Eigen::Vector2d q = a + d * (static_cast<double>(k) / (profile + 1));
          const double g0 = gfun(q);
          double s1 = -g0 / gnorm;
          const double g1 = gfun(q + s1 * gdir);
          if (g1 != 0.0 && g1 != g0) s1 -= g1 * s1 / (g1 - g0);
          profiled_.push(q + s1 * gdir, true);
        }
      }
      poly = &profiled_.points;
    }
    const std::vector<Eigen::Vector2d>& P = *poly;
    AreaMoments am = area_moments(P);
    if (!components_.empty()) {
      // First-order correction for the wave surface between the ends of each straight cut
      // edge: the region between the edge and eta, offset delta = -g / |grad Z| along
      // grad Z, adds area (d x gdir / |grad Z|) int_0^1 g ds and first moments with y, z
      // weights (the sign follows the edge's orientation, so bridges cancel). Along the edge
      // Z is linear and eta a sum of cosines of linear phase, integrated in closed form, so
      // the cut differs from the true wave surface only at second order (delta^2).
      const std::vector<unsigned char>& on =
          (profile > 0) ? profiled_.on_surface : clipped_.on_surface;
      const std::size_t n = P.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1 == n) ? 0 : i + 1;
        if (!on[i] || !on[j]) continue;
        const Eigen::Vector2d d = P[j] - P[i];
        const double cross = d.x() * gdir.y() - d.y() * gdir.x();
        if (cross == 0.0) continue;
        const Eigen::Vector3d e0 = earth(P[i]), e1 = earth(P[j]);
        double G0 = 0.5 * (e0.z() + e1.z()), G1 = e0.z() / 2 + (e1.z() - e0.z()) / 3;
        for (const auto& c : components_) {
          const double p0 = c.K * (e0.x() * c.cos_b - e0.y() * c.sin_b) + c.phase_t;
          const double p1 = c.K * (e1.x() * c.cos_b - e1.y() * c.sin_b) + c.phase_t;
          cplx I0, I1;
          edge_integrals(cplx(std::cos(p0), std::sin(p0)), cplx(std::cos(p1), std::sin(p1)),
                         cplx(0.0, p1 - p0), I0, I1);
          G0 -= c.amplitude * I0.real();
          G1 -= c.amplitude * I1.real();
        }
        const double k = cross / gnorm;
        am.area += k * G0;
        am.qy += k * (P[i].x() * G0 + d.x() * G1);
        am.qz += k * (P[i].y() * G0 + d.y() * G1);
      }
    }
    V += sec.w0 * am.area;
    Vx += sec.w1 * am.area;
    Vy += sec.w0 * am.qy;
    Vz += sec.w0 * am.qz;

    // Froude-Krylov: per component, with k_e = K (i cos b, -i sin b, 1) so that the
    // pressure is Re(rho g zeta e^{k_e . r_e + i phase_t}) and k_b = R^T k_e, the section
    // integrals S0 = int e^w dA, Sy = int y e^w dA, Sz = int z e^w dA follow from Green's
    // theorem with d/dz e^w = a_z e^w (a = (k_b,y, k_b,z)):
    //   a_z S0 = -oint e^w dy,  a_z Sy = -oint y e^w dy,  a_z Sz = -oint z e^w dy - S0.
    // They are kept multiplied by K (a_z / K = kh_z is O(1)), since the load is K times them.
    const std::size_t n = P.size();
    f_.resize(n);
    for (const auto& c : components_) {
      if (c.K == 0.0) continue;  // infinitely long wave: no pressure gradient beyond eta
      const cplx I(0.0, 1.0);
      const cplx ke[3] = {I * c.cos_b, -I * c.sin_b, cplx(1.0)};  // k_e / K
      cplx kh[3];                                                 // k_b / K = R^T k_e / K
      for (int r = 0; r < 3; ++r) kh[r] = R(0, r) * ke[0] + R(1, r) * ke[1] + R(2, r) * ke[2];
      const cplx c0 =
          c.K * (ke[0] * base.x() + ke[1] * base.y() + ke[2] * base.z()) + I * c.phase_t;
      const cplx ay = c.K * kh[1], az = c.K * kh[2];
      for (std::size_t i = 0; i < n; ++i) f_[i] = cexp(c0 + ay * P[i].x() + az * P[i].y());
      cplx T0 = 0.0, Ty = 0.0, Tz = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1 == n) ? 0 : i + 1;
        const double dy = P[j].x() - P[i].x(), dz = P[j].y() - P[i].y();
        if (dy == 0.0) continue;  // every term carries dy
        cplx I0, I1;
        edge_integrals(f_[i], f_[j], ay * dy + az * dz, I0, I1);
        T0 += dy * I0;
        Ty += dy * (P[i].x() * I0 + dy * I1);
        Tz += dy * (P[i].y() * I0 + dz * I1);
      }
      const cplx inv_kz = 1.0 / kh[2];
      const cplx KS0 = -T0 * inv_kz;
      const cplx KSy = -Ty * inv_kz;
      const cplx KSz = -(Tz + KS0 / c.K) * inv_kz;
      const double scale = -rho_g_ * c.amplitude;
      // Force per unit length -rho g zeta Re(k_b S0); moment about the ship origin
      // -rho g zeta Re((x S0, Sy, Sz) x k_b), the x part through the x-weights.
      const Eigen::Vector3d f(scale * (kh[0] * KS0).real(), scale * (kh[1] * KS0).real(),
                              scale * (kh[2] * KS0).real());
      const cplx mom[3] = {cplx(0.0), KSy, KSz};
      const Eigen::Vector3d m = scale * re_cross(mom, kh);
      Fd += sec.w0 * f;
      Md += sec.w1 * Eigen::Vector3d::UnitX().cross(f) + sec.w0 * m;
    }
  }
  wetted_volume_ = V;
  wetted_centroid_ = V > 0.0 ? Eigen::Vector3d(Vx / V, Vy / V, Vz / V) : Eigen::Vector3d::Zero();
  // Hydrostatic part: -grad(-rho g Z) = rho g e_Z over the wetted volume.
  const Eigen::Vector3d F = rho_g_ * V * nb + Fd;
  const Eigen::Vector3d M0 = rho_g_ * Eigen::Vector3d(Vx, Vy, Vz).cross(nb) + Md;
  Vector6d out;
  out.head<3>() = F;
  out.tail<3>() = M0 - about.cross(F);
  return out;
}

}  // namespace seaflood::seakeeping
