#include "metrics/report/map_thinning.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nodlab::metrics::report {

HeightGrid MaxHeightGrid(const std::vector<Eigen::Vector3f>& points, Axis u, Axis v,
                         const HeightBand& band, double min_cell_m, int max_cells) {
  const int iu = static_cast<int>(u), iv = static_cast<int>(v);
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  for (const Eigen::Vector3f& p : points) {
    if (!band.Contains(p.z())) continue;
    lo = lo.cwiseMin(Eigen::Vector2d(p[iu], p[iv]));
    hi = hi.cwiseMax(Eigen::Vector2d(p[iu], p[iv]));
  }
  HeightGrid grid;
  if (lo.x() > hi.x()) return grid;
  const double extent_m = (hi - lo).maxCoeff();
  grid.cell_m = std::max(min_cell_m, extent_m / std::max(1, max_cells - 1));
  grid.u0_m = std::floor(lo.x() / grid.cell_m) * grid.cell_m;
  grid.v0_m = std::floor(lo.y() / grid.cell_m) * grid.cell_m;
  auto cells = [&](double from, double to) {
    return std::clamp(static_cast<int>(std::floor((to - from) / grid.cell_m)) + 1, 1, max_cells);
  };
  grid.nu = cells(grid.u0_m, hi.x());
  grid.nv = cells(grid.v0_m, hi.y());
  grid.max_z_m.assign(static_cast<size_t>(grid.nu) * grid.nv,
                      std::numeric_limits<float>::quiet_NaN());
  for (const Eigen::Vector3f& p : points) {
    if (!band.Contains(p.z())) continue;
    const int i = std::clamp(static_cast<int>((p[iu] - grid.u0_m) / grid.cell_m), 0, grid.nu - 1);
    const int j = std::clamp(static_cast<int>((p[iv] - grid.v0_m) / grid.cell_m), 0, grid.nv - 1);
    float& cell = grid.max_z_m[static_cast<size_t>(i) + grid.nu * j];
    if (std::isnan(cell) || p.z() > cell) cell = p.z();
  }
  return grid;
}

std::vector<Eigen::Vector2d> OccupiedCellCentres(const HeightGrid& grid) {
  std::vector<Eigen::Vector2d> centres;
  for (int j = 0; j < grid.nv; ++j) {
    for (int i = 0; i < grid.nu; ++i) {
      if (!std::isnan(grid.At(i, j))) centres.emplace_back(grid.UCentre(i), grid.VCentre(j));
    }
  }
  return centres;
}

}  // namespace nodlab::metrics::report
