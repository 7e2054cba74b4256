// Compartments on the NS grid (ns_domain.hpp): wall planes on grid nodes, plates between
// compartments, openings as unblocked faces, and the bad input named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/input_error.hpp"
#include "coupling/ns_domain.hpp"

namespace fs = std::filesystem;
using seaflood::core::InputError;
using namespace seaflood::coupling;

namespace {

Compartments good() {
  return read_compartments(fs::path(SEAFLOOD_TEST_DATA) / "compartments" / "good.toml");
}

}  // namespace

TEST(NsDomain, AxisNodesPassThroughEveryWallPlaneAndMergeCloseOnes) {
  // Planes at 0.3 and 0.32 (closer than half a 0.1 cell: merged into 0.3) and 0.7.
  const Eigen::VectorXd n = axis_nodes(0.0, 1.0, {0.3, 0.32, 0.7}, 0.1, 0.05);
  std::vector<double> v(n.data(), n.data() + n.size());
  ASSERT_EQ(v.front(), 0.0);
  ASSERT_EQ(v.back(), 1.0);
  EXPECT_EQ(std::count(v.begin(), v.end(), 0.3), 1);
  EXPECT_EQ(std::count(v.begin(), v.end(), 0.32), 0);
  EXPECT_EQ(std::count(v.begin(), v.end(), 0.7), 1);
  for (std::size_t k = 1; k < v.size(); ++k) {
    EXPECT_LE(v[k] - v[k - 1], 0.1 + 1e-12);
    EXPECT_GT(v[k] - v[k - 1], 0.05);
  }
}

// Refinement (issue 5): a 0.05 m zone at 0.40-0.45 on 0.1 m cells, fine 0.01, expansion 1.2.
// The target width min(0.1, 0.01 + 0.2 d) is that of cells growing by 1.2 from the zone.
TEST(NsDomain, AxisNodesRefineAZoneAndGradeAwayFromIt) {
  AxisRefinement r;
  r.fine = 0.01;
  r.expansion = 1.2;
  r.zones = {{0.40, 0.45}};
  const Eigen::VectorXd n = axis_nodes(0.0, 1.0, {0.40, 0.45}, 0.1, 0.05, r);
  std::vector<double> v(n.data(), n.data() + n.size());
  ASSERT_EQ(v.front(), 0.0);
  ASSERT_EQ(v.back(), 1.0);
  EXPECT_EQ(std::count(v.begin(), v.end(), 0.40), 1);
  EXPECT_EQ(std::count(v.begin(), v.end(), 0.45), 1);
  double widest = 0.0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double w = v[k] - v[k - 1], mid = 0.5 * (v[k] + v[k - 1]);
    widest = std::max(widest, w);
    EXPECT_LE(w, 0.1 + 1e-12);
    if (mid > 0.40 && mid < 0.45) {
      EXPECT_LE(w, 0.01 + 1e-9) << "in the zone at " << mid;
    }
    // Within an interval between planes the grading follows the target: neighbours differ
    // by no more than the expansion ratio (a few per cent for the rounding to whole cells).
    if (k >= 2 && v[k - 1] != 0.40 && v[k - 1] != 0.45) {
      const double ratio = w / (v[k - 1] - v[k - 2]);
      EXPECT_LT(std::max(ratio, 1.0 / ratio), 1.2 * 1.05) << "at " << mid;
    }
  }
  EXPECT_GT(widest, 0.09);  // the grading reaches the coarse cell
  // 5 cells in the zone and 24 graded ones beside it (29 in all), against 100 uniform 0.01s.
  EXPECT_LT(v.size(), 50u);
  // Without zones the refinement does nothing: the uniform grid of the first test.
  AxisRefinement none = r;
  none.zones.clear();
  EXPECT_EQ(axis_nodes(0.0, 1.0, {0.3, 0.7}, 0.1, 0.05, none),
            axis_nodes(0.0, 1.0, {0.3, 0.7}, 0.1, 0.05));
}

