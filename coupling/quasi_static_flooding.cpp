// The quasi-static (hydraulic) floodwater model: Bernoulli flows, flat surfaces.
#include "coupling/quasi_static_flooding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>

namespace seaflood::coupling {

namespace {

double lowest_height(const Compartment& c, const ShipFrame& frame) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& p : c.shape.vertices) z = std::min(z, frame.to_earth(p).z());
  return z;
}
double highest_height(const Compartment& c, const ShipFrame& frame) {
  double z = -std::numeric_limits<double>::infinity();
  for (const auto& p : c.shape.vertices) z = std::max(z, frame.to_earth(p).z());
  return z;
}

OpeningShape shape_of(const Opening& o) {
  OpeningShape s;
  s.kind = o.kind == OpeningKind::kHorizontal ? OpeningShape::Kind::horizontal
                                              : OpeningShape::Kind::vertical;
  s.circular = o.circular;
  s.width = o.width;
  s.height = o.height;
  return s;
}

// The heads of the full (pressurised) compartments `full` (indices into `head`, which holds
// every compartment's head and is updated in place): each is at its top with a net inflow
// <= 0, or above it with a net inflow of zero (a complementarity problem). net(n) fills n
// with every compartment's net inflow at `head` and returns the largest opening flow;
// `upper` bounds every head (the highest of the sea's and the other compartments').
// Active-set Newton: the full ones above their top or pushed up by a positive inflow are
// solved together, J dp = -net, J by differences of 1e-8 m; backtracked on the largest
// violation and projected onto head >= top. The net inflows are monotone (each falls with
// its own head and rises with its neighbours'), so J is a diagonally dominant M-matrix
// and Newton converges in a few steps to round-off, where Gauss-Seidel sweeps over a chain
// of full compartments with alike orifices converge linearly and stopped early (their
// residual inflows, zeroed by a clamp, lost water). Those sweeps, with bisection for each,
// remain as the fallback if Newton stalls (a kink of the flows, or a singular J).
template <class NetInflows>
void solve_pressurised(const std::vector<std::size_t>& full, const std::vector<double>& top,
                       double upper, std::vector<double>& head, NetInflows&& net_of) {
  std::vector<double> net(head.size()), trial(head.size());
  for (const std::size_t c : full) head[c] = top[c];
  const double tol = 1e-13 * net_of(net);
  auto violation = [&](const std::vector<double>& n) {
    double worst = 0.0;
    for (const std::size_t c : full) {
      worst = std::max(worst, head[c] > top[c] ? std::abs(n[c]) : std::max(n[c], 0.0));
    }
    return worst;
  };
  double worst = violation(net);
  for (int it = 0; it < 40 && worst > tol; ++it) {
    std::vector<std::size_t> act;
    for (const std::size_t c : full) {
      if (head[c] > top[c] || net[c] > 0.0) act.push_back(c);
    }
    const auto na = static_cast<Eigen::Index>(act.size());
    Eigen::MatrixXd jac(na, na);
    Eigen::VectorXd r(na), start(na);
    for (Eigen::Index i = 0; i < na; ++i) {
      r(i) = net[act[static_cast<std::size_t>(i)]];
      start(i) = head[act[static_cast<std::size_t>(i)]];
    }
    for (Eigen::Index j = 0; j < na; ++j) {
      const std::size_t cj = act[static_cast<std::size_t>(j)];
      const double eps = 1e-8 * std::max(1.0, std::abs(head[cj]));
      head[cj] = start(j) + eps;
      net_of(trial);
      head[cj] = start(j);
      for (Eigen::Index i = 0; i < na; ++i) {
        const std::size_t ci = act[static_cast<std::size_t>(i)];
        jac(i, j) = (trial[ci] - net[ci]) / eps;
      }
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(jac);
    if (!lu.isInvertible()) break;
    const Eigen::VectorXd step = lu.solve(-r);
    bool better = false;
    for (double lambda = 1.0; lambda > 1e-6; lambda *= 0.5) {
      for (Eigen::Index i = 0; i < na; ++i) {
        const std::size_t c = act[static_cast<std::size_t>(i)];
        head[c] = std::clamp(start(i) + lambda * step(i), top[c], std::max(upper, top[c]));
      }
      net_of(trial);
      const double v = violation(trial);
      if (v < worst) {
        worst = v;
        net.swap(trial);
        better = true;
        break;
      }
    }
    if (!better) {
      for (Eigen::Index i = 0; i < na; ++i) head[act[static_cast<std::size_t>(i)]] = start(i);
      break;
    }
  }
  if (worst <= tol) return;
  // Fallback: Gauss-Seidel sweeps, bisection for each (robust: a compartment's net inflow
  // is monotone in its own head, but only like a square root).
  for (int sweep = 0; sweep < 500; ++sweep) {
    double change = 0.0;
    for (const std::size_t c : full) {
      const double old = head[c];
      head[c] = top[c];
      net_of(net);
      if (net[c] > 0.0) {
        double lo = top[c], hi = std::max(upper, top[c]);
        for (int it = 0; it < 80 && hi - lo > 1e-13; ++it) {
          head[c] = 0.5 * (lo + hi);
          net_of(net);
          (net[c] > 0.0 ? lo : hi) = head[c];
        }
        head[c] = 0.5 * (lo + hi);
      }
      change = std::max(change, std::abs(old - head[c]));
    }
    if (change < 1e-11) break;
  }
}

// The volume at which a compartment counts as full (pressurised): its floodable volume, less
// 1e-9 of it so that round-off in a state at the top does not decide.
double full_volume(const Compartment& c) { return c.floodable_volume * (1.0 - 1e-9); }

}  // namespace

