#include "cli/sensor_export.h"

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <utility>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <nlohmann/json.hpp>

#include "cli/export_readme.h"
#include "cli/sweep_splitter.h"
#include "io/atomic_file.h"
#include "io/pcl_cloud_writer.h"
#include "sensors/motion_history.h"

namespace nodlab_export {
// One exported return: lidar_base coordinates, intensity, seconds since the sweep's start.
struct EIGEN_ALIGN16 PcdPoint {
  PCL_ADD_POINT4D;
  float intensity;
  float t;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};
}  // namespace nodlab_export

POINT_CLOUD_REGISTER_POINT_STRUCT(nodlab_export::PcdPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(float, t, t))

namespace nodlab::cli {
namespace {

namespace fs = std::filesystem;

// A text file whose rows are held until Flush and then written with one unbuffered write, so
// the file on disk always ends with a whole row.
class RowFile {
 public:
  RowFile(const fs::path& path, const std::string& header)
      : path_(path.string()), file_(std::fopen(path_.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path_ + ": cannot create file");
    std::setvbuf(file_, nullptr, _IONBF, 0);
    pending_ = header;
    Flush();
  }
  ~RowFile() {
    if (file_) std::fclose(file_);
  }
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;

  __attribute__((format(printf, 2, 3))) void Row(const char* fmt, ...) {
    char line[512];
    va_list args;
    va_start(args, fmt);
    const int n = std::vsnprintf(line, sizeof(line), fmt, args);
    va_end(args);
    pending_.append(line, static_cast<size_t>(std::min<int>(n, sizeof(line) - 1)));
  }
  void Flush() {
    if (pending_.empty()) return;
    if (std::fwrite(pending_.data(), 1, pending_.size(), file_) != pending_.size()) {
      throw std::runtime_error(path_ + ": write failed");
    }
    pending_.clear();
  }
  void Close() {
    Flush();
    const bool failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed) throw std::runtime_error(path_ + ": write failed");
  }

 private:
  std::string path_;
  std::FILE* file_;
  std::string pending_;
};

void WriteSweepPcd(const fs::path& path, const RawSweep& sweep,
                   const Eigen::Isometry3d& T_base_body) {
  pcl::PointCloud<nodlab_export::PcdPoint> cloud;
  cloud.reserve(sweep.points.size());
  for (const SweepPoint& p : sweep.points) {
    const Eigen::Vector3d q = T_base_body * p.p_body;
    nodlab_export::PcdPoint out;
    out.x = static_cast<float>(q.x());
    out.y = static_cast<float>(q.y());
    out.z = static_cast<float>(q.z());
    out.data[3] = 1.0f;
    out.intensity = static_cast<float>(p.intensity);
    out.t = static_cast<float>(p.t_s - sweep.t_start_s);
    cloud.push_back(out);
  }
  io::WritePclCloud(path.string(), cloud);
}

nlohmann::json PoseJson(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({T(i, 0), T(i, 1), T(i, 2), T(i, 3)});
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  return {{"translation_m", {p.x(), p.y(), p.z()}},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"matrix", rows}};
}

