#include "scenarios/scenario.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace nodlab::scenario {
namespace {

namespace fs = std::filesystem;

void BindLidar(ConfigSchema* c, sensors::LidarConfig* l) {
  c->Flag("lidar.noise", &l->noise, "Gaussian range noise");
  c->Number("lidar.sigma_near_m", &l->sigma_near_m, 0.0, 1.0,
            "range noise sigma up to lidar.near_limit_m [m] (datasheet +-30 mm as 3 sigma)");
  c->Number("lidar.sigma_far_m", &l->sigma_far_m, 0.0, 1.0,
            "range noise sigma beyond lidar.near_limit_m [m] (datasheet +-50 mm as 3 sigma)");
  c->Number("lidar.near_limit_m", &l->near_limit_m, 0.0, 60.0,
            "range where the far noise sigma takes over [m]");
  c->Flag("lidar.quantise", &l->quantise, "report whole millimetres, as on the wire");
  c->Number("lidar.max_range_m", &l->max_range_m, 0.1, 60.0, "no return beyond this range [m]");
  c->Flag("lidar.grazing_dropout", &l->grazing_dropout,
          "no return beyond lidar.max_incidence_rad from the surface normal");
  c->Number("lidar.max_incidence_rad", &l->max_incidence_rad, 0.0, M_PI / 2,
            "largest angle between beam and surface normal that still returns [rad]");
  c->Flag("lidar.translucency", &l->translucency,
          "a geom's rgba alpha is the fraction of beams it stops (prop discs, glass)");
  c->Flag("lidar.mixed_pixels", &l->mixed_pixels,
          "a beam straddling a depth edge reports a range between the surfaces");
  c->Flag("lidar.multi_echo", &l->multi_echo,
          "report up to 3 echoes per step (UTM-30LX-EW); replaces mixed pixels");
  c->Number("lidar.beam_width_rad", &l->beam_width_rad, 0.0, 0.05,
            "full width of the beam's footprint in the scan plane [rad] (assumed one step)");
  c->Number("lidar.edge_gap_m", &l->edge_gap_m, 0.001, 10.0,
            "range jump between neighbouring steps that counts as a depth edge [m]");
}

void BindImu(ConfigSchema* c, sensors::ImuConfig* i, sensors::VibrationConfig* v) {
  c->Number("imu.rate_hz", &i->rate_hz, 10.0, 500.0, "IMU output rate [Hz] (the paper: 150)");
  c->Number("imu.gyro_noise_density", &i->gyro_noise_density_radps_per_rthz, 0.0, 1.0,
            "gyro white noise [rad/s/sqrt(Hz)] (MPU-6000 datasheet)");
  c->Number("imu.accel_noise_density", &i->accel_noise_density_mps2_per_rthz, 0.0, 1.0,
            "accelerometer white noise [m/s^2/sqrt(Hz)] (MPU-6000 datasheet)");
  c->Number("imu.gyro_bias_random_walk", &i->gyro_bias_random_walk_radps_per_rts, 0.0, 1.0,
            "gyro bias random walk [rad/s/sqrt(s)]");
  c->Number("imu.accel_bias_random_walk", &i->accel_bias_random_walk_mps2_per_rts, 0.0, 1.0,
            "accelerometer bias random walk [m/s^2/sqrt(s)]");
  c->Number("imu.gyro_turn_on_bias_radps", &i->gyro_turn_on_bias_radps, 0.0, 1.0,
            "per-axis sigma of the gyro bias left after boot calibration [rad/s]");
  c->Number("imu.accel_turn_on_bias_mps2", &i->accel_turn_on_bias_mps2, 0.0, 5.0,
            "per-axis sigma of the accelerometer bias left after calibration [m/s^2]");
  c->Number("imu.tilt_error_rad", &i->tilt_error_rad, 0.0, 0.5,
            "sigma of the attitude estimate's roll and pitch error [rad]");
  c->Number("imu.tilt_correlation_time_s", &i->tilt_correlation_time_s, 0.01, 1000.0,
            "correlation time of the roll and pitch error [s]");
  c->Number("imu.yaw_random_walk", &i->yaw_random_walk_rad_per_rts, 0.0, 1.0,
            "heading error random walk of the attitude estimate [rad/sqrt(s)]");
  c->Number("imu.gyro_scale_error", &i->gyro_scale_error, 0.0, 0.2,
            "per-axis sigma of the gyro's scale-factor error, drawn once; the attitude's heading "
            "keeps it for every turn (MPU-6000: +-3 %) [fraction]");
  c->Flag("imu.white_noise", &i->white_noise, "gyro and accelerometer white noise");
  c->Flag("imu.bias", &i->bias, "turn-on bias and bias random walk");
  c->Flag("imu.attitude_error", &i->attitude_error, "error of the attitude estimate");
  c->Flag("imu.vibration", &v->enabled, "servo-reversal vibration on the accelerometer");
  c->Number("imu.vibration_frequency_hz", &v->frequency_hz, 1.0, 70.0,
            "structural mode the reversals excite [Hz] (below the 75 Hz IMU Nyquist)");
  c->Number("imu.vibration_damping", &v->damping_ratio, 0.0, 0.99, "damping ratio of that mode");
  c->Number("imu.vibration_gain_mps2_per_radps", &v->gain_mps2_per_radps, 0.0, 10.0,
            "burst peak per rad/s of servo rate change at a reversal [m/s^2 per rad/s]");
}

void BindSlam(ConfigSchema* c, Scenario* s) {
  slam::SlamConfig& k = s->slam;
  c->Flag("slam.enabled", &s->slam_enabled, "run LOAM on the sensors and write estimate.tum");
  c->Flag("slam.imu", &k.use_imu, "use the IMU compensator at all (false: LOAM alone)");
  c->Flag("slam.imu_orientation", &k.imu.orientation,
          "compensator part (i): IMU attitude de-skews rotation within each sweep");
  c->Flag("slam.imu_acceleration", &k.imu.acceleration,
          "compensator part (ii): integrated acceleration removes translational distortion");
  c->Flag("slam.heading_scale", &k.heading_scale.enabled,
          "learn the gyro's scale-factor error in the IMU's heading where the map sees the turn, "
          "and take it out");
  c->Number("slam.heading_scale_sigma", &k.heading_scale.initial_sigma, 1e-6, 1.0,
            "sigma of that scale error before any turn [fraction]");
  c->Flag("slam.accel_bias", &k.accel_bias.enabled,
          "learn the accelerometer's bias where the map sees the motion; remove it from the "
          "motion prior");
  c->Choice("slam.accel_filter", &s->slam_accel_filter, {"none", "highpass", "notch"},
            "compensator part (iii): accelerometer filter against the reversal vibration");
  c->Number("slam.highpass_cutoff_hz", &k.imu.filter.highpass_cutoff_hz, 0.05, 70.0,
            "cut-off of the 2nd-order Butterworth high-pass [Hz]");
  c->Number("slam.notch_hz", &s->slam_notch_hz, 0.0, 70.0,
            "notch frequency [Hz]; 0 puts it at servo.sweep_rate_hz, where the reversals repeat");
  c->Number("slam.notch_q", &k.imu.filter.notch_q, 0.1, 100.0, "quality factor of the notch");
  c->Number("slam.imu_time_offset_s", &k.imu.time_offset_s, -1.0, 1.0,
            "added to IMU timestamps to put them on the LiDAR's clock [s]");
  c->Number("slam.encoder_latency_s", &k.sweeps.encoder_latency_s, 0.0, 0.1,
            "encoder latch-to-receipt latency the SLAM assumes [s]");
  c->Number("slam.start_sigma_m", &k.mapping.start_sigma_m, 1e-4, 10.0,
            "how far a sweep's start may move from the previous sweep's end [m]");
  c->Number("slam.start_sigma_rad", &k.mapping.start_sigma_rad, 1e-5, 1.0,
            "how far a sweep's start may tilt from the previous sweep's end [rad]");
  c->Number("slam.start_heading_sigma_rad", &k.mapping.start_heading_sigma_rad, 0.0, 1.0,
            "how far a sweep's start heading may turn from the previous sweep's end [rad], "
            "where the IMU's heading is used (0: as slam.start_sigma_rad)");
  c->Number("slam.gravity_sigma_rad", &k.mapping.gravity_sigma_rad, 0.0, 1.0,
            "how far a sweep's start may tilt from the autopilot's gravity [rad] (0: not held)");
  c->Number("slam.line_split_spread_m", &k.mapping.line_split_spread_m, 0.0, 1.0,
            "map edge neighbours spread wider than this across their line [m] are two parallel "
            "edges: the line is taken through those on the feature's side (0: off)");
  c->Number("slam.plane_line_ratio", &k.mapping.plane_line_ratio, 0.0, 1.0,
            "a map plane whose neighbours lie on one line (middle eigenvalue under this "
            "fraction of the largest) is fitted to more neighbours (0: off)");
  c->Number("slam.plane_line_reach_m", &k.mapping.plane_line_reach_m, 0.0, 10.0,
            "when those still lie on one line, their plane serves only features this close to "
            "the line [m]");
  c->Number("slam.plane_line_min_view_cos", &k.mapping.plane_line_min_view_cos, 0.0, 0.99,
            "such a plane is refused when its normal is within this cosine of perpendicular to "
            "every view that saw its points: fitted edge-on (0: off)");
  c->Integer("slam.plane_wide_neighbours", &s->slam_plane_wide_neighbours, 5, 64,
             "how many neighbours that wider look-up takes");
  c->Flag("slam.occlusion_edge_shift", &k.features.occlusion_edge_shift,
          "an edge point before an occlusion boundary stands half a sample spacing beyond its "
          "sample, where the surface's edge is expected (false: the sampled point, as LOAM)");
  c->Flag("slam.plane_faces", &k.mapping.plane_faces,
          "a planar feature's map neighbours seen from the other face of their plane (the "
          "ceiling under a floor, a partition's far side) are another surface, left out");
  c->Number("slam.face_min_cos", &k.mapping.face_min_cos, 0.0, 0.99,
            "a view within this cosine of running along a plane is of neither face");
  c->Number("slam.guess_gate_sigma", &k.mapping.guess_gate_sigma, 1.0, 1e9,
            "an odometry guess this many motion-prior sigmas off is not a mapping start");
  c->Number("slam.motion_sigma_imu_m", &k.motion_sigma_imu_m, 1e-4, 10.0,
            "sigma of the IMU's predicted displacement over a sweep [m]");
  c->Number("slam.motion_sigma_imu_rad", &k.motion_sigma_imu_rad, 1e-5, 1.0,
            "sigma of the IMU's predicted rotation over a sweep [rad]: its tilt, and its "
            "heading where that is not held apart");
  c->Number("slam.motion_sigma_imu_heading_rad", &k.motion_sigma_imu_heading_rad, 0.0, 1.0,
            "sigma of that rotation's heading [rad] (0 with slam.motion_sigma_imu_heading_per_turn "
            "0: as slam.motion_sigma_imu_rad, and the start's heading is not held apart either)");
  c->Number("slam.motion_sigma_imu_heading_per_turn", &k.motion_sigma_imu_heading_per_turn, 0.0,
            1.0, "the heading's sigma grows by this share of the sweep's turn");
  c->Number("slam.unseen_velocity_sigma_mps", &k.unseen_velocity.sigma_mps, 0.0, 10.0,
            "along a direction the map does not see, the IMU's velocity change over a sweep is "
            "kept by w = dv^2 / (dv^2 + sigma^2): its error's size [m/s] (0: kept whole)");
  c->Number("slam.unseen_information", &k.unseen_velocity.max_information, 0.0, 1e6,
            "a direction is unseen below this many matches' worth of constraint");
  c->Number("slam.odometry_gate_sigma", &k.odometry_gate_sigma, 0.0, 1e9,
            "an odometry answer this many motion-prior sigmas off is replaced by the prior "
            "(0: never)");
  c->Integer("slam.scans_per_odometry", &s->slam_scans_per_odometry, 1, 1000,
             "odometry runs every this many scans, and at each sweep's end");
  c->Flag("slam.threaded_mapping", &k.threaded_mapping,
          "map on a worker thread beside the odometry, as in flight (results then vary by timing)");
  c->Integer("slam.mapping_latency_scans", &s->slam_mapping_latency_scans, 0, 1000,
             "lockstep: the map's answer reaches the odometry this many scans into the next "
             "sweep, as the threaded mode's does, but repeatably (0: at once)");
}

void BindSensors(ConfigSchema* c, sensors::SensorConfig* s) {
  BindLidar(c, &s->lidar);
  c->Flag("lidar.sees_airframe", &s->lidar_sees_airframe,
          "the LiDAR sees the vehicle's own arms, legs and props (self-returns)");
  sensors::EncoderConfig& e = s->encoder;
  c->Number("encoder.poll_rate_hz", &e.poll_rate_hz, 1.0, 1000.0,
            "servo Present Position reads per second [Hz]");
  c->Number("encoder.latency_s", &e.latency_s, 0.0, 0.1,
            "from the position latch to the host's receipt [s]");
  c->Number("encoder.jitter_ticks", &e.jitter_ticks, 0.0, 10.0,
            "potentiometer jitter before quantisation [ticks, 1 sigma]");
  BindImu(c, &s->imu, &s->vibration);
}

ConfigSchema Bind(Scenario* s) {
  ConfigSchema c;
  sim::MissionConfig& m = s->flight.mission;
  sim::SimConfig& sim = s->flight.sim;
  sim::ControllerConfig& k = s->flight.controller;
  sim::NodConfig& nod = s->flight.nod;
  c.File("world", &s->world, "MJCF world of static geometry, relative to the scenario file");
  c.File("vehicle", &s->vehicle, "MJCF vehicle model, relative to the scenario file");
  c.Choice("environment", &s->environment, {"indoor", "outdoor"},
           "drift target class: indoor 1%, outdoor 2.5%");
  c.Integer("seed", &s->seed, 0, UINT64_MAX, "seed of every random stream of the run");

  c.Point2("mission.takeoff_xy_m", &m.takeoff_xy_m, -1e4, 1e4,
           "take-off and landing spot [m]; the floor is the first surface below takeoff_height_m");
  c.Number("mission.takeoff_yaw_rad", &m.takeoff_yaw_rad, -M_PI, M_PI, "heading at take-off [rad]");
  c.Number("mission.takeoff_height_m", &m.takeoff_height_m, 0.3, 50.0,
           "cruise height of the body origin above the take-off floor [m]");
  c.Number("mission.speed_mps", &m.speed_mps, 0.05, 5.0, "cruise speed along each leg [m/s]");
  c.Number("mission.turn_rate_radps", &m.turn_rate_radps, 0.05, 3.0,
           "heading rate of the in-place turn onto each leg [rad/s]");
  c.Number("mission.accel_mps2", &m.accel_mps2, 0.1, 5.0, "acceleration at leg ends [m/s^2]");
  c.Number("mission.turn_accel_radps2", &m.turn_accel_radps2, 0.1, 20.0,
           "angular acceleration at turn ends [rad/s^2]");
  c.Number("mission.climb_speed_mps", &m.climb_speed_mps, 0.05, 3.0, "climb speed [m/s]");
  c.Number("mission.land_speed_mps", &m.land_speed_mps, 0.05, 1.0, "descent speed [m/s]");
  c.Number("mission.settle_s", &m.settle_s, 0.0, 10.0, "hover before and after each turn [s]");
  c.Points3("mission.waypoints_m", &m.waypoints_m, -1e4, 1e4,
            "waypoints [m], world frame, flown in order, then back to take-off and land");

  c.Number("sim.timestep_s", &sim.timestep_s, 1e-4, 5e-3, "physics and control timestep [s]");
  c.Number("sim.landing_radius_m", &sim.landing_radius_m, 0.05, 5.0,
           "floor contacts within this radius of the take-off point are a landing [m]");
  c.Number("sim.time_margin_s", &sim.time_margin_s, 1.0, 3600.0,
           "time allowed past the planned mission end before the run fails [s]");
  c.Number("sim.after_landing_s", &sim.after_landing_s, 0.0, 10.0,
           "time on the spot after touchdown before the run ends [s]");

  c.Number("controller.position_bandwidth_radps", &k.position_bandwidth_radps, 0.2, 10.0,
           "natural frequency of the position loop [rad/s]");
  c.Number("controller.position_damping", &k.position_damping, 0.3, 3.0,
           "damping ratio of the position loop");
  c.Number("controller.position_integral_gain", &k.position_integral_gain, 0.0, 10.0,
           "integral gain on position error [1/s^3]");
  c.Number("controller.attitude_bandwidth_radps", &k.attitude_bandwidth_radps, 1.0, 40.0,
           "natural frequency of the attitude loop [rad/s]");
  c.Number("controller.attitude_damping", &k.attitude_damping, 0.3, 3.0,
           "damping ratio of the attitude loop");
  c.Number("controller.max_tilt_rad", &k.max_tilt_rad, 0.05, 1.2, "tilt limit [rad]");

  c.Flag("servo.nod", &nod.enabled, "nod the LiDAR; false holds it level");
  c.Number("servo.min_angle_rad", &nod.min_rad, -2.6, 2.6, "lower nod limit [rad]");
  c.Number("servo.max_angle_rad", &nod.max_rad, -2.6, 2.6, "upper nod limit [rad]");
  c.Number("servo.sweep_rate_hz", &nod.sweep_rate_hz, 0.05, 5.0,
           "sweeps (limit to limit) per second [Hz]");

  c.Choice("servo.axis", &s->servo_axis, {"nod", "turn"},
           "servo axis: nod (pitch, the paper's rig) or turn (about the beam's forward axis, "
           "LOAM's rig)");
  BindSensors(&c, &s->sensors);
  BindSlam(&c, s);

  c.Number("output.ground_truth_rate_hz", &s->output.ground_truth_rate_hz, 1.0, 10000.0,
           "rate of ground_truth.tum [Hz]; must divide the physics rate");
  c.Number("output.octomap_resolution_m", &s->output.octomap_resolution_m, 0.0, 10.0,
           "voxel edge of the OctoMap map.bt [m]; 0 writes none");
  c.Number("output.octomap_max_range_m", &s->output.octomap_max_range_m, 1.0, 60.0,
           "rays are cut at this range when the OctoMap is built [m]");
  c.Flag("output.export", &s->output.export_sensors,
         "also write export/: the SLAM's sweeps as raw PCDs, its IMU and encoder streams and the "
         "true LiDAR poses, for other SLAM systems (needs slam.enabled)");
  c.Flag("output.record", &s->output.record_sensors,
         "also write sensors.nlog: every sample the SLAM gets, in order, for `nodlab replay` "
         "(needs slam.enabled)");
  c.Number("gate.max_drift_pct", &s->gate.max_drift_pct, 0.0, 100.0,
           "CI budget: a loop-closure drift above this fails the run, exit 4 [%]; 0 = none");
  c.Number("gate.max_ate_m", &s->gate.max_ate_m, 0.0, 1000.0,
           "CI budget: an ATE RMSE above this fails the run, exit 4 [m]; 0 = none");
  c.Number(
      "gate.max_map_error_p95_m", &s->gate.max_map_error_p95_m, 0.0, 100.0,
      "CI budget: a map error (95th percentile) above this fails the run, exit 4 [m]; 0 = none");
  return c;
}

void Require(bool ok, const Scenario& s, const std::string& key, const std::string& what) {
  if (!ok) throw ConfigError(OriginOf(s, key) + ": " + key + ": " + what);
}

// Checks that span several keys.
void Validate(const Scenario& s) {
  const sim::NodConfig& nod = s.flight.nod;
  Require(nod.min_rad < nod.max_rad, s, "servo.max_angle_rad", "must exceed servo.min_angle_rad");
  const double per_sample = 1.0 / (s.output.ground_truth_rate_hz * s.flight.sim.timestep_s);
  Require(per_sample >= 1.0 - 1e-9 && std::abs(per_sample - std::round(per_sample)) < 1e-6, s,
          "output.ground_truth_rate_hz", "must divide the physics rate 1/sim.timestep_s");
  const double nod_speed = (nod.max_rad - nod.min_rad) * nod.sweep_rate_hz;
  Require(!nod.enabled || nod_speed < s.flight.servo.no_load_speed_radps, s, "servo.sweep_rate_hz",
          "asks for a nod faster than the AX-18A's 97 rpm no-load speed");
  Require(s.slam_mapping_latency_scans == 0 || !s.slam.threaded_mapping, s,
          "slam.mapping_latency_scans",
          "delays the lockstep mapping's answer: not with slam.threaded_mapping");
}

// The defaults, then the document's keys (relative paths from base_dir), then the overrides.
Scenario FromYaml(const YAML::Node& root, const std::string& file, const std::string& base_dir,
                  const std::vector<std::string>& overrides) {
  Scenario s = DefaultScenario();
  s.file = file;
  ConfigSchema schema = Bind(&s);
  schema.Read(root, file, base_dir);
  for (const std::string& assignment : overrides) {
    schema.Override(assignment, fs::current_path().string());
  }
  s.origins = schema.origins();
  Validate(s);
  return s;
}

}  // namespace