CompartmentWater compartment_water(const Compartment& c, const ShipFrame& frame, double volume) {
  CompartmentWater w;
  const Eigen::Vector3d up = frame.up();
  const double v = std::clamp(volume, 0.0, c.floodable_volume);
  w.volume = v;
  if (v <= 0.0) {
    w.head = lowest_height(c, frame);
    double floor = std::numeric_limits<double>::infinity();
    for (const auto& p : c.shape.vertices) floor = std::min(floor, p.z());
    w.level_m = floor;  // a gauge on the floor reads the floor
    return w;
  }
  const double level = level_for_floodwater(c, up, v);
  w.body = floodwater_below(c, up, level);
  w.centroid = w.body.centroid;
  w.head = frame.height_of_level(level);
  if (w.body.surface_area > 0.0) {
    w.level_m = w.body.surface_centroid.z();
  } else {  // full: the ceiling
    w.level_m = -std::numeric_limits<double>::infinity();
    for (const auto& p : c.shape.vertices) w.level_m = std::max(w.level_m, p.z());
  }
  return w;
}

QuasiStaticFloodwater::QuasiStaticFloodwater(const Compartments& compartments,
                                             std::vector<double> initial_volumes,
                                             QuasiStaticOptions options)
    : compartments_(compartments),
      initial_(std::move(initial_volumes)),
      options_(std::move(options)) {
  if (initial_.size() != compartments_.compartments.size()) {
    throw std::invalid_argument("QuasiStaticFloodwater: one initial volume per compartment");
  }
  for (std::size_t c = 0; c < initial_.size(); ++c) {
    const auto& comp = compartments_.compartments[c];
    if (initial_[c] < 0.0 || initial_[c] > comp.floodable_volume * (1.0 + 1e-9)) {
      throw std::invalid_argument("QuasiStaticFloodwater: initial volume of " + comp.name +
                                  " outside [0, floodable volume]");
    }
  }
  for (const auto& o : compartments_.openings) shapes_.push_back(shape_of(o));
  // The modes of the initial volumes (set_modes() refines them at the start of a run).
  full_.resize(initial_.size());
  for (std::size_t c = 0; c < initial_.size(); ++c) {
    full_[c] = initial_[c] >= full_volume(compartments_.compartments[c]);
  }
}

std::size_t QuasiStaticFloodwater::state_size() const {
  return compartments_.compartments.size() + compartments_.openings.size();
}

std::size_t QuasiStaticFloodwater::switch_count() const {
  return compartments_.compartments.size();
}

void QuasiStaticFloodwater::set_modes(double t, const seakeeping::Vector5d& x,
                                      Eigen::Ref<const Eigen::VectorXd> s) {
  const auto nc = static_cast<Eigen::Index>(compartments_.compartments.size());
  for (std::size_t c = 0; c < full_.size(); ++c) {
    full_[c] = s(static_cast<Eigen::Index>(c)) >= full_volume(compartments_.compartments[c]);
  }
  // A full one that drains from the start (its switch already below zero) has a free surface.
  Eigen::VectorXd g(nc);
  switches(t, x, s, g);
  for (std::size_t c = 0; c < full_.size(); ++c) {
    if (full_[c] && g(static_cast<Eigen::Index>(c)) < 0.0) full_[c] = false;
  }
}

