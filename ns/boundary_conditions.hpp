// Boundary conditions on the six sides of the NS domain: no-slip and free-slip walls, an
// open side at atmospheric pressure, and an open side with a hydrostatic still-water level.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace seaflood::ns {

enum class BoundaryKind {
  kNoSlipWall,    // u = 0 on the wall (tangential ghost value mirrors with a sign change)
  kFreeSlipWall,  // normal u = 0, zero tangential stress
  kAtmosphere,    // p = 0; normal velocity from the projection; air flows in, anything out
  // Open side (x or y) facing still water at a prescribed level (DESIGN.md, ns/:
  // "hydrostatic sea with a prescribed level"): p from the hydrostatic column outside
  // (ns/hydrostatic_side.hpp), zero-gradient velocity, inflow carries water below the
  // level and air above it, outflow carries the inside cell's alpha.
  kHydrostatic,
};

// The pressure that fluid entering through an open side meets there. kStatic: the side's
// pressure itself (atmospheric, or the hydrostatic column). kTotalPressure: the outside is a
// reservoir at rest, so the fluid that enters has lost its dynamic pressure on the way in,
// p_face = p_side - rho_in u_n^2 / 2 for inflow, p_side for outflow (Bernoulli along the
// entering streamline; OpenFOAM's totalPressure with pressureInletOutletVelocity, the
// condition interFoam's atmosphere uses). With static pressure on two open sides a flow
// through the domain costs nothing: the kinetic energy it brings in is free, so an inviscid
// through-flow once started never decays (tests/ns/verification_open_inflow.cpp).
enum class OpenInflow { kStatic, kTotalPressure };

// Sides in the order x-, x+, y-, y+, z-, z+; side(axis, upper) gives the index.
enum class Side { kXMin = 0, kXMax, kYMin, kYMax, kZMin, kZMax };

inline constexpr int side_index(int axis, bool upper) { return 2 * axis + (upper ? 1 : 0); }

inline constexpr bool is_open(BoundaryKind kind) {
  return kind == BoundaryKind::kAtmosphere || kind == BoundaryKind::kHydrostatic;
}

struct DomainBoundaries {
  std::array<BoundaryKind, 6> kind{BoundaryKind::kNoSlipWall,   BoundaryKind::kNoSlipWall,
                                   BoundaryKind::kFreeSlipWall, BoundaryKind::kFreeSlipWall,
                                   BoundaryKind::kNoSlipWall,   BoundaryKind::kNoSlipWall};
  // Still-water level (z, m, in the grid's frame) of each kHydrostatic side; unused (NaN)
  // on the others.
  std::array<double, 6> level;
  // The pressure inflow meets on every open side.
  OpenInflow inflow = OpenInflow::kTotalPressure;
  // A uniform stream through the domain (thesis Sec. 6.1.6: a ship at forward speed U0 seen
  // from its own frame meets the sea as the stream (-U0, 0, 0)). A stream side is a
  // hydrostatic side (its level gives the water fraction that enters, and the pressure the
  // monitors read) whose faces' normal velocity is prescribed: the stream's component along
  // the side's axis, ramped up from zero by (1 - cos(pi t / stream_ramp)) / 2 over
  // [0, stream_ramp] (0: from the first step). The projection takes these faces as given
  // fluxes (Neumann), so a domain with stream sides needs another open side or an
  // atmospheric top to fix its pressure.
  std::array<bool, 6> stream{};
  std::array<double, 3> stream_velocity{0.0, 0.0, 0.0};  // m/s, grid axes
  double stream_ramp = 0.0;                              // s

  DomainBoundaries() { level.fill(std::numeric_limits<double>::quiet_NaN()); }

  BoundaryKind at(int axis, bool upper) const { return kind[side_index(axis, upper)]; }
  BoundaryKind& operator[](Side side) { return kind[static_cast<int>(side)]; }
  // Makes `side` a hydrostatic open side with the still-water level z = water_level.
  void set_hydrostatic(Side side, double water_level) {
    kind[static_cast<int>(side)] = BoundaryKind::kHydrostatic;
    level[static_cast<int>(side)] = water_level;
  }
  // Makes `side` a hydrostatic side with the level z = water_level that the stream crosses.
  void set_stream(Side side, double water_level) {
    set_hydrostatic(side, water_level);
    stream[static_cast<int>(side)] = true;
  }
  bool has_stream() const {
    for (bool s : stream)
      if (s) return true;
    return false;
  }
  // The stream's velocity at time t (the ramp applied), m/s.
  double stream_factor(double t) const {
    if (stream_ramp <= 0.0 || t >= stream_ramp) return 1.0;
    if (t <= 0.0) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * t / stream_ramp));
  }
  bool has_atmosphere() const {
    for (auto k : kind)
      if (k == BoundaryKind::kAtmosphere) return true;
    return false;
  }
};

}  // namespace seaflood::ns
