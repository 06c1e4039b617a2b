#pragma once
/// \file spec.hpp
/// surface: the workpiece of a scenario, as plain SI values (turned into a Surface by
/// make_surface in geometry/build.hpp).

#include <string>
#include <vector>

namespace fuzzyforce {

/// Which side of the surface is the workpiece.
enum class Solid { kInside, kOutside };

/// surface: the workpiece contour. Points and directions have one value per axis of the space the
/// surface lives in: 2 for the curves (circle, line, ellipse), 3 for the surfaces (plane, sphere,
/// cylinder, heightfield, mesh).
struct SurfaceSpec {
  std::string type = "circle";          ///< circle | line | ellipse | plane | sphere | cylinder | heightfield | mesh
  std::vector<double> center{0.0, 0.0};     ///< circle, ellipse, sphere, m
  double radius = 0.0;                      ///< circle, sphere, cylinder, m
  std::vector<double> semi_axes{0.0, 0.0};  ///< ellipse, m
  double angle = 0.0;                       ///< ellipse, rad
  std::vector<double> point{0.0, 0.0};      ///< line, plane, cylinder (a point of the axis), m
  std::vector<double> normal{0.0, 1.0};     ///< line, plane: outward normal for solid: inside
  std::vector<double> axis{0.0, 0.0, 1.0};  ///< cylinder: direction of the axis (any length)
  /// heightfield: the CSV grid of heights; mesh: the STL file (a path as given, or as the
  /// scenario loader resolved it against the scenario's folder)
  std::string file;
  /// heightfield: [x0, y0, z0], the position of grid node (0, 0) at height 0; mesh: the offset
  /// added to the scaled file coordinates, m
  std::vector<double> origin{0.0, 0.0, 0.0};
  std::vector<double> spacing{0.0, 0.0};    ///< heightfield: [dx, dy] between grid nodes, m
  double scale = 1.0;                       ///< mesh: file units to m (0.001 for a file in mm)
  double crease_angle = 30.0;               ///< mesh: deg; the smooth normal does not smooth across an edge whose faces differ by more
  Solid solid = Solid::kInside;
  bool operator==(const SurfaceSpec&) const = default;
};

}  // namespace fuzzyforce