// The door of good.toml (0.2 x 0.1 m at x = 1) refined to 0.025 m cells on a 0.1 m grid:
// nodes on its edges, so its faces are exactly its area, 8 x 4 of them; the compartments
// still fill their boxes exactly, and the grid stays far below the uniform 0.025 m one.
TEST(NsDomain, OpeningsAreRefinedAndTheirEdgesLieOnNodes) {
  const Compartments cs = good();
  NsDomainOptions o;
  o.cell = 0.1;
  o.opening_cell = 0.025;
  o.expansion = 1.2;
  const NsDomain d = build_ns_domain(cs, o);
  ASSERT_EQ(d.openings.size(), 1u);
  EXPECT_EQ(d.openings[0].faces.size(), 32u);
  EXPECT_NEAR(d.openings[0].area, 0.02, 1e-12);
  EXPECT_NEAR(d.grid_volume[0], 0.5, 1e-12);
  EXPECT_NEAR(d.grid_volume[1], 0.5, 1e-12);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::VectorXd w = d.grid.widths(axis);
    EXPECT_LE(w.maxCoeff(), 0.1 + 1e-12);
  }
  // The cells beside the door's plane are fine, those at the compartments' far ends coarse.
  const Eigen::VectorXd wx = d.grid.widths(0);
  const Eigen::VectorXd nx = d.grid.nodes(0);
  for (Eigen::Index i = 0; i < wx.size(); ++i) {
    if (nx[i] == 1.0 || nx[i + 1] == 1.0) {
      EXPECT_LE(wx[i], 0.025 + 1e-9);
    }
  }
  EXPECT_GT(wx[0], 0.05);
  EXPECT_LT(d.grid.cell_count(), 80 * 40 * 20 / 4);
  // A bad expansion ratio is refused.
  o.expansion = 2.5;
  EXPECT_THROW(build_ns_domain(cs, o), std::invalid_argument);
}

// good.toml: box A (x 0-1) and prism B (x 1-2) touching at x = 1, with a 0.2 x 0.1 m door
// there. On 0.05 m cells the door is 4 x 2 faces, exactly its 0.02 m^2; the rest of the
// common wall (20 x 10 faces) is a plate; the compartments fill their boxes exactly.
TEST(NsDomain, CompartmentsSharePlatesAndTheDoorIsOpen) {
  const Compartments cs = good();
  NsDomainOptions o;
  o.cell = 0.05;
  const NsDomain d = build_ns_domain(cs, o);
  EXPECT_EQ(d.grid.cells(0), 40);
  EXPECT_EQ(d.grid.cells(1), 20);
  EXPECT_EQ(d.grid.cells(2), 10);
  ASSERT_EQ(d.grid_volume.size(), 2u);
  EXPECT_NEAR(d.grid_volume[0], 0.5, 1e-12);
  EXPECT_NEAR(d.grid_volume[1], 0.5, 1e-12);
  ASSERT_EQ(d.openings.size(), 1u);  // the damage is to the sea (and closed)
  EXPECT_EQ(cs.openings[static_cast<std::size_t>(d.openings[0].opening)].name, "door");
  EXPECT_EQ(d.openings[0].faces.size(), 8u);
  EXPECT_NEAR(d.openings[0].area, 0.02, 1e-12);
  EXPECT_EQ(d.grid.blocked_face_count(), 200 - 8);
  int solid = 0;
  for (int c = 0; c < d.grid.cell_count(); ++c) solid += d.grid.is_solid(c) ? 1 : 0;
  EXPECT_EQ(solid, 0);
}

TEST(NsDomain, OneCompartmentAloneHasNoPlate) {
  NsDomainOptions o;
  o.cell = 0.1;
  o.compartments = {"B"};
  const NsDomain d = build_ns_domain(good(), o);
  EXPECT_EQ(d.included, std::vector<int>{1});
  EXPECT_EQ(d.grid.blocked_face_count(), 0);
  EXPECT_TRUE(d.openings.empty());
}

