// The incident-wave side of a tank case ([waves], coupling/tank_scenario.hpp; thesis Sec.
// 6.1.6, Eq. 6.20): scenarios/tank-wave-inflow.toml, a short box of sea (0.2 of a
// wavelength) fed through both hydrostatic sides by a regular deep-water wave, run by the
// command line; the water level at mid-box against Airy's elevation over the last two of
// its six seconds (the ramp takes two periods).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "tests/csv_table.hpp"
#include "tests/scratch_dir.hpp"

namespace {

// The first harmonic at omega fitted over the last two periods; the reference 1.0 + 0.03
// cos(K x - w t), K = w^2 / g, x = 0.25 m. Measured: amplitude 0.0299 m (0.3% low), phase
// 0.13 rad ahead. Tolerances: 5% of the amplitude (3 cells across it: a quarter-cell error
// of the level) and 0.3 rad. A box 1.6 wavelengths long (4 m) on the same cells damps the
// wave to 69% at mid-box (docs/validation/flooding-vof.md): the sides carry a wave into a
// box short against it, as a ship's sea box is, and the interior's propagation over a
// wavelength is not this solver's strength on such cells.
TEST(TankWaves, ShortBoxOfSeaFollowsAirysElevation) {
  const auto out = seaflood::test::scratch_dir();
  std::filesystem::remove_all(out);
  const std::string command = std::string(SEAFLOOD_CLI) + " run " + SEAFLOOD_SOURCE_DIR +
                              "/scenarios/tank-wave-inflow.toml --out " + out.string() + " > " +
                              out.string() + ".log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto m = seaflood::test::read_csv_table(out / "monitors.csv");
  const double w = 5.0, g = 9.81, k = w * w / g, x = 0.25, end = 6.0;
  const double period = 2.0 * std::numbers::pi / w;
  double c = 0.0, s = 0.0, cr = 0.0, sr = 0.0;
  int n = 0;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    const double t = m.at(r, "t");
    if (t < end - 2.0 * period - 1e-9) continue;
    const double h = m.at(r, "H") - 1.0, ref = 0.03 * std::cos(k * x - w * t);
    c += h * std::cos(w * t);
    s += h * std::sin(w * t);
    cr += ref * std::cos(w * t);
    sr += ref * std::sin(w * t);
    ++n;
  }
  ASSERT_GT(n, 100);
  const double amplitude = 2.0 * std::hypot(c, s) / n;
  const double phase =
      std::remainder(std::atan2(s, c) - std::atan2(sr, cr), 2.0 * std::numbers::pi);
  std::printf("mid-box amplitude %.5f m (Airy 0.03), phase %+.3f rad\n", amplitude, phase);
  EXPECT_NEAR(amplitude, 0.03, 0.05 * 0.03);
  EXPECT_LT(std::abs(phase), 0.3);
}

}  // namespace
