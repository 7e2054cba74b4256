// The compartments and openings of a ship (hulls/<ship>/compartments.toml): convex
// floodable spaces with a permeability, and the openings between them and to the sea.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/compartment_geometry.hpp"

namespace seaflood::coupling {

struct Compartment {
  std::string name;
  ConvexPolyhedron shape;         // ship axes, m
  double permeability = 1.0;      // floodable fraction of the volume, (0, 1]
  double floodable_volume = 0.0;  // volume(shape) * permeability, m^3
};

// The floodwater of a compartment below the plane up . p = level: water_below of its shape
// with the volume, the inertia, the free-surface area and the free-surface inertia scaled by the
// permeability (so that d volume / d level = surface_area still holds); centroids as for
// the empty shape.
WaterBody floodwater_below(const Compartment& c, const Eigen::Vector3d& up, double level,
                           bool inertia = false);
// The level at which floodwater_below(c, up, level).volume == volume.
double level_for_floodwater(const Compartment& c, const Eigen::Vector3d& up, double volume);

enum class OpeningKind {
  kVertical,    // in a wall; the normal is along x or y
  kHorizontal,  // in a deck or the bottom; the normal is along z
};

struct Opening {
  std::string name;
  // The two spaces it joins, compartments or "sea"; flow is positive INTO the first.
  std::array<std::string, 2> connects;
  std::array<int, 2> compartment{-1, -1};  // indices into Compartments::compartments, -1 = sea
  OpeningKind kind = OpeningKind::kVertical;
  int normal_axis = 0;                               // 0 = x, 1 = y, 2 = z (horizontal kind)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // m, ship axes
  // Vertical kind: width = horizontal extent, height = vertical extent. Horizontal kind:
  // width = extent along x, height = extent along y. A circle has both = its diameter.
  double width = 0.0, height = 0.0;  // m
  double area = 0.0;                 // m^2
  bool circular = false;
  double discharge_coefficient = 0.6;
  bool open = true;
  bool to_sea() const { return compartment[0] < 0 || compartment[1] < 0; }
};

// An air pipe (or small hole) from a compartment to the atmosphere ([[vent]]): the CFD
// floodwater passes the compartment's air through it by the orifice law (ns::Vent, docs/
// validation/ns-trapped-air.md); the quasi-static model treats every compartment as vented.
struct Vent {
  std::string name;
  std::string compartment;
  int compartment_index = -1;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // m, ship axes: inside the compartment
  double area = 0.0;                             // m^2
  double discharge_coefficient = 0.6;
};

struct Compartments {
  std::filesystem::path file;
  std::vector<Compartment> compartments;
  std::vector<Opening> openings;
  std::vector<Vent> vents;
  // Index of the compartment called name, or -1 if there is none ("sea" included).
  int index_of(const std::string& name) const;
};

// Reads and checks a compartments file. Unknown keys; duplicate names; a box with
// min >= max; an empty, degenerate or non-convex prism section; a permeability outside
// (0, 1]; overlapping compartments (touching walls are fine); an opening that joins an
// unknown name, a compartment to itself or the sea to the sea; a sea opening whose name does
// not begin with "damage"; an opening centre more than 1 mm outside a compartment it joins;
// a non-positive size; a discharge coefficient outside (0, 1]; a vent into an unknown
// compartment or outside its compartment: each a core::InputError naming the file, line
// and key.
Compartments read_compartments(const std::filesystem::path& file);

}  // namespace seaflood::coupling