TEST(NsDomain, BadInputNamesTheEntry) {
  NsDomainOptions o;
  o.cell = 0.05;
  o.compartments = {"A", "nothing"};
  try {
    build_ns_domain(good(), o);
    FAIL() << "no error for an unknown compartment";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "nothing");
  }
  // The box barge's 20 mm pipes cover no face centre of a 50 mm grid: with whole faces
  // they are refused; partly open, the pipe is the share of the faces it covers.
  const Compartments barge =
      read_compartments(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls/box-barge/compartments.toml");
  o.compartments = {"DB1", "DB2"};
  o.partly_open_faces = false;
  try {
    build_ns_domain(barge, o);
    FAIL() << "no error for an opening smaller than a cell";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "db1_db2");
    EXPECT_NE(std::string(e.what()).find("covers no face"), std::string::npos) << e.what();
  }
  o.partly_open_faces = true;
  const NsDomain pipe = build_ns_domain(barge, o);
  ASSERT_EQ(pipe.openings.size(), 1u);
  EXPECT_NEAR(pipe.openings[0].area, 0.25 * std::numbers::pi * 0.02 * 0.02, 1e-15);
  // A compartment thinner than half a cell (its wall planes merged) holds no cell centre.
  Compartments thin = good();
  thin.compartments.resize(1);
  thin.openings.clear();
  Compartment c;
  c.name = "C";
  c.shape = make_box({1.0, -0.5, 0.0}, {1.01, 0.5, 0.5});
  thin.compartments.push_back(c);
  o.compartments.clear();
  try {
    build_ns_domain(thin, o);
    FAIL() << "no error for a compartment without cells";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "C");
  }
}

// A sea box beside compartment A (x 0-1, its side y = 0.5): the cells outside A in the box
// are sea, the box's outer sides on the domain boundary are open (hydrostatic on y+, the
// atmosphere on top), and an open opening from A to the sea is the faces between them in
// its rectangle (here the damage in A's side at y = 0.5, 0.2 x 0.1 m: 8 faces of 0.05 m).
TEST(NsDomain, TheSeaBoxIsSeaWithOpenSidesAndTheDamageJoinsIt) {
  Compartments cs = good();
  cs.openings.clear();
  Opening damage;
  damage.name = "damage_side";
  damage.connects = {"A", "sea"};
  damage.compartment = {0, -1};
  damage.kind = OpeningKind::kVertical;
  damage.normal_axis = 1;
  damage.centre = Eigen::Vector3d(0.5, 0.5, 0.2);
  damage.width = 0.2;
  damage.height = 0.1;
  damage.area = 0.02;
  cs.openings.push_back(damage);
  NsDomainOptions o;
  o.cell = 0.05;
  o.compartments = {"A"};
  o.sea = NsDomainOptions::SeaBox{{0.0, 0.5, 0.0}, {1.0, 1.0, 0.6}};
  const NsDomain d = build_ns_domain(cs, o);
  ASSERT_TRUE(d.has_sea);
  int sea = 0;
  for (int c : d.cell_compartment) sea += c == NsDomain::kSea ? 1 : 0;
  // The box (20 x 10 x 12 cells) lies wholly outside A, which it touches at y = 0.5.
  EXPECT_EQ(sea, 20 * 10 * 12);
  EXPECT_EQ(d.boundaries.kind[static_cast<int>(seaflood::ns::Side::kYMax)],
            seaflood::ns::BoundaryKind::kHydrostatic);
  EXPECT_EQ(d.boundaries.kind[static_cast<int>(seaflood::ns::Side::kZMax)],
            seaflood::ns::BoundaryKind::kAtmosphere);
  EXPECT_EQ(d.boundaries.kind[static_cast<int>(seaflood::ns::Side::kYMin)],
            seaflood::ns::BoundaryKind::kNoSlipWall);
  ASSERT_EQ(d.openings.size(), 1u);
  EXPECT_EQ(d.openings[0].faces.size(), 8u);
  EXPECT_NEAR(d.openings[0].area, 0.02, 1e-12);
}