// The servo turns lidar_base about an axis through a point: T_base_lidar(angle) =
// T_hinge_lidar^-1 * Rot(axis_hinge, angle) * T_hinge_lidar.
nlohmann::json ExtrinsicsJson(const scenario::Scenario& s, const sensors::LidarMount& mount) {
  const Eigen::Isometry3d T_body_base = mount.BodyFromLidar(0.0);
  const Eigen::Isometry3d T_base_hinge = mount.T_hinge_lidar.inverse();
  const Eigen::Vector3d axis_base = T_base_hinge.linear() * mount.axis_hinge;
  const Eigen::Vector3d point_base = T_base_hinge.translation();
  const Eigen::Vector3d axis_body = mount.T_body_hinge.linear() * mount.axis_hinge;
  const Eigen::Vector3d point_body = mount.T_body_hinge.translation();
  return {
      {"frames",
       "body = IMU (FLU, origin at the Pixhawk IMU); lidar_base = the UTM-30LX optical frame at "
       "servo angle 0 (scan plane x-y, x along step 540), fixed on the body; T_a_b maps b "
       "coordinates to a: p_a = T_a_b * p_b"},
      {"T_body_lidar_base", PoseJson(T_body_base)},
      {"T_lidar_base_body", PoseJson(T_body_base.inverse())},
      {"servo_axis",
       {{"direction_lidar_base", {axis_base.x(), axis_base.y(), axis_base.z()}},
        {"point_lidar_base_m", {point_base.x(), point_base.y(), point_base.z()}},
        {"direction_body", {axis_body.x(), axis_body.y(), axis_body.z()}},
        {"point_body_m", {point_body.x(), point_body.y(), point_body.z()}},
        {"angle", "right-handed about the direction; 0 = LiDAR level (tick 512)"}}},
      {"encoder",
       {{"latency_s", s.sensors.encoder.latency_s},
        {"rad_per_tick", sensors::Ax18a::kRadPerTick},
        {"centre_tick", sensors::Ax18a::kCentreTick},
        {"poll_rate_hz", s.sensors.encoder.poll_rate_hz}}},
      {"imu", {{"frame", "body"}, {"rate_hz", s.sensors.imu.rate_hz}}},
      {"lidar",
       {{"steps", sensors::Utm30lx::kSteps},
        {"step_period_s", sensors::Utm30lx::kStepPeriodS},
        {"scan_period_s", sensors::Utm30lx::kScanPeriodS},
        {"step_angle_rad", sensors::Utm30lx::kStepAngleRad}}},
  };
}

}  // namespace

struct SensorExport::Impl {
  Impl(const fs::path& dir, const scenario::Scenario& s, const sensors::LidarMount& mount)
      : dir(dir),
        splitter(scenario::ResolvedSlamConfig(s), mount),
        T_body_base(mount.BodyFromLidar(0.0)),
        T_base_body(T_body_base.inverse()),
        history(1.0),
        sweeps_csv(dir / "sweeps.csv", "index,file,t_start_s,t_end_s,points,slam_t0_s,slam_t1_s\n"),
        poses_start(dir / "lidar_poses_true.tum", ""),
        poses_end(dir / "lidar_poses_true_end.tum", ""),
        imu(dir / "imu.csv",
            "t_s,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2,"
            "qw,qx,qy,qz\n"),
        servo(dir / "servo.csv", "t_s,t_latched_s,position_tick,angle_rad\n"),
        latency_s(s.sensors.encoder.latency_s) {}

  Eigen::Isometry3d WorldFromBase(double t_s) const;
  void CacheOpenStart();
  void Write(const RawSweep& sweep);
  void WritePose(RowFile* file, double t_s, const Eigen::Isometry3d& T);
  void FlushRows();

  fs::path dir;
  SweepSplitter splitter;
  Eigen::Isometry3d T_body_base, T_base_body;
  sensors::MotionHistory history;
  // The open sweep's true start pose, taken while the motion history still covers it.
  std::optional<std::pair<double, Eigen::Isometry3d>> open_start;
  RowFile sweeps_csv, poses_start, poses_end, imu, servo;
  double latency_s;
  int written = 0;
};

