// Map thinning for plots: the grid's cells, extent and per-cell maximum worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "metrics/report/map_thinning.h"

using namespace nodlab::metrics::report;

TEST_CASE("each grid cell holds the highest point in it, within the height band") {
  const std::vector<Eigen::Vector3f> points = {{0.05f, 0.05f, 1.0f},
                                               {0.07f, 0.02f, 2.0f},    // cell (0, 0): highest 2
                                               {0.25f, 0.05f, 0.5f},    // cell (2, 0)
                                               {0.15f, 0.15f, 5.0f},    // above the band: dropped
                                               {0.05f, 0.35f, -1.0f}};  // below the band: dropped
  const HeightGrid grid = MaxHeightGrid(points, Axis::kX, Axis::kY, HeightBand{0.0, 3.0}, 0.1, 100);
  REQUIRE(grid.nu == 3);
  REQUIRE(grid.nv == 1);
  CHECK(grid.cell_m == Approx(0.1));
  CHECK(grid.u0_m == Approx(0.0).margin(1e-12));
  CHECK(grid.v0_m == Approx(0.0).margin(1e-12));
  CHECK(grid.At(0, 0) == 2.0f);
  CHECK(std::isnan(grid.At(1, 0)));
  CHECK(grid.At(2, 0) == 0.5f);
  const std::vector<Eigen::Vector2d> centres = OccupiedCellCentres(grid);
  REQUIRE(centres.size() == 2);
  CHECK(centres[0].x() == Approx(0.05));
  CHECK(centres[0].y() == Approx(0.05));
  CHECK(centres[1].x() == Approx(0.25));
}

TEST_CASE("the grid over x-z uses z as the second axis, and cells grow to bound its size") {
  std::vector<Eigen::Vector3f> wall;
  for (int i = 0; i <= 1000; ++i) wall.emplace_back(-50.0f + 0.1f * i, 7.0f, 0.003f * i);
  const HeightGrid side = MaxHeightGrid(wall, Axis::kX, Axis::kZ, HeightBand{}, 0.1, 50);
  // 100 m over at most 50 cells: cells of 100 / 49 m, so that both ends fit.
  CHECK(side.cell_m == Approx(100.0 / 49.0).epsilon(1e-6));
  CHECK(side.nu <= 50);
  CHECK(side.u0_m <= -50.0);
  CHECK(side.u0_m + side.nu * side.cell_m >= 50.0);
  // The z extent is 3 m: two rows of 2.04 m; the rising line fills one of them in every column.
  CHECK(side.nv == 2);
  for (int i = 0; i < side.nu; ++i) {
    CHECK(!(std::isnan(side.At(i, 0)) && std::isnan(side.At(i, 1))));
  }
  CHECK(MaxHeightGrid({}, Axis::kX, Axis::kY, HeightBand{}, 0.1, 50).nu == 0);
}