// The prr1-like double bottom and hold (prisms; hulls/prr1-like/compartments.toml) on 0.4 m
// cells inside a box of sea: nodes lie on the planes of their faces normal to an axis (the
// hold's vertical shell at y = 13.8629 m, its bulkhead at -12.3 m, the tank top at 2 m, the
// deck at 9 m, the keel's nearly flat bottom at 0.0375 m), but not at the tip of the bilge
// (y = +-13.4378 m, the double bottom's least and greatest y), which as a node cut the cells
// beside the shell in two and halved the Courant step where the hold breathes through its
// damage (docs/validation/cfd-coupling.md).
TEST(NsDomain, NodesLieOnFacePlanesNotOnTheTipOfABilge) {
  const Compartments cs = read_compartments(fs::path(SEAFLOOD_SOURCE_DIR) / "hulls" / "prr1-like" /
                                            "compartments.toml");
  NsDomainOptions o;
  o.cell = 0.4;
  o.compartments = {"DB", "hold"};
  o.sea = NsDomainOptions::SeaBox{Eigen::Vector3d(-6.0, -14.5, -2.0),
                                  Eigen::Vector3d(11.0, 16.0, 10.0)};
  const NsDomain d = build_ns_domain(cs, o);
  auto has_node = [&](int axis, double x) {
    const Eigen::VectorXd& n = d.grid.nodes(axis);
    return ((n.array() - x).abs() < 1e-9).any();
  };
  EXPECT_TRUE(has_node(1, 13.8629));
  EXPECT_TRUE(has_node(1, -12.3));
  EXPECT_TRUE(has_node(2, 2.0));
  EXPECT_TRUE(has_node(2, 9.0));
  EXPECT_TRUE(has_node(2, 0.0375));
  EXPECT_TRUE(has_node(0, -5.5));
  EXPECT_TRUE(has_node(0, 10.5));
  // Neither bilge tip is a node, and no cell across the breadth is under 0.3 m: the planes
  // at -14.5, -12.3, 13.8629 and 16 m leave intervals cut into cells of 0.36-0.4 m (with a
  // node at 13.4378 the 0.425 m beside the shell were two cells of 0.21 m).
  EXPECT_FALSE(has_node(1, 13.4378));
  EXPECT_FALSE(has_node(1, -13.4378));
  EXPECT_GT(d.grid.widths(1).minCoeff(), 0.3);
}

// Partly open faces (ns_domain.hpp partly_open_faces, the default): on 0.03 m cells no node
// lies on the door's edges (y = +-0.1, z = 0.05 and 0.15), yet its faces' open area is its
// 0.02 m^2 to round-off, and a circular door of 0.08 m diameter keeps pi d^2 / 4 (the disc's
// overlap with each face in closed form). Whole faces, open where their centre lies in the
// door, give 6 x 3 faces of 1/34 m (0.0156 m^2, 22% short) and 2 x 3 for the circle
// (0.00519 m^2, 3% over its 0.00503).
TEST(NsDomain, PartlyOpenFacesKeepEachOpeningsOwnArea) {
  Compartments cs = good();
  NsDomainOptions o;
  o.cell = 0.03;
  const NsDomain d = build_ns_domain(cs, o);
  ASSERT_EQ(d.openings.size(), 1u);
  EXPECT_NEAR(d.openings[0].area, 0.02, 1e-14);
  const auto& g = d.grid;
  double open = 0.0;
  int partly = 0;
  for (int f : d.openings[0].faces) {
    const auto dims = g.face_dims(0);
    const int j = (f / dims[0]) % dims[1], k = f / (dims[0] * dims[1]);
    const double share = g.open_fraction(0, f);
    EXPECT_GT(share, 0.0);
    EXPECT_LE(share, 1.0);
    EXPECT_FALSE(g.is_blocked_face(0, f));
    partly += share < 1.0 ? 1 : 0;
    open += share * g.widths(1)[j] * g.widths(2)[k];
  }
  EXPECT_NEAR(open, 0.02, 1e-14);
  EXPECT_EQ(d.openings[0].faces.size(), 8u * 5u);  // 6 x 3 whole, cut ones around them
  EXPECT_EQ(partly, 8 * 5 - 6 * 3);

  NsDomainOptions whole = o;
  whole.partly_open_faces = false;
  const NsDomain w = build_ns_domain(cs, whole);
  EXPECT_EQ(w.openings[0].faces.size(), 6u * 3u);
  EXPECT_FALSE(w.grid.has_partly_open_faces());
  EXPECT_NEAR(w.openings[0].area, 18.0 * std::pow(1.0 / 34.0, 2), 1e-14);

  Opening& door = cs.openings[0];
  door.circular = true;
  door.width = door.height = 0.08;
  door.area = 0.25 * std::numbers::pi * 0.08 * 0.08;
  const NsDomain c = build_ns_domain(cs, o);
  EXPECT_NEAR(c.openings[0].area, door.area, 1e-15);
  const NsDomain cw = build_ns_domain(cs, whole);
  EXPECT_EQ(cw.openings[0].faces.size(), 6u);
}
