#include "metrics/report/error_figures.h"

#include <cstdio>

#include "metrics/metrics_keys.h"
#include "metrics/report/gnuplot_figure.h"

namespace nodlab::metrics::report {
namespace {

constexpr int kWidthPx = 1000;

std::string Fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

std::string WithoutMetrics(const std::optional<RunMetrics>& m) {
  return m ? "metrics.json has no " : "the run folder has no metrics.json, so no ";
}

void DrawPanel(GnuplotFigure& figure, int value_column, const std::string& ylabel,
               const std::string& title, const std::string& colour, const std::string& extra) {
  figure.Command("set ylabel '" + ylabel + "'");
  figure.Command("set title '" + title + "'");
  figure.Command(
      "plot $SEGMENTS using 1:" + std::to_string(value_column) +
      " with linespoints pt 7 ps 1.2 lw 2 lc rgb '" + colour +
      "' title 'mean over the segments', $SEGMENTS using 1:" + std::to_string(value_column) +
      ":(sprintf('n=%d', $4)) with labels offset 0,1.2 font ',10' notitle" + extra);
}

}  // namespace

FigureResult ErrorVsDistanceFigure(const std::optional<RunMetrics>& m) {
  const TrajectoryMetrics* trajectory = TrajectoryOf(m);
  if (!trajectory || trajectory->error_vs_distance.distance_m.empty()) {
    return FigureResult::Unavailable(WithoutMetrics(m) + keys::kErrorVsDistance);
  }
  const ErrorSeries& series = trajectory->error_vs_distance;
  GnuplotFigure figure;
  DataTable curve(2);
  for (size_t i = 0; i < series.distance_m.size(); ++i) {
    curve.AddRow({series.distance_m[i], series.error_m[i]});
  }
  figure.Data("ERROR", curve);
  figure.Command("set xlabel 'distance travelled [m]'");
  figure.Command("set ylabel 'position error [m]'");
  figure.Command("set grid lc rgb '#e0e0e0'");
  figure.Command("set key top left opaque box");
  figure.Command("set xrange [0:*]");
  figure.Command("set yrange [0:*]");
  std::string plots = "$ERROR using 1:2 with lines lw 2 lc rgb '" + std::string(kEstimateColour) +
                      "' title '|estimate - ground truth|'";
  if (const std::optional<double> target = DriftTargetOf(m)) {
    plots += ", x * " + Fixed(*target / 100.0, 6) + " with lines dt 2 lw 1.5 lc rgb '#c62828' " +
             "title 'drift target, " + Fixed(*target, 2) + " % of distance'";
  }
  figure.Command("plot " + plots);
  return {figure.RenderSvg(kWidthPx, 420, "error_"), ""};
}

FigureResult SegmentErrorFigure(const std::optional<RunMetrics>& m) {
  const TrajectoryMetrics* trajectory = TrajectoryOf(m);
  if (!trajectory || trajectory->segments.empty()) {
    return FigureResult::Unavailable(WithoutMetrics(m) + keys::kSegments);
  }
  GnuplotFigure figure;
  DataTable segments(4);
  // A figure metrics.json holds as null is NaN here, which gnuplot leaves out.
  for (const SegmentError& s : trajectory->segments) {
    segments.AddRow({s.length_m, s.trans_pct, s.rot_deg_per_m, static_cast<double>(s.count)});
  }
  figure.Data("SEGMENTS", segments);
  figure.Command("set multiplot layout 1,2");
  figure.Command("set xlabel 'segment length [m]'");
  figure.Command("set grid lc rgb '#e0e0e0'");
  figure.Command("set key top right");
  figure.Command("set offsets graph 0.08, graph 0.08, graph 0.2, 0");
  figure.Command("set yrange [0:*]");
  std::string target_line;
  if (const std::optional<double> target = DriftTargetOf(m)) {
    target_line = ", " + Fixed(*target, 4) + " with lines dt 2 lw 1.5 lc rgb '#c62828' title " +
                  "'drift target, " + Fixed(*target, 2) + " %'";
  }
  DrawPanel(figure, 2, "translational error [%]", "translation", kTruthColour, target_line);
  DrawPanel(figure, 3, "rotational error [deg/m]", "rotation", kEstimateColour, "");
  figure.Command("unset multiplot");
  return {figure.RenderSvg(kWidthPx, 420, "segments_"), ""};
}

}  // namespace nodlab::metrics::report