Eigen::Isometry3d SensorExport::Impl::WorldFromBase(double t_s) const {
  if (!history.Covers(t_s))
    throw std::logic_error("export: the true motion no longer covers a sweep");
  const sensors::MotionSample m = history.At(t_s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.q_world_body.toRotationMatrix();
  T.translation() = m.p_world_body;
  return T * T_body_base;
}

void SensorExport::Impl::CacheOpenStart() {
  const RawSweep* open = splitter.open_sweep();
  if (!open || (open_start && open_start->first == open->t_start_s)) return;
  open_start.emplace(open->t_start_s, WorldFromBase(open->t_start_s));
}

void SensorExport::Impl::WritePose(RowFile* file, double t_s, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d& p = T.translation();
  file->Row("%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", t_s, p.x(), p.y(), p.z(), q.x(), q.y(),
            q.z(), q.w());
}

void SensorExport::Impl::Write(const RawSweep& sweep) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.pcd", sweep.index);
  WriteSweepPcd(dir / "sweeps" / name, sweep, T_base_body);
  sweeps_csv.Row("%d,sweeps/%s,%.9f,%.9f,%zu,%.9f,%.9f\n", sweep.index, name, sweep.t_start_s,
                 sweep.t_end_s, sweep.points.size(), sweep.slam_t0_s, sweep.slam_t1_s);
  const bool cached = open_start && open_start->first == sweep.t_start_s;
  WritePose(&poses_start, sweep.t_start_s,
            cached ? open_start->second : WorldFromBase(sweep.t_start_s));
  WritePose(&poses_end, sweep.t_end_s, WorldFromBase(sweep.t_end_s));
  ++written;
}

void SensorExport::Impl::FlushRows() {
  for (RowFile* f : {&imu, &servo, &poses_start, &poses_end, &sweeps_csv}) f->Flush();
}

SensorExport::SensorExport(const std::string& dir, const scenario::Scenario& scenario,
                           const sensors::LidarMount& mount, const sim::Simulation& sim) {
  fs::create_directories(fs::path(dir) / "sweeps");
  impl_ = std::make_unique<Impl>(fs::path(dir), scenario, mount);
  io::WriteFileAtomically((fs::path(dir) / "extrinsics.json").string(),
                          ExtrinsicsJson(scenario, mount).dump(2) + "\n");
  io::WriteFileAtomically((fs::path(dir) / "README.md").string(), kExportReadme);
  ObserveTruth(sim);
}

SensorExport::~SensorExport() = default;

void SensorExport::ObserveTruth(const sim::Simulation& sim) {
  const sim::BodyPose pose = sim.body_pose();
  impl_->history.Add({sim.time_s(), pose.p_world_m, pose.q_world_body, sim.servo_angle_rad()});
}

void SensorExport::Add(const sensors::SensorStreams& streams) {
  Impl& x = *impl_;
  for (const sensors::ImuSample& s : streams.imu) {
    x.imu.Row("%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9f,%.9f,%.9f,%.9f\n", s.t_s, s.gyro_radps.x(),
              s.gyro_radps.y(), s.gyro_radps.z(), s.accel_mps2.x(), s.accel_mps2.y(),
              s.accel_mps2.z(), s.q_world_body.w(), s.q_world_body.x(), s.q_world_body.y(),
              s.q_world_body.z());
    x.splitter.AddImu(s);
  }
  for (const sensors::ServoSample& s : streams.servo) {
    x.servo.Row("%.9f,%.9f,%u,%.9f\n", s.t_s, s.t_s - x.latency_s,
                static_cast<unsigned>(s.position_tick), sensors::Ax18a::TickToRad(s.position_tick));
    x.splitter.AddServo(s);
  }
  for (const sensors::LidarScan& s : streams.scans) x.splitter.AddScan(s);
  const std::vector<RawSweep> done = x.splitter.TakeSweeps();
  for (const RawSweep& sweep : done) x.Write(sweep);
  x.CacheOpenStart();
  if (!done.empty()) x.FlushRows();
}

void SensorExport::Finish() {
  Impl& x = *impl_;
  x.splitter.Finish();
  for (const RawSweep& sweep : x.splitter.TakeSweeps()) x.Write(sweep);
  for (RowFile* f : {&x.imu, &x.servo, &x.poses_start, &x.poses_end, &x.sweeps_csv}) f->Close();
}

int SensorExport::sweeps_written() const { return impl_->written; }

}  // namespace nodlab::cli
