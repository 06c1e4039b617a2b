#pragma once
/// \file heightfield.hpp
/// The uneven surface of a 3-D task: z = z0 + h(x, y) over a grid of heights read from a CSV
/// file, with h the natural bicubic spline through the grid (C2: the normal and the curvature are
/// continuous everywhere), extended linearly outside the grid.
///
/// The grid: `columns` x `rows` nodes, node (i, j) at x = x0 + i dx, y = y0 + j dy with height
/// z0 + heights[j * columns + i]; in the CSV file a line is a row (fixed y, growing x from left to
/// right) and the lines go along +y (the first line is y = y0).
///
/// The spline is the tensor product of natural cubic splines (de Boor's bicubic spline
/// interpolation): the slopes h_x, h_y and the twist h_xy at every node come from 1-D natural
/// spline fits (second derivative 0 at the ends) along the rows and columns, and each cell is the
/// bicubic Hermite patch of its four corners. It interpolates the grid, is C2 in x and y, and
/// reproduces planes exactly. Outside the grid, h continues by its first-order expansion across
/// the edge, h(x, y) = P + P_x u_x + P_y u_y + P_xy u_x u_y at the nearest grid point (u the offset
/// beyond the edge; the natural end condition makes this C2 too): an edge of the plate continues as
/// its tangent plane.
///
/// The solid is below the surface for Solid::kInside (d > 0 under it), above for kOutside. The
/// closest point is found by a safeguarded Newton projection (Gauss-Newton where the Newton
/// matrix is not positive definite, backtracking on the squared distance) started at the
/// vertical foot (p_x, p_y): it converges to the closest point whenever p is within the surface's
/// reach (nearer than the smallest radius of curvature of a concave stretch, the case of any
/// contact), and farther away to a local minimum of the distance near the vertical foot, a
/// documented, deterministic answer. Tangents: the smallest rotation taking +z (-z for kOutside)
/// to n applied to (x, y) (to (x, -y)): smooth everywhere, since n never points opposite to it.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce {

/// A grid of heights as read from a CSV file (see the file comment for the layout).
struct HeightGrid {
  int columns = 0;              ///< nodes along x
  int rows = 0;                 ///< nodes along y
  std::vector<double> heights;  ///< heights[j * columns + i], m
};

/// Largest number of grid nodes a heightfield accepts (2048 x 2048).
inline constexpr long kMaxHeightNodes = 2048L * 2048L;

/// Reads a CSV grid of heights (m): one row of comma-separated numbers per line, every row as long
/// as the first, at least 2 x 2; blank lines and lines starting with '#' are skipped.
/// \throws std::invalid_argument "PATH:LINE: expected ..., found ..." (or "PATH: ...").
HeightGrid read_height_csv(const std::string& path);

/// The height of the surface and its derivatives at (x, y).
struct HeightSample {
  double z = 0.0;    ///< z0 + h(x, y), m
  double hx = 0.0;   ///< dh/dx
  double hy = 0.0;   ///< dh/dy
  double hxx = 0.0;  ///< d2h/dx2, 1/m
  double hxy = 0.0;  ///< d2h/dxdy, 1/m
  double hyy = 0.0;  ///< d2h/dy2, 1/m
};

/// The heightfield surface (dim 3).
class Heightfield final : public Surface {
 public:
  /// \param grid at least 2 x 2 finite heights.  \param origin (x0, y0, z0), m.
  /// \param spacing (dx, dy) > 0, m.  \throws std::invalid_argument on bad arguments.
  Heightfield(const HeightGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector2d& spacing,
              Solid solid);

  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "heightfield"; }
  void query(const VectorX& p, SurfaceQuery& out) const noexcept override;

  /// The surface's height and derivatives at (x, y) (world coordinates, m), anywhere.
  HeightSample height(double x, double y) const noexcept;

 private:
  /// The patch value and derivatives at grid coordinates (u, v) inside the grid.
  void patch(double u, double v, double* d) const noexcept;

  int nx_ = 0, ny_ = 0;
  Eigen::Vector3d origin_;
  double dx_ = 0.0, dy_ = 0.0;
  double side_ = 1.0;                      // +1 solid below, -1 solid above
  std::vector<double> f_, fx_, fy_, fxy_;  // per node: height, slopes (m/m), twist (1/m)
};

/// A heightfield from a grid (see Heightfield).
std::unique_ptr<Surface> make_heightfield(const HeightGrid& grid, const Eigen::Vector3d& origin,
                                          const Eigen::Vector2d& spacing, Solid solid);

}  // namespace fuzzyforce
