#include "metrics/report/map_figures.h"

#include <algorithm>
#include <cstdio>

#include "metrics/report/gnuplot_figure.h"
#include "metrics/report/map_thinning.h"

namespace nodlab::metrics::report {
namespace {

constexpr int kWidthPx = 1000;
constexpr double kCellM = 0.1;         // finest map cell drawn
constexpr int kMaxGridCells = 500;     // per side: bounds the page size for large maps
constexpr size_t kMaxMapDots = 15000;  // map points drawn under the trajectories
constexpr double kPathStepM = 0.05;    // trajectories drawn at this spacing
constexpr double kFloorClearanceM = 0.3;
// Measured on gnuplot 5.4's svg terminal at 12 pt: tic labels and axis labels, a key row below,
// and a colour box with its label on the right.
constexpr PlotMargins kKeyBelow{150.0, 140.0};
constexpr PlotMargins kColourBox{260.0, 110.0};

double HighestFlightZ(const RunFolder& run) {
  double top = -1e30;
  for (const StampedPose& p : run.ground_truth) top = std::max(top, p.p_world_m.z());
  return top;
}

std::string Fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

// The path's points on axes (u, v), one row each.
DataTable PathTable(const std::vector<Eigen::Vector3d>& path, int u, int v, PlotRange& range) {
  DataTable table(2);
  for (const Eigen::Vector3d& p : path) {
    table.AddRow({p[u], p[v]});
    range.Include(p[u], p[v]);
  }
  return table;
}

// The grid as a gnuplot matrix (one text row per v), and the `using` that puts each value at
// its cell's centre.
DataTable GridMatrix(const HeightGrid& grid) {
  DataTable table(grid.nu, 4);
  std::vector<double> row(grid.nu);
  for (int j = 0; j < grid.nv; ++j) {
    for (int i = 0; i < grid.nu; ++i) row[i] = grid.At(i, j);
    table.AddRow(row);
  }
  return table;
}

std::string GridUsing(const HeightGrid& grid) {
  const std::string c = Fixed(grid.cell_m, 6);
  return "matrix using (" + Fixed(grid.u0_m, 6) + "+($1+0.5)*" + c + "):(" + Fixed(grid.v0_m, 6) +
         "+($2+0.5)*" + c + "):3";
}

void AddPaths(GnuplotFigure& figure, const RunFolder& run, int u, int v, PlotRange& range,
              std::string& plots) {
  figure.Data("TRUTH", PathTable(ThinnedPath(run.ground_truth, kPathStepM), u, v, range));
  plots += ", $TRUTH using 1:2 with lines lw 2 lc rgb '" + std::string(kTruthColour) +
           "' title 'ground truth'";
  if (!run.estimate.empty()) {
    figure.Data("ESTIMATE", PathTable(ThinnedPath(run.estimate, kPathStepM), u, v, range));
    plots += ", $ESTIMATE using 1:2 with lines lw 1.5 lc rgb '" + std::string(kEstimateColour) +
             "' title 'LOAM estimate'";
  }
}

void SetEqualAxes(GnuplotFigure& figure, const PlotRange& range, const char* xlabel,
                  const char* ylabel) {
  figure.Command("set size ratio -1");
  figure.Command(range.Commands());
  figure.Command(std::string("set xlabel '") + xlabel + "'");
  figure.Command(std::string("set ylabel '") + ylabel + "'");
  figure.Command("set grid lc rgb '#e0e0e0'");
  figure.Command("set key outside below center horizontal");
}

}  // namespace

FigureResult TrajectoryOverMapFigure(const RunFolder& run) {
  const HeightBand band{kFloorClearanceM, HighestFlightZ(run) + 0.5};
  // Each dot is ~100 bytes of SVG: coarser cells until the dots fit the budget.
  std::vector<Eigen::Vector2d> dots;
  for (double cell_m = kCellM;; cell_m *= 1.5) {
    dots = OccupiedCellCentres(
        MaxHeightGrid(run.map_points_world, Axis::kX, Axis::kY, band, cell_m, kMaxGridCells));
    if (dots.size() <= kMaxMapDots) break;
  }
  PlotRange range;
  DataTable map(2, 6);
  for (const Eigen::Vector2d& c : dots) {
    map.AddRow({c.x(), c.y()});
    range.Include(c.x(), c.y());
  }
  GnuplotFigure figure;
  std::string plots;
  if (map.rows() > 0) {
    figure.Data("MAP", map);
    plots = "$MAP using 1:2 with points pt 7 ps 0.25 lc rgb '#c4c4c4' title 'map points'";
  } else {
    plots = "NaN notitle";  // keeps the plot command's shape when the run has no map
  }
  AddPaths(figure, run, 0, 1, range, plots);
  const Eigen::Vector3d& start = run.ground_truth.front().p_world_m;
  DataTable takeoff(2);
  takeoff.AddRow({start.x(), start.y()});
  figure.Data("TAKEOFF", takeoff);
  plots += ", $TAKEOFF using 1:2 with points pt 9 ps 2 lc rgb '" + std::string(kTakeoffColour) +
           "' title 'take-off'";
  range.Pad(1.0);
  SetEqualAxes(figure, range, "x [m]", "y [m]");
  figure.Command("plot " + plots);
  return {figure.RenderSvg(kWidthPx, EqualAspectHeightPx(range, kWidthPx, kKeyBelow, 300, 1100),
                           "trajectory_"),
          ""};
}

FigureResult MapTopViewFigure(const RunFolder& run) {
  if (!run.has_map) return FigureResult::Unavailable("the run folder has no map.pcd");
  const HeightBand band{-1e30, HighestFlightZ(run) + 1.0};
  const HeightGrid grid =
      MaxHeightGrid(run.map_points_world, Axis::kX, Axis::kY, band, kCellM, kMaxGridCells);
  if (grid.nu == 0) return FigureResult::Unavailable("map.pcd holds no point below the cut");
  PlotRange range;
  range.Include(grid.u0_m, grid.v0_m);
  range.Include(grid.u0_m + grid.nu * grid.cell_m, grid.v0_m + grid.nv * grid.cell_m);
  range.Pad(0.5);
  GnuplotFigure figure;
  figure.Data("TOP", GridMatrix(grid));
  SetEqualAxes(figure, range, "x [m]", "y [m]");
  figure.Command("unset key");
  figure.Command(kHeightPalette);
  // Worlds put their floor at z = 0: the colours run from the floor to the cut.
  figure.Command("set cbrange [0:" + Fixed(band.max_z_m, 2) + "]");
  figure.Command("set cblabel 'height z [m]'");
  figure.Command("set title 'highest map point per " + Fixed(grid.cell_m, 2) +
                 " m cell, up to z = " + Fixed(band.max_z_m, 2) + " m'");
  figure.Command("plot $TOP " + GridUsing(grid) + " with image notitle");
  return {figure.RenderSvg(kWidthPx, EqualAspectHeightPx(range, kWidthPx, kColourBox, 300, 1100),
                           "maptop_"),
          ""};
}

FigureResult MapSideViewFigure(const RunFolder& run) {
  if (!run.has_map) return FigureResult::Unavailable("the run folder has no map.pcd");
  const HeightGrid grid =
      MaxHeightGrid(run.map_points_world, Axis::kX, Axis::kZ, HeightBand{}, kCellM, kMaxGridCells);
  if (grid.nu == 0) return FigureResult::Unavailable("map.pcd holds no point");
  PlotRange range;
  range.Include(grid.u0_m, grid.v0_m);
  range.Include(grid.u0_m + grid.nu * grid.cell_m, grid.v0_m + grid.nv * grid.cell_m);
  GnuplotFigure figure;
  figure.Data("SIDE", GridMatrix(grid));
  std::string plots = "$SIDE " + GridUsing(grid) + " with image notitle";
  AddPaths(figure, run, 0, 2, range, plots);
  range.Pad(0.3);
  SetEqualAxes(figure, range, "x [m]", "z [m]");
  figure.Command(kHeightPalette);
  // The vertical axis is the height: the colours need no scale of their own.
  figure.Command("unset colorbox");
  figure.Command("set ytics 1");
  figure.Command("plot " + plots);
  return {figure.RenderSvg(kWidthPx, EqualAspectHeightPx(range, kWidthPx, kKeyBelow, 150, 1100),
                           "mapside_"),
          ""};
}

}  // namespace nodlab::metrics::report
