#include "cli/slam_feed.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cpu_time.h"
#include "io/point_cloud_file.h"

namespace nodlab::cli {
namespace {

// Adds the calling thread's CPU time from construction to destruction to a total.
class CpuTimer {
 public:
  explicit CpuTimer(double* total_s) : total_s_(total_s), start_s_(ThreadCpuSeconds()) {}
  ~CpuTimer() { *total_s_ += ThreadCpuSeconds() - start_s_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double* total_s_;
  double start_s_;
};

}  // namespace

SlamFeed::SlamFeed(const scenario::Scenario& scenario, const sensors::LidarMount& mount,
                   double t_start_s, const slam::Pose3& T_world_body_start,
                   const std::string& out_dir)
    : estimate_(out_dir + "/estimate.tum") {
  {
    CpuTimer timer(&slam_cpu_s_);
    const slam::SlamConfig config = scenario::ResolvedSlamConfig(scenario);
    loam_ = std::make_unique<slam::Loam>(config, mount, T_world_body_start);
    // The threaded mode maps on the worker's thread, which the timers here do not see.
    if (config.threaded_mapping) loam_->set_stage_observer(&worker_cpu_);
  }
  if (scenario.output.octomap_resolution_m > 0.0) {
    occupancy_ = std::make_unique<OccupancyMap>(scenario.output.octomap_resolution_m,
                                                scenario.output.octomap_max_range_m, 5);
  }
  Write({{t_start_s, T_world_body_start}});
}

void SlamFeed::Add(const sensors::SensorStreams& streams) {
  // Most physics steps bring no sample: the clock is read only when the core has work.
  if (streams.imu.empty() && streams.servo.empty() && streams.scans.empty()) return;
  std::vector<slam::PoseEstimate> poses;
  std::vector<slam::RegisteredSweep> sweeps;
  {
    CpuTimer timer(&slam_cpu_s_);
    for (const sensors::ImuSample& s : streams.imu) loam_->AddImu(s);
    for (const sensors::ServoSample& s : streams.servo) loam_->AddServo(s);
    for (const sensors::LidarScan& s : streams.scans) loam_->AddScan(s);
    poses = loam_->TakePoses();
    sweeps = loam_->TakeSweeps();
  }
  Write(poses);
  for (const slam::RegisteredSweep& sweep : sweeps) {
    if (occupancy_) occupancy_->Insert(sweep);
  }
}

void SlamFeed::Write(const std::vector<slam::PoseEstimate>& poses) {
  for (const slam::PoseEstimate& p : poses) {
    if (p.t_s <= written_until_s_) continue;  // TUM files go forward in time
    estimate_.Write(p.t_s, p.T_world_body.translation(),
                    Eigen::Quaterniond(p.T_world_body.linear()));
    written_until_s_ = p.t_s;
  }
}

void SlamFeed::Finish(const std::string& out_dir) {
  std::vector<slam::PoseEstimate> poses;
  {
    CpuTimer timer(&slam_cpu_s_);
    loam_->Finish();
    poses = loam_->TakePoses();
  }
  Write(poses);
  estimate_.Close();
  std::vector<Eigen::Vector3d> map = loam_->mapping().edge_map().AllPoints();
  const std::vector<Eigen::Vector3d> planes = loam_->mapping().plane_map().AllPoints();
  map.insert(map.end(), planes.begin(), planes.end());
  io::WritePcd(out_dir + "/map.pcd", map);
  for (const slam::RegisteredSweep& sweep : loam_->TakeSweeps()) {
    if (occupancy_) occupancy_->Insert(sweep);
  }
  if (occupancy_) occupancy_->Write(out_dir + "/map.bt");
  const slam::SlamStats& st = loam_->stats();
  const Eigen::Vector3d& b = loam_->accel_bias_mps2();
  nlohmann::json events = nlohmann::json::array();
  for (const slam::SlamEvent& e : loam_->events())
    events.push_back({{"t_s", e.t_s}, {"what", e.what}});
  const nlohmann::json j = {{"scans", st.scans},
                            {"sweeps", st.sweeps},
                            {"odometry_runs", st.odometry_runs},
                            {"odometry_degenerate", st.odometry_degenerate},
                            {"odometry_unmatched", st.odometry_unmatched},
                            {"odometry_unconverged", st.odometry_unconverged},
                            {"odometry_gated", st.odometry_gated},
                            {"mapping_degenerate", st.mapping_degenerate},
                            {"mapping_unregistered", st.mapping_unregistered},
                            {"mapping_unconverged", st.mapping_unconverged},
                            {"map_edge_points", loam_->mapping().edge_map().size()},
                            {"map_plane_points", loam_->mapping().plane_map().size()},
                            {"accel_bias_mps2", {b.x(), b.y(), b.z()}},
                            {"heading_scale_error", loam_->heading_scale().scale_error()},
                            {"heading_scale_sigma", loam_->heading_scale().sigma()},
                            {"events", events}};
  std::ofstream out(out_dir + "/slam.json");
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(out_dir + "/slam.json: write failed");
}

std::string SlamFeed::SummaryLine() const {
  const slam::SlamStats& ss = loam_->stats();
  char line[320];
  std::snprintf(line, sizeof(line),
                "SLAM: %d sweeps, %d degenerate or unmatched registrations, %d unconverged "
                "solves, %d odometry answers replaced by the IMU's prediction (slam.json)",
                ss.sweeps,
                ss.odometry_degenerate + ss.odometry_unmatched + ss.mapping_degenerate +
                    ss.mapping_unregistered,
                ss.odometry_unconverged + ss.mapping_unconverged, ss.odometry_gated);
  return line;
}

}  // namespace nodlab::cli
