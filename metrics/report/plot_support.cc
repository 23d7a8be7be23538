#include "metrics/report/plot_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nodlab::metrics::report {

void PlotRange::Include(double u, double v) {
  u_min = std::min(u_min, u);
  u_max = std::max(u_max, u);
  v_min = std::min(v_min, v);
  v_max = std::max(v_max, v);
}

void PlotRange::Pad(double margin_m) {
  u_min -= margin_m;
  u_max += margin_m;
  v_min -= margin_m;
  v_max += margin_m;
}

std::string PlotRange::Commands() const {
  char text[160];
  std::snprintf(text, sizeof(text), "set xrange [%.3f:%.3f]\nset yrange [%.3f:%.3f]", u_min, u_max,
                v_min, v_max);
  return text;
}

int EqualAspectHeightPx(const PlotRange& range, int width_px, const PlotMargins& margins,
                        int min_px, int max_px) {
  const double plot_width_px = width_px - margins.horizontal_px;
  const double aspect = (range.v_max - range.v_min) / std::max(1e-9, range.u_max - range.u_min);
  const int height = static_cast<int>(std::lround(plot_width_px * aspect + margins.vertical_px));
  return std::clamp(height, min_px, max_px);
}

std::vector<Eigen::Vector3d> ThinnedPath(const std::vector<StampedPose>& trajectory,
                                         double min_step_m) {
  std::vector<Eigen::Vector3d> path;
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Vector3d& p = trajectory[i].p_world_m;
    if (path.empty() || (p - path.back()).norm() >= min_step_m || i + 1 == trajectory.size()) {
      path.push_back(p);
    }
  }
  return path;
}

}  // namespace nodlab::metrics::report