void QuasiStaticFloodwater::switches(double t, const seakeeping::Vector5d& x,
                                     Eigen::Ref<const Eigen::VectorXd> s,
                                     Eigen::Ref<Eigen::VectorXd> g) const {
  const auto nc = static_cast<Eigen::Index>(compartments_.compartments.size());
  const bool any_full = std::find(full_.begin(), full_.end(), true) != full_.end();
  Hydraulics h;
  if (any_full) h = hydraulics(t, x, s.head(nc));
  for (Eigen::Index i = 0; i < nc; ++i) {
    const auto c = static_cast<std::size_t>(i);
    if (!full_[c]) {
      g(i) = s(i) - full_volume(compartments_.compartments[c]);  // rises through 0: full
    } else {
      // Falls through 0 when it starts to drain: the head's rise above the top while the
      // flows balance, then (at the top) the net inflow, which turns negative.
      g(i) = h.head[c] > h.top[c] ? h.head[c] - h.top[c] : h.net[c];
    }
  }
}

bool QuasiStaticFloodwater::switch_modes(const std::vector<int>& crossed) {
  bool changed = false;
  for (std::size_t c = 0; c < full_.size(); ++c) {
    if (crossed[c] == 0) continue;
    const bool filling = !full_[c] && crossed[c] > 0;
    const bool draining = full_[c] && crossed[c] < 0;
    if (filling || draining) {
      full_[c] = filling;
      changed = true;
    }
  }
  return changed;
}

void QuasiStaticFloodwater::initial_state(Eigen::Ref<Eigen::VectorXd> s) const {
  s.setZero();
  for (std::size_t c = 0; c < initial_.size(); ++c) s(static_cast<Eigen::Index>(c)) = initial_[c];
}

std::vector<double> QuasiStaticFloodwater::state_scales() const {
  std::vector<double> scales;
  for (const auto& c : compartments_.compartments) scales.push_back(c.floodable_volume);
  for (const auto& o : compartments_.openings) {
    double v = 0.0;
    for (const int c : o.compartment) {
      if (c >= 0)
        v = std::max(v, compartments_.compartments[static_cast<std::size_t>(c)].floodable_volume);
    }
    scales.push_back(v > 0.0 ? v : 1.0);
  }
  return scales;
}

double wave_pressure_head(const seakeeping::IncidentWave& wave, double ramp_time, double t,
                          const Eigen::Vector3d& earth) {
  if (wave.components.empty()) return 0.0;
  double r = 1.0;
  if (ramp_time > 0.0 && t < ramp_time) {
    r = t <= 0.0 ? 0.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_time));
  }
  // Each component decays as e^{K Z} below the calm surface, the same sea the hull's
  // buoyancy and Froude-Krylov load sees; above Z = 0 it is not decayed.
  const double decay_z = std::min(earth.z(), 0.0);
  double head = 0.0;
  for (const auto& c : wave.components) {
    const double arg =
        c.wavenumber * (earth.x() * std::cos(c.heading) - earth.y() * std::sin(c.heading)) -
        wave.encounter_omega(c) * t + c.phase;  // (earth x is the advancing frame's)
    head += c.amplitude * std::exp(c.wavenumber * decay_z) * std::cos(arg);
  }
  return r * head;
}

double QuasiStaticFloodwater::sea_head(double t, const Eigen::Vector3d& earth) const {
  // The pressure head of the linear Froude-Krylov pressure at the opening.
  return wave_pressure_head(options_.wave, options_.wave_ramp_time, t, earth);
}

QuasiStaticFloodwater::Hydraulics QuasiStaticFloodwater::hydraulics(
    double t, const seakeeping::Vector5d& x, Eigen::Ref<const Eigen::VectorXd> volumes) const {
  const ShipFrame frame(x, options_.design_draft);
  std::vector<CompartmentWater> waters;
  for (std::size_t c = 0; c < compartments_.compartments.size(); ++c) {
    waters.push_back(compartment_water(compartments_.compartments[c], frame,
                                       volumes(static_cast<Eigen::Index>(c))));
  }
  return hydraulics(t, x, volumes, waters);
}

