// Compartment geometry against exact solutions: upright and heeled rectangular tanks (the
// wedge shift b^2 tan(phi) / (12 h)), prisms, full and empty limits, free-surface inertia,
// continuity through vertices, and level_for_volume round trips at random planes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "coupling/compartment_geometry.hpp"

using namespace seaflood::coupling;

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Earth vertical in ship axes for a heel phi (port up, about +x) and a trim theta (bow
// down, about +y): R^T e_z with R = Ry(theta) Rx(phi).
Eigen::Vector3d up_for(double phi, double theta) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return r.transpose() * Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace

TEST(CompartmentGeometry, BoxVolumeAndFaceOrientation) {
  const auto box = make_box({-1.0, -0.5, 0.0}, {1.0, 0.5, 0.3});
  EXPECT_NEAR(volume(box), 2.0 * 1.0 * 0.3, 1e-15);
  ASSERT_EQ(box.faces.size(), 6u);
  // Every face's normal points away from the centre.
  const Eigen::Vector3d c(0.0, 0.0, 0.15);
  for (const auto& f : box.faces) {
    const auto& a = box.vertices[f[0]];
    const Eigen::Vector3d n = (box.vertices[f[1]] - a).cross(box.vertices[f[2]] - a);
    EXPECT_GT(n.dot(a - c), 0.0);
  }
}

TEST(CompartmentGeometry, UprightBoxIsAreaTimesDepth) {
  const double l = 2.0, b = 0.8, z0 = 0.1, h = 0.23;
  const auto box = make_box({-1.0, -0.4, z0}, {1.0, 0.4, 0.9});
  const auto w = water_below(box, kUp, z0 + h, true);
  EXPECT_NEAR(w.volume, l * b * h, 1e-14);
  EXPECT_NEAR(w.centroid.x(), 0.0, 1e-14);
  EXPECT_NEAR(w.centroid.y(), 0.0, 1e-14);
  EXPECT_NEAR(w.centroid.z(), z0 + 0.5 * h, 1e-14);
  EXPECT_NEAR(w.surface_area, l * b, 1e-14);
  EXPECT_NEAR((w.surface_centroid - Eigen::Vector3d(0.0, 0.0, z0 + h)).norm(), 0.0, 1e-14);
  // Rectangle L x B: i about x = L B^3 / 12, about y = B L^3 / 12, polar their sum.
  EXPECT_NEAR(w.surface_inertia(0, 0), l * std::pow(b, 3) / 12.0, 1e-14);
  EXPECT_NEAR(w.surface_inertia(1, 1), b * std::pow(l, 3) / 12.0, 1e-14);
  EXPECT_NEAR(w.surface_inertia(2, 2), l * b * (l * l + b * b) / 12.0, 1e-14);
  EXPECT_NEAR(w.surface_inertia(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(w.surface_inertia(0, 2), 0.0, 1e-14);
  // The water's own inertia per unit density: the box L x B x h, e.g. roll L B h (B^2 + h^2) / 12.
  const double v = l * b * h;
  EXPECT_NEAR(w.volume_inertia(0, 0), v * (b * b + h * h) / 12.0, 1e-15);
  EXPECT_NEAR(w.volume_inertia(1, 1), v * (l * l + h * h) / 12.0, 1e-15);
  EXPECT_NEAR(w.volume_inertia(2, 2), v * (l * l + b * b) / 12.0, 1e-15);
  EXPECT_NEAR(w.volume_inertia(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(w.volume_inertia(1, 2), 0.0, 1e-15);
  EXPECT_EQ(water_below(box, kUp, z0 + h).volume_inertia.norm(), 0.0);  // (not asked for)
}

// A right-triangle prism (legs a along y and c along z, length L): its roll inertia about the
// centroid is L A (a^2 + c^2) / 18 (A = a c / 2), and the whole body's the same as the water
// filling it.
TEST(CompartmentGeometry, TriangularPrismInertiaIsTheHandValue) {
  const double a = 0.6, c = 0.9, l = 1.5;
  const auto prism = make_prism(-0.5, -0.5 + l, {{0.1, 0.2}, {0.1 + a, 0.2}, {0.1, 0.2 + c}});
  const double area = 0.5 * a * c;
  const auto whole = water_below(prism, kUp, 10.0, true);
  EXPECT_NEAR(whole.volume_inertia(0, 0), l * area * (a * a + c * c) / 18.0, 1e-14);
  // Product of inertia -integral (y - y_c)(z - z_c) dV = +L a^2 c^2 / 72 for this orientation.
  EXPECT_NEAR(whole.volume_inertia(1, 2), l * a * a * c * c / 72.0, 1e-14);
  EXPECT_NEAR(whole.volume_inertia(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(whole.volume_inertia(1, 0), whole.volume_inertia(0, 1), 1e-15);
  EXPECT_NEAR(whole.volume_inertia(2, 1), whole.volume_inertia(1, 2), 1e-15);
}

TEST(CompartmentGeometry, OffCentreBoxInertiaIsAboutItsOwnCentroid) {
  const double l = 0.6, b = 0.3;
  const auto box = make_box({3.0, 1.0, 0.0}, {3.0 + l, 1.0 + b, 1.0});
  const auto w = water_below(box, kUp, 0.4);
  EXPECT_NEAR(w.surface_centroid.x(), 3.0 + 0.5 * l, 1e-13);
  EXPECT_NEAR(w.surface_centroid.y(), 1.0 + 0.5 * b, 1e-13);
  EXPECT_NEAR(w.surface_inertia(0, 0), l * std::pow(b, 3) / 12.0, 1e-14);
  EXPECT_NEAR(w.surface_inertia(1, 1), b * std::pow(l, 3) / 12.0, 1e-14);
}

// A rectangular tank of breadth b with water depth h heeled by phi, the surface on the
// side walls: the surface pivots about its upright centre line, and the centroid moves by
// b^2 tan(phi) / (12 h) across the ship and b^2 tan^2(phi) / (24 h) up (the classical
// wedge shift, e.g. Rawson and Tupper, Basic Ship Theory, Ch. 4), both exact.
TEST(CompartmentGeometry, HeeledBoxWedgeShiftIsExact) {
  const double l = 1.5, b = 0.8, z0 = 0.2, h = 0.3;
  const auto box = make_box({-0.5, -0.4, z0}, {1.0, 0.4, 1.0});
  for (double deg : {1.0, 5.0, 15.0, 30.0}) {
    const double phi = deg * std::numbers::pi / 180.0;
    const Eigen::Vector3d up = up_for(phi, 0.0);
    const double level = up.dot(Eigen::Vector3d(0.25, 0.0, z0 + h));
    const auto w = water_below(box, up, level);
    EXPECT_NEAR(w.volume, l * b * h, 1e-14) << deg;
    EXPECT_NEAR(w.centroid.x(), 0.25, 1e-14) << deg;
    EXPECT_NEAR(w.centroid.y(), -b * b * std::tan(phi) / (12.0 * h), 1e-14) << deg;
    EXPECT_NEAR(w.centroid.z(), z0 + 0.5 * h + b * b * std::pow(std::tan(phi), 2) / (24.0 * h),
                1e-14)
        << deg;
    const double width = b / std::cos(phi);  // the sloping surface, across the tank
    EXPECT_NEAR(w.surface_area, l * width, 1e-14) << deg;
    EXPECT_NEAR(w.surface_inertia(0, 0), l * std::pow(width, 3) / 12.0, 1e-14) << deg;
    EXPECT_NEAR(level_for_volume(box, up, l * b * h), level, 1e-13) << deg;
  }
}

TEST(CompartmentGeometry, FullAndEmptyLimits) {
  const auto box = make_box({-1.0, -0.5, 0.0}, {1.0, 0.5, 0.5});
  const Eigen::Vector3d up = up_for(0.3, -0.2);
  const auto full = water_below(box, up, 10.0);
  EXPECT_NEAR(full.volume, 1.0, 1e-15);
  EXPECT_NEAR((full.centroid - Eigen::Vector3d(0.0, 0.0, 0.25)).norm(), 0.0, 1e-15);
  EXPECT_EQ(full.surface_area, 0.0);
  const auto empty = water_below(box, up, -10.0);
  EXPECT_EQ(empty.volume, 0.0);
  EXPECT_EQ(empty.surface_area, 0.0);
  // The inverse at the limits: the lowest and the highest vertex.
  double lo = 1e9, hi = -1e9;
  for (const auto& v : box.vertices) {
    lo = std::min(lo, up.dot(v));
    hi = std::max(hi, up.dot(v));
  }
  EXPECT_EQ(level_for_volume(box, up, 0.0), lo);
  EXPECT_EQ(level_for_volume(box, up, 1.0), hi);
  // Upright, the plane exactly at the top: whole body; exactly at the bottom: empty, with
  // the bottom as its free surface.
  EXPECT_NEAR(water_below(box, kUp, 0.5).volume, 1.0, 1e-15);
  const auto bottom = water_below(box, kUp, 0.0);
  EXPECT_EQ(bottom.volume, 0.0);
  EXPECT_NEAR(bottom.surface_area, 2.0, 1e-15);
}

// Triangular prisms, section given clockwise to test the normalisation.
TEST(CompartmentGeometry, TriangularPrismsMatchHandValues) {
  // Apex up: (y, z) = (-1, 0), (0, 1), (1, 0) (clockwise), x from 0 to 2. At depth d the
  // section is a trapezoid of area 2d - d^2, centroid (d^2 - 2 d^3 / 3) / (2d - d^2), and
  // the surface is 2 (1 - d) wide.
  const auto up_prism = make_prism(0.0, 2.0, {{-1.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}});
  EXPECT_NEAR(volume(up_prism), 2.0, 1e-15);
  const double d = 0.5;
  const auto w = water_below(up_prism, kUp, d);
  EXPECT_NEAR(w.volume, 2.0 * 0.75, 1e-15);
  EXPECT_NEAR(w.centroid.z(), (0.25 - 2.0 * 0.125 / 3.0) / 0.75, 1e-15);  // 2/9
  EXPECT_NEAR(w.centroid.x(), 1.0, 1e-15);
  EXPECT_NEAR(w.centroid.y(), 0.0, 1e-15);
  EXPECT_NEAR(w.surface_area, 2.0 * 1.0, 1e-15);
  EXPECT_NEAR(w.surface_inertia(0, 0), 2.0 * 1.0 / 12.0, 1e-15);  // L w^3 / 12, w = 1

  // Apex down (a V tank): (0, 0), (1, 1), (-1, 1). Depth d: area d^2, centroid 2d/3, width 2d.
  const auto v_prism = make_prism(-1.0, 0.5, {{0.0, 0.0}, {1.0, 1.0}, {-1.0, 1.0}});
  const auto v = water_below(v_prism, kUp, 0.6);
  EXPECT_NEAR(v.volume, 1.5 * 0.36, 1e-15);
  EXPECT_NEAR(v.centroid.z(), 0.4, 1e-15);
  EXPECT_NEAR(v.surface_area, 1.5 * 1.2, 1e-15);
  EXPECT_NEAR(v.surface_inertia(0, 0), 1.5 * std::pow(1.2, 3) / 12.0, 1e-15);
  EXPECT_NEAR(level_for_volume(v_prism, kUp, 1.5 * 0.36), 0.6, 1e-13);
  // Heeled 20 deg with the apex down: the section stays a triangle. Centroid of the
  // triangle (apex, the two cut points) by hand.
  const double phi = 20.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d up = up_for(phi, 0.0);
  const double level = 0.5 * std::cos(phi);  // through (y, z) = (0, 0.5)
  // Cut points of y sin + z cos = level on z = |y|: y (sin + cos) = level (y > 0), etc.
  const double yp = level / (std::sin(phi) + std::cos(phi));
  const double yn = -level / (std::cos(phi) - std::sin(phi));
  const Eigen::Vector2d p1(yp, yp), p2(yn, -yn);
  const double area = 0.5 * std::abs(p1.x() * p2.y() - p2.x() * p1.y());
  const Eigen::Vector2d c = (p1 + p2) / 3.0;
  const auto t = water_below(v_prism, up, level);
  EXPECT_NEAR(t.volume, 1.5 * area, 1e-14);
  EXPECT_NEAR(t.centroid.y(), c.x(), 1e-14);
  EXPECT_NEAR(t.centroid.z(), c.y(), 1e-14);
  EXPECT_NEAR(t.surface_area, 1.5 * (p1 - p2).norm(), 1e-14);
}

// Any plane: the water below and the "water above" (the part below the flipped plane)
// make up the body, and share the free surface.
TEST(CompartmentGeometry, BelowAndAboveAddUpAtRandomPlanes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const auto hexagon = make_prism(
      -0.3, 0.7, {{0.0, 0.0}, {0.4, 0.1}, {0.5, 0.4}, {0.3, 0.7}, {-0.1, 0.6}, {-0.2, 0.2}});
  const auto box = make_box({-1.0, -0.3, 0.05}, {0.5, 0.6, 0.45});
  for (const auto* poly : {&hexagon, &box}) {
    const double total = volume(*poly);
    const auto whole = water_below(*poly, kUp, 1e9, true);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d up = random_unit(rng);
      double lo = 1e9, hi = -1e9;
      for (const auto& v : poly->vertices) {
        lo = std::min(lo, up.dot(v));
        hi = std::max(hi, up.dot(v));
      }
      const double level = lo + uni(rng) * (hi - lo);
      const auto below = water_below(*poly, up, level, true);
      const auto above = water_below(*poly, -up, -level, true);
      EXPECT_NEAR(below.volume + above.volume, total, 1e-14);
      EXPECT_NEAR(
          (below.volume * below.centroid + above.volume * above.centroid - total * whole.centroid)
              .norm(),
          0.0, 1e-14);
      EXPECT_NEAR(below.surface_area, above.surface_area, 1e-14);
      EXPECT_NEAR((below.surface_centroid - above.surface_centroid).norm(), 0.0, 1e-13);
      EXPECT_NEAR((below.surface_inertia - above.surface_inertia).norm(), 0.0, 1e-14);
      // The inertias add about the whole body's centroid (the parallel-axis theorem).
      auto about_whole = [&](const WaterBody& part) {
        const Eigen::Vector3d d = part.centroid - whole.centroid;
        return Eigen::Matrix3d(
            part.volume_inertia +
            part.volume * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
      };
      EXPECT_NEAR((about_whole(below) + about_whole(above) - whole.volume_inertia).norm(), 0.0,
                  1e-14);
    }
  }
}

// Turning the body and the vertical together changes nothing but the frame.
TEST(CompartmentGeometry, RotatingBodyAndVerticalTogether) {
  const auto box = make_box({-0.6, -0.2, 0.0}, {0.4, 0.3, 0.25});
  const Eigen::Vector3d up = up_for(0.4, 0.15);
  const Eigen::Matrix3d q =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  auto turned = box;
  for (auto& v : turned.vertices) v = q * v;
  const double level = 0.08;
  const auto a = water_below(box, up, level, true);
  const auto b = water_below(turned, q * up, level, true);
  EXPECT_NEAR(a.volume, b.volume, 1e-15);
  EXPECT_NEAR((q * a.centroid - b.centroid).norm(), 0.0, 1e-14);
  EXPECT_NEAR(a.surface_area, b.surface_area, 1e-15);
  EXPECT_NEAR((q * a.surface_inertia * q.transpose() - b.surface_inertia).norm(), 0.0, 1e-15);
  EXPECT_NEAR((q * a.volume_inertia * q.transpose() - b.volume_inertia).norm(), 0.0, 1e-15);
}

// dV/dlevel = surface area: V(level) is the integral of the area (Simpson, the area being
// piecewise quadratic in level, so exact but for the kinks at vertex heights).
TEST(CompartmentGeometry, VolumeIsTheIntegralOfTheSurfaceArea) {
  const auto box = make_box({-0.5, -0.4, 0.0}, {0.5, 0.4, 0.6});
  const Eigen::Vector3d up = up_for(0.5, 0.3);
  double lo = 1e9, hi = -1e9;
  for (const auto& v : box.vertices) {
    lo = std::min(lo, up.dot(v));
    hi = std::max(hi, up.dot(v));
  }
  const int n = 20000;
  const double dh = (hi - lo) / n;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = lo + i * dh;
    integral += dh / 6.0 *
                (water_below(box, up, a).surface_area +
                 4.0 * water_below(box, up, a + 0.5 * dh).surface_area +
                 water_below(box, up, a + dh).surface_area);
    if (i % 2000 == 1999) {
      EXPECT_NEAR(integral, water_below(box, up, a + dh).volume, 1e-10) << i;
    }
  }
  EXPECT_NEAR(integral, volume(box), 1e-10);
}

// Planes through a vertex: the volume is continuous and the result there lies between the
// results just below and just above.
TEST(CompartmentGeometry, ContinuousThroughVertices) {
  const auto prism = make_prism(
      -0.3, 0.7, {{0.0, 0.0}, {0.4, 0.1}, {0.5, 0.4}, {0.3, 0.7}, {-0.1, 0.6}, {-0.2, 0.2}});
  for (const Eigen::Vector3d& up : {kUp, up_for(0.3, 0.0), up_for(0.2, -0.4)}) {
    for (const auto& v : prism.vertices) {
      const double level = up.dot(v);
      const double eps = 1e-9;
      const auto at = water_below(prism, up, level);
      const auto below = water_below(prism, up, level - eps);
      const auto above = water_below(prism, up, level + eps);
      EXPECT_LE(below.volume, at.volume + 1e-15);
      EXPECT_LE(at.volume, above.volume + 1e-15);
      EXPECT_NEAR(above.volume - below.volume, 2.0 * eps * at.surface_area, 1e-12);
      if (at.volume > 1e-12) {
        EXPECT_NEAR((above.centroid - below.centroid).norm(), 0.0, 1e-7);
      }
    }
  }
}

TEST(CompartmentGeometry, LevelForVolumeRoundTripsAtRandomPlanes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const auto box = make_box({-2.0, -0.4, 0.0}, {2.0, 0.4, 0.8});
  const auto prism = make_prism(0.0, 0.3, {{-0.4, 0.0}, {0.4, 0.0}, {0.4, 0.5}, {0.0, 0.8}});
  for (const auto* poly : {&box, &prism}) {
    const double total = volume(*poly);
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d up = random_unit(rng);
      const double v = total * uni(rng) * uni(rng);  // small fillings too
      const double level = level_for_volume(*poly, up, v);
      EXPECT_NEAR(water_below(*poly, up, level).volume, v, 1e-10 * total) << i;
    }
    // Extremes: a very small and an almost full body.
    for (double f : {1e-9, 1e-6, 1.0 - 1e-9}) {
      const Eigen::Vector3d up = up_for(0.25, 0.05);
      EXPECT_NEAR(water_below(*poly, up, level_for_volume(*poly, up, f * total)).volume, f * total,
                  1e-12 * total);
    }
  }
}
