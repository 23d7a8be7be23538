// Thins a map point cloud to what a plot can show: one value per cell of a 2D grid over two of
// the world axes. A report page then stays small whatever the map's size, and what it draws is
// what the full cloud would draw at that resolution.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace nodlab::metrics::report {

enum class Axis { kX = 0, kY = 1, kZ = 2 };

// Points kept by height before thinning [m]; the default keeps all.
struct HeightBand {
  double min_z_m = -1e30;
  double max_z_m = 1e30;
  bool Contains(float z) const { return z >= min_z_m && z <= max_z_m; }
};

// A regular grid over axes (u, v): cell (i, j) covers u in [u0 + i·cell, u0 + (i+1)·cell), and
// holds the highest z of the points in it, NaN where there is none.
struct HeightGrid {
  double u0_m = 0.0, v0_m = 0.0, cell_m = 0.1;
  int nu = 0, nv = 0;
  std::vector<float> max_z_m;  // nu·nv, index i + nu·j
  float At(int i, int j) const { return max_z_m[static_cast<size_t>(i) + nu * j]; }
  double UCentre(int i) const { return u0_m + (i + 0.5) * cell_m; }
  double VCentre(int j) const { return v0_m + (j + 0.5) * cell_m; }
};

// The grid over the band's points with square cells of at least min_cell_m, grown so that
// neither side exceeds max_cells. An empty grid (nu = nv = 0) when no point is in the band.
HeightGrid MaxHeightGrid(const std::vector<Eigen::Vector3f>& points, Axis u, Axis v,
                         const HeightBand& band, double min_cell_m, int max_cells);

// The centres (u, v) of the grid's occupied cells, in grid order.
std::vector<Eigen::Vector2d> OccupiedCellCentres(const HeightGrid& grid);

}  // namespace nodlab::metrics::report