QuasiStaticFloodwater::Hydraulics QuasiStaticFloodwater::hydraulics(
    double t, const seakeeping::Vector5d& x, Eigen::Ref<const Eigen::VectorXd> volumes,
    const std::vector<CompartmentWater>& waters) const {
  const ShipFrame frame(x, options_.design_draft);
  const auto& comps = compartments_.compartments;
  const auto& opens = compartments_.openings;
  Hydraulics h;
  h.head.resize(comps.size());
  std::vector<double> top(comps.size());
  std::vector<std::size_t> full_set;
  for (std::size_t c = 0; c < comps.size(); ++c) {
    top[c] = highest_height(comps[c], frame);
    if (full_[c]) full_set.push_back(c);
    h.head[c] = full_[c] ? top[c] : waters[c].head;
  }
  // Opening centres (earth) and the sea heads there.
  std::vector<double> zc(opens.size()), sea(opens.size());
  for (std::size_t o = 0; o < opens.size(); ++o) {
    const Eigen::Vector3d e = frame.to_earth(opens[o].centre);
    zc[o] = e.z();
    sea[o] = sea_head(t, e);
  }
  auto side_head = [&](std::size_t o, int side) {
    const int c = opens[o].compartment[static_cast<std::size_t>(side)];
    return c < 0 ? sea[o] : h.head[static_cast<std::size_t>(c)];
  };
  auto flow = [&](std::size_t o) {
    if (!opens[o].open) return 0.0;
    const double q =
        opening_flow(shapes_[o], opens[o].discharge_coefficient, zc[o], side_head(o, 0),
                     side_head(o, 1), options_.gravity, options_.linear_head);
    // No water leaves an empty compartment. Its head is its lowest point, which drains
    // nothing through an opening on its boundary, but a trial state of the solver below zero
    // could; zeroing the opening's flow, not the compartment's rate, keeps the water
    // conserved.
    const int donor = opens[o].compartment[q > 0.0 ? 1 : 0];
    if (donor >= 0 && volumes(donor) <= 0.0) return 0.0;
    return q;
  };
  // Net inflow of every compartment at the present heads (one pass over the openings);
  // returns the largest opening flow.
  auto net_inflows = [&](std::vector<double>& net) {
    std::fill(net.begin(), net.end(), 0.0);
    double largest = 0.0;
    for (std::size_t o = 0; o < opens.size(); ++o) {
      const double q = flow(o);
      largest = std::max(largest, std::abs(q));
      if (opens[o].compartment[0] >= 0) net[static_cast<std::size_t>(opens[o].compartment[0])] += q;
      if (opens[o].compartment[1] >= 0) net[static_cast<std::size_t>(opens[o].compartment[1])] -= q;
    }
    return largest;
  };
  if (!full_set.empty()) {
    double upper = -std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < opens.size(); ++o) upper = std::max(upper, sea[o]);
    for (std::size_t c = 0; c < comps.size(); ++c) upper = std::max(upper, h.head[c]);
    solve_pressurised(full_set, top, upper, h.head, net_inflows);
  }
  h.flow.resize(opens.size());
  h.net.assign(comps.size(), 0.0);
  for (std::size_t o = 0; o < opens.size(); ++o) {
    h.flow[o] = flow(o);
    if (opens[o].compartment[0] >= 0)
      h.net[static_cast<std::size_t>(opens[o].compartment[0])] += h.flow[o];
    if (opens[o].compartment[1] >= 0)
      h.net[static_cast<std::size_t>(opens[o].compartment[1])] -= h.flow[o];
  }
  h.top = std::move(top);
  return h;
}

FloodwaterLoads QuasiStaticFloodwater::loads(double t, const seakeeping::Vector5d& x,
                                             const seakeeping::Vector5d&,
                                             Eigen::Ref<const Eigen::VectorXd> s,
                                             Eigen::Ref<Eigen::VectorXd> sdot) {
  const auto& comps = compartments_.compartments;
  const auto& opens = compartments_.openings;
  const auto nc = static_cast<Eigen::Index>(comps.size());
  const auto volumes = s.head(nc);
  const ShipFrame frame(x, options_.design_draft);
  std::vector<CompartmentWater> waters;
  for (Eigen::Index c = 0; c < nc; ++c) {
    waters.push_back(compartment_water(comps[static_cast<std::size_t>(c)], frame, volumes(c)));
  }
  const Hydraulics h = hydraulics(t, x, volumes, waters);
  for (Eigen::Index c = 0; c < nc; ++c) sdot(c) = h.net[static_cast<std::size_t>(c)];
  for (std::size_t o = 0; o < opens.size(); ++o) {
    sdot(nc + static_cast<Eigen::Index>(o)) = h.flow[o];
  }
  // Nothing is clamped: every opening's flow leaves one side and enters the other, so the
  // water aboard is a linear invariant of the ODE, which CVODE keeps to round-off. (A clamp
  // that zeroed a full compartment's inflow lost water wherever its balance was not
  // converged: 2.5 L of the free barge's 195 L at rel_tol 1e-6.)
  FloodwaterLoads out;
  for (Eigen::Index c = 0; c < nc; ++c) {
    const auto& w = waters[static_cast<std::size_t>(c)];
    if (w.volume <= 0.0) continue;
    // The state's volume, not the geometry's clamp at the floodable volume: a full
    // compartment's state may stand above it by the solver's tolerance.
    const double m = options_.rho * volumes(c);
    const Eigen::Vector3d r = frame.arm(w.centroid);
    out.force += weight_load(m, options_.gravity, r);
    if (options_.inertia) out.mass += point_mass_matrix(m, r);
  }
  return out;
}