std::string DataDir() {
  if (const char* dir = std::getenv("NODLAB_DATA_DIR")) return dir;
  return NODLAB_SOURCE_DIR;
}

std::string DefaultScenarioPath() { return DataDir() + "/scenarios/indoor_loop.yaml"; }

Scenario DefaultScenario() {
  Scenario s;
  s.world = DataDir() + "/sim/worlds/building_floor.xml";
  s.vehicle = DataDir() + "/sim/uav_hframe/hframe.xml";
  return s;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (!fs::is_regular_file(path)) throw ConfigError(path + ": no such scenario file");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  // An empty file is a mistake, not the defaults; a second document would be ignored.
  if (documents.empty() || documents.front().IsNull()) {
    throw ConfigError(path + ": empty scenario (no keys; the defaults are `nodlab keys`)");
  }
  if (documents.size() > 1) {
    throw ConfigError(path + ":" + std::to_string(documents[1].Mark().line + 1) +
                      ": a second YAML document; a scenario is one");
  }
  return FromYaml(documents.front(), path, fs::absolute(path).parent_path().string(), overrides);
}

Scenario LoadRecordedScenario(const std::string& yaml, const std::string& label,
                              const std::vector<std::string>& overrides, bool* world_here) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(label + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(label + ": expected a mapping of scenario keys");
  // Recorded paths are absolute. One not on this machine is dropped before the schema, which
  // wants the file, and put back as a path after.
  std::string recorded_world, recorded_vehicle;
  *world_here = true;
  for (auto [key, recorded] :
       {std::pair{"world", &recorded_world}, {"vehicle", &recorded_vehicle}}) {
    if (!root[key] || !root[key].IsScalar()) continue;
    *recorded = root[key].Scalar();
    if (fs::is_regular_file(*recorded)) continue;
    root.remove(key);
    *world_here = false;
  }
  Scenario s = FromYaml(root, label, fs::current_path().string(), overrides);
  if (!*world_here) {
    if (!recorded_world.empty()) s.world = recorded_world;
    if (!recorded_vehicle.empty()) s.vehicle = recorded_vehicle;
  }
  return s;
}

