// Everything metrics.json holds about one `nodlab run`: the trajectory figures (absent when SLAM
// was off or the flight did not land), the map scores (filled by the map-accuracy code), and the
// run's cost.
#pragma once

#include <optional>
#include <string>

#include "metrics/flight_figures.h"
#include "metrics/trajectory_metrics.h"

namespace nodlab::metrics {

// Accuracy of the run's maps against the world; each absent until it is measured.
struct MapScores {
  std::optional<double> map_error_mean_m;   // map.pcd points to the nearest world surface, mean
  std::optional<double> map_error_p95_m;    // the same, 95th percentile
  std::optional<double> octomap_precision;  // map.bt occupied voxels that are occupied in truth
  std::optional<double> octomap_recall;     // true occupied voxels that map.bt has occupied
};

// What the run cost. Apart from sim_time_s these differ from run to run (RunCostVaries).
struct RunCost {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;      // sim time over wall time
  std::optional<double> slam_cpu_s;  // CPU time inside the SLAM core (with the threaded mode's
                                     // mapping worker); absent without SLAM
  double peak_rss_mb = 0.0;          // the process's resident-set high-water mark
};

struct RunMetrics {
  std::string environment;  // "indoor" or "outdoor"
  double drift_target_pct = 0.0;
  std::optional<TrajectoryMetrics> trajectory;
  // From the ground truth, whenever it could be read; with a trajectory, its flight figures.
  std::optional<FlightFigures> flight;
  MapScores map;
  RunCost cost;
};

}  // namespace nodlab::metrics
