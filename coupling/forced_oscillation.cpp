#include "coupling/forced_oscillation.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"

namespace seaflood::coupling {

ShipKinematics forced_kinematics(const ForcedOscillation& f, const seakeeping::Vector5d& mean,
                                 double t) {
  // r(t) = 3 s^2 - 2 s^3, s = t / ramp: r(0) = r'(0) = 0, r(ramp) = 1, r'(ramp) = 0.
  double r = 1.0, dr = 0.0, ddr = 0.0;
  if (f.ramp > 0.0 && t < f.ramp) {
    const double s = std::max(t, 0.0) / f.ramp;
    r = s * s * (3.0 - 2.0 * s);
    dr = 6.0 * s * (1.0 - s) / f.ramp;
    ddr = (6.0 - 12.0 * s) / (f.ramp * f.ramp);
  }
  const double w = f.omega, a = f.amplitude;
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  ShipKinematics k;
  k.x = mean;
  k.x[f.dof] += a * r * sn;
  k.v[f.dof] = a * (dr * sn + r * w * cs);
  k.a[f.dof] = a * (ddr * sn + 2.0 * dr * w * cs - r * w * w * sn);
  return k;
}

void run_forced_oscillation(const ShipSetup& setup, FloodwaterModel& model,
                            const ForcedOscillation& f,
                            const std::function<void(const ShipMotionSample&)>& observer) {
  const auto& sc = setup.scenario;
  const seakeeping::Vector5d mean = setup.equilibrium.x;
  const double step = model.coupling_step();
  if (!(step > 0.0)) {
    throw core::InputError(sc.source.string(), 0, "floodwater.model",
                           "a forced oscillation drives a floodwater model with a solver of its "
                           "own (\"cfd\"); \"" +
                               sc.floodwater +
                               "\" answers the pose alone (the quasi-static free-surface "
                               "effect rho g i phi)");
  }
  const int every = std::max(1, static_cast<int>(std::floor(f.output_step / step + 1e-9)));
  Eigen::VectorXd state(static_cast<Eigen::Index>(model.state_size()));
  model.initial_state(state);
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(state.size());
  auto sample = [&](double t, const ShipKinematics& k) {
    ShipMotionSample s;
    s.t = t;
    s.x = k.x;
    s.v = k.v;
    s.a = k.a;
    const FloodwaterLoads l = model.loads(t, k.x, k.v, state, rates);
    s.loads.floodwater = l.force - l.mass * k.a;  // as ShipMotion reports it
    s.floodwater = model.outputs(t, k.x, state);
    observer(s);
  };
  ShipKinematics k0 = forced_kinematics(f, mean, 0.0);
  model.start(0.0, k0);
  sample(0.0, k0);
  const long steps = std::lround(f.end / step);
  for (long n = 0; n < steps; ++n) {
    const double t0 = n * step, t1 = (n + 1) * step;
    const ShipKinematics k1 = forced_kinematics(f, mean, t1);
    model.advance(t0, k0, t1, k1);
    if ((n + 1) % every == 0) sample(t1, k1);
    k0 = k1;
  }
}

}  // namespace seaflood::coupling