std::vector<std::string> flooding_columns(const Compartments& compartments) {
  std::vector<std::string> cols;
  for (const auto& c : compartments.compartments) {
    for (const char* q : {".volume_m3", ".mass_kg", ".level_m", ".xc_m", ".yc_m", ".zc_m"}) {
      cols.push_back(c.name + q);
    }
  }
  for (const auto& o : compartments.openings) {
    cols.push_back(o.name + ".flow_m3s");
    cols.push_back(o.name + ".volume_m3");
  }
  return cols;
}

std::vector<std::string> QuasiStaticFloodwater::output_columns() const {
  return flooding_columns(compartments_);
}

std::vector<double> QuasiStaticFloodwater::outputs(double t, const seakeeping::Vector5d& x,
                                                   Eigen::Ref<const Eigen::VectorXd> s) {
  const auto& comps = compartments_.compartments;
  const auto nc = static_cast<Eigen::Index>(comps.size());
  const ShipFrame frame(x, options_.design_draft);
  std::vector<double> out;
  std::vector<CompartmentWater> waters;
  for (Eigen::Index c = 0; c < nc; ++c) {
    waters.push_back(compartment_water(comps[static_cast<std::size_t>(c)], frame, s(c)));
    const auto& w = waters.back();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double v = std::max(s(c), 0.0);  // the state's (loads())
    out.insert(out.end(),
               {v, options_.rho * v, w.level_m, w.volume > 0 ? w.centroid.x() : nan,
                w.volume > 0 ? w.centroid.y() : nan, w.volume > 0 ? w.centroid.z() : nan});
  }
  const Hydraulics h = hydraulics(t, x, s.head(nc), waters);
  for (std::size_t o = 0; o < compartments_.openings.size(); ++o) {
    out.push_back(h.flow[o]);
    out.push_back(s(nc + static_cast<Eigen::Index>(o)));
  }
  return out;
}

std::vector<double> volumes_at_sea_level(const Compartments& compartments,
                                         const seakeeping::Vector5d& x, double design_draft,
                                         const std::vector<double>& others) {
  const auto& comps = compartments.compartments;
  const ShipFrame frame(x, design_draft);
  // Compartments reachable from the sea through open openings that reach below the outside
  // level (water at z = 0 on one side does not climb through an opening whose lowest point
  // is above it; a vertical opening's tilt is neglected, as in opening_flow.hpp).
  auto passes_water = [&](const Opening& o) {
    const double zc = frame.to_earth(o.centre).z();
    const double bottom = o.kind == OpeningKind::kHorizontal ? zc : zc - 0.5 * o.height;
    return o.open && bottom < 0.0;
  };
  std::vector<bool> wet(comps.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& o : compartments.openings) {
      if (!passes_water(o)) continue;
      const int a = o.compartment[0], b = o.compartment[1];
      const bool wa = a < 0 || wet[static_cast<std::size_t>(a)];
      const bool wb = b < 0 || wet[static_cast<std::size_t>(b)];
      if (wa && b >= 0 && !wet[static_cast<std::size_t>(b)])
        wet[static_cast<std::size_t>(b)] = grew = true;
      if (wb && a >= 0 && !wet[static_cast<std::size_t>(a)])
        wet[static_cast<std::size_t>(a)] = grew = true;
    }
  }
  std::vector<double> v = others;
  v.resize(comps.size(), 0.0);
  for (std::size_t c = 0; c < comps.size(); ++c) {
    if (!wet[c]) continue;
    v[c] = floodwater_below(comps[c], frame.up(), frame.level_of_height(0.0)).volume;
  }
  return v;
}

}  // namespace seaflood::coupling