std::string ScenarioToYaml(const Scenario& scenario) {
  Scenario copy = scenario;
  return Bind(&copy).ToYaml();
}

std::string ScenarioKeyReference() {
  Scenario s = DefaultScenario();
  s.world = "sim/worlds/building_floor.xml";
  s.vehicle = "sim/uav_hframe/hframe.xml";
  return Bind(&s).Reference();
}

slam::SlamConfig ResolvedSlamConfig(const Scenario& scenario) {
  slam::SlamConfig c = scenario.slam;
  c.scans_per_odometry = static_cast<int>(scenario.slam_scans_per_odometry);
  c.mapping_latency_scans = static_cast<int>(scenario.slam_mapping_latency_scans);
  c.mapping.plane_wide_neighbours = static_cast<int>(scenario.slam_plane_wide_neighbours);
  c.imu.filter.sample_rate_hz = scenario.sensors.imu.rate_hz;
  c.imu.filter.notch_frequency_hz =
      scenario.slam_notch_hz > 0.0 ? scenario.slam_notch_hz : scenario.flight.nod.sweep_rate_hz;
  const std::string& f = scenario.slam_accel_filter;
  c.imu.filter.kind = f == "none"    ? slam::AccelFilterKind::kNone
                      : f == "notch" ? slam::AccelFilterKind::kNotch
                                     : slam::AccelFilterKind::kHighPass;
  return c;
}

sim::WorldModel LoadWorld(const Scenario& scenario) {
  return sim::WorldModel::Load(
      scenario.world, scenario.vehicle,
      scenario.servo_axis == "turn" ? sim::ServoAxis::kTurn : sim::ServoAxis::kNod);
}

std::string OriginOf(const Scenario& scenario, const std::string& key) {
  const auto it = scenario.origins.find(key);
  return it != scenario.origins.end() ? it->second : scenario.file;
}

}  // namespace nodlab::scenario
