// What the report's figures share: the outcome of drawing one, equal-aspect ranges and canvas
// sizes for the spatial plots, trajectories thinned to what a plot can show, and the colours.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "metrics/report/run_folder.h"

namespace nodlab::metrics::report {

// An SVG, or why the figure could not be drawn (its input is not in the run folder).
struct FigureResult {
  std::string svg;
  std::string unavailable_reason;
  static FigureResult Unavailable(std::string reason) { return {"", std::move(reason)}; }
};

// An axis-aligned rectangle in plot coordinates [m].
struct PlotRange {
  double u_min = 1e30, u_max = -1e30, v_min = 1e30, v_max = -1e30;
  bool empty() const { return u_min > u_max; }
  void Include(double u, double v);
  void Pad(double margin_m);
  // "set xrange [..]" and "set yrange [..]" commands.
  std::string Commands() const;
};

// Gnuplot's room around the plot area for tic labels, axis labels, a colour box and a key [px].
struct PlotMargins {
  double horizontal_px = 170.0;
  double vertical_px = 130.0;
};

// The canvas height that fits the range at equal scale on both axes in a canvas width_px wide
// with those margins, clamped to [min_px, max_px].
int EqualAspectHeightPx(const PlotRange& range, int width_px, const PlotMargins& margins,
                        int min_px, int max_px);

// The trajectory with points closer than min_step_m to the last kept one dropped (hovering and
// in-place turns add nothing to a plot); the last point is always kept.
std::vector<Eigen::Vector3d> ThinnedPath(const std::vector<StampedPose>& trajectory,
                                         double min_step_m);

// A perceptually ordered palette (viridis' stops) for heights.
constexpr const char* kHeightPalette =
    "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21908d', 3 '#5dc863', 4 '#fde725')";
constexpr const char* kTruthColour = "#1f4e9c";
constexpr const char* kEstimateColour = "#e0601c";
constexpr const char* kTakeoffColour = "#2e7d32";

}  // namespace nodlab::metrics::report
