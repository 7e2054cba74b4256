// The NS domain of the CFD floodwater model (thesis Fig. 6.1, DESIGN.md ns/): the floodable
// compartments of compartments.toml placed on one rectilinear grid, with plates between them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "coupling/compartments.hpp"
#include "ns/boundary_conditions.hpp"
#include "ns/grid.hpp"
#include "seakeeping/hull.hpp"

namespace seaflood::coupling {

// How the grid is laid out. Each axis gets a node on every plane in which a compartment's
// face lies (decks, bulkheads, the ends of a prism, its section's flat bottom and vertical
// sides; faces within about 2.6 deg of the plane count, but not the tip of an inclined face
// such as a bilge's), planes closer than merge_fraction * the local cell merged into one
// (so no sliver cells hold the time step down), and each interval between two planes is
// divided into cells no wider than `cell`. A compartment's walls then lie on grid planes
// where they are axis-aligned; an inclined shell (a prism's bilge) is a staircase of whole
// cells, each cell belonging to the compartment that holds its centre.
//
// Local refinement (issue 5; the thesis meshes its openings and the free surface at 0.01 m
// and grades away by about 1.2, Secs. 8.3-8.4): with opening_cell below cell, every open
// opening of the domain gets nodes on its edges and cells no wider than opening_cell over
// its extent and across its plate, growing away from it by `expansion` per cell up to
// `cell`; so does the sea's calm surface (refine_level_z) when given.
struct NsDomainOptions {
  double cell = 0.4;  // m, the largest cell width
  double merge_fraction = 0.5;
  double opening_cell = 0.0;  // m; 0 (or >= cell): no refinement
  double expansion = 1.2;     // width ratio of neighbouring cells away from a refined zone
  std::optional<double> refine_level_z;  // m, a level refined like an opening (the sea's)
  // A face that an opening's edge cuts is open over the share the opening covers
  // (ns::RectilinearGrid::open_fraction), so the opening keeps its own area on any grid;
  // false: whole faces, open where the face's centre lies in the opening (the records made
  // before 2026-12-25).
  bool partly_open_faces = true;
  // Compartments to include, by name; empty: all of the file's.
  std::vector<std::string> compartments;
  // The sea around the damage (thesis Fig. 6.1): a box in ship axes whose cells outside
  // the compartments and outside the hull are sea. The box's sides on the domain's
  // boundary become open: hydrostatic (the sea's pressure, ns::SeaFunction) on x and y,
  // atmospheric on top; its other sides are walls. Without a box every opening to the sea
  // stays closed.
  struct SeaBox {
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  };
  std::optional<SeaBox> sea;
  // The hull whose inside is not sea (nearest station's section, closed across its deck
  // edges); nullptr: every non-compartment cell of the sea box is sea.
  const seakeeping::Hull* hull = nullptr;
};

// Where each cell is and what each face between spaces is.
struct NsDomain {
  explicit NsDomain(ns::RectilinearGrid g) : grid(std::move(g)) {}
  // The grid in ship axes (x forward from amidships, y to port, z up from the baseline):
  // cells outside every included compartment are solid; faces between two compartments are
  // blocked (plates), except those an internal opening covers.
  ns::RectilinearGrid grid;
  static constexpr int kSolid = -1, kSea = -2;
  std::vector<int> cell_compartment;  // per cell: compartment index, kSolid or kSea
  // The domain's sides: open where the sea box reaches them, walls elsewhere.
  ns::DomainBoundaries boundaries;
  bool has_sea = false;
  std::vector<int> included;  // compartment indices in the domain
  // Per included compartment: its cells' volume (m^3), against the compartment's own
  // volume (the staircase of an inclined side changes it).
  std::vector<double> grid_volume;
  // The open faces of each open opening: internal ones between two included compartments,
  // and those to the sea when there is a sea box (between the compartment and sea cells).
  struct OpeningFaces {
    int opening = -1;  // index into Compartments::openings
    int axis = 0;      // normal of its faces
    std::vector<int> faces;
    double area = 0.0;  // m^2, the faces' total (the opening's own area is in Opening)
  };
  std::vector<OpeningFaces> openings;
};

// Throws core::InputError (naming the compartments file and the entry) for an unknown
// compartment name, a compartment with no cell at this resolution, or an open opening of
// the domain that covers no grid face; std::invalid_argument for a non-positive cell or a
// sea box that holds no sea cell. Openings to compartments left out stay closed, and so do
// those to the sea without a sea box (the intact ship with water, thesis Sec. 9.3.3). An
// opening to the sea opens the faces between its compartment and the sea that its
// rectangle or circle covers, projected in its plane (the shell may be a staircase of
// cells, as at a bilge); an internal one the faces of its plane (within half a cell). Each
// face is open over the share the opening covers (partly_open_faces) or, with whole faces,
// wholly where its centre lies in the opening.
//
// A point inside the hull: inside the polygon of the nearest station's section closed
// across its deck edges (the sea box around a damage lies where the hull is prismatic).
NsDomain build_ns_domain(const Compartments& compartments, const NsDomainOptions& options);
bool inside_hull(const seakeeping::Hull& hull, const Eigen::Vector3d& point);

// Refinement along one axis: the target width at x is min(cell, fine + (expansion - 1) d),
// d the distance from x to the nearest zone, which is the width of cells growing
// geometrically by `expansion` from `fine` at the zone. fine = 0 or no zone: uniform.
struct AxisRefinement {
  double fine = 0.0;  // m
  double expansion = 1.2;
  std::vector<std::pair<double, double>> zones;  // [from, to] (from == to: a plane), m
};

// Node coordinates on [lo, hi] through every plane of `planes` inside it (merged when
// closer than min_gap, scaled by the local target width over cell), each interval cut into
// cells no wider than the target width: equal cells without refinement; with it, nodes at
// equal steps of the integral of 1 / target width (so cells follow the target's grading).
Eigen::VectorXd axis_nodes(double lo, double hi, std::vector<double> planes, double cell,
                           double min_gap, const AxisRefinement& refinement = {});

}  // namespace seaflood::coupling
