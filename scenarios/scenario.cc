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

  c.Number("output.ground_truth_rate_hz", &s->output.ground_truth_rate_hz, 1.0, 10000.0,
           "rate of ground_truth.tum [Hz]; must divide the physics rate");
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  Scenario s = DefaultScenario();
  s.file = path;
  ConfigSchema schema = Bind(&s);
  schema.Read(root, path, fs::absolute(path).parent_path().string());
  for (const std::string& assignment : overrides) {
    schema.Override(assignment, fs::current_path().string());
  }
  s.origins = schema.origins();
  Validate(s);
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

std::string OriginOf(const Scenario& scenario, const std::string& key) {
  const auto it = scenario.origins.find(key);
  return it != scenario.origins.end() ? it->second : scenario.file;
}

}  // namespace nodlab::scenario
