// A scenario: everything a run needs, read from a YAML file with strict checking. Every key, its
// default and its range are listed by `nodlab keys`; the fully resolved scenario is written with
// each run as scenario.yaml, so any run can be repeated from its own output.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/config_schema.h"
#include "sensors/sensor_rig.h"
#include "sim/simulation.h"
#include "slam/loam.h"

namespace nodlab::scenario {

struct OutputConfig {
  // Rate of ground_truth.tum [Hz]; must divide the physics rate.
  double ground_truth_rate_hz = 200.0;
  // OctoMap map.bt: voxel edge [m] (0 writes none) and the range rays are cut at [m].
  double octomap_resolution_m = 0.1;
  double octomap_max_range_m = 20.0;
  // Also write export/: the SLAM's sweeps raw, its IMU and encoder streams, true LiDAR poses.
  bool export_sensors = false;
  // Also write sensors.nlog: the sensor log `nodlab replay` runs the SLAM on again.
  bool record_sensors = false;
};

// Regression budgets: a run that misses any of them fails (`nodlab run` exits 4 once every file
// is written), so CI can gate on a scenario. 0 sets no budget.
struct GateConfig {
  double max_drift_pct = 0.0;        // loop-closure drift [%]
  double max_ate_m = 0.0;            // ATE RMSE without alignment [m]
  double max_map_error_p95_m = 0.0;  // 95th percentile of the map points' distance to the world
  bool any() const { return max_drift_pct > 0.0 || max_ate_m > 0.0 || max_map_error_p95_m > 0.0; }
};

struct Scenario {
  // MJCF file of static geometry the vehicle flies through.
  std::string world;
  // MJCF file of the vehicle (the H-frame UAV unless changed).
  std::string vehicle;
  // Selects the drift target: 1% indoors, 2.5% outdoors (LOAM's published figures).
  std::string environment = "indoor";
  // Every random stream of the run derives from it.
  uint64_t seed = 1;
  sim::FlightSetup flight;
  // "nod" or "turn": the servo's axis on the airframe.
  std::string servo_axis = "nod";
  sensors::SensorConfig sensors;
  // Run the SLAM core on the sensors' data and write estimate.tum.
  bool slam_enabled = true;
  // "none", "highpass" or "notch": the compensator's accelerometer filter (its sample rate is
  // the IMU's).
  std::string slam_accel_filter = "notch";
  // The notch's frequency [Hz]; 0 puts it at the servo's sweep rate, where the reversals repeat.
  double slam_notch_hz = 0.0;
  uint64_t slam_scans_per_odometry = 10;
  uint64_t slam_mapping_latency_scans = 0;
  // The mapping's second look-up for one-line map planes (MappingConfig::plane_wide_neighbours).
  uint64_t slam_plane_wide_neighbours = 15;
  slam::SlamConfig slam;
  OutputConfig output;
  GateConfig gate;

  // Where each key's value came from ("file:line", "--set"), for later error messages.
  Origins origins;
  std::string file;  // the scenario file read, empty for the built-in defaults
};

// Folder holding scenarios/, sim/worlds/ and sim/uav_hframe/: $NODLAB_DATA_DIR, else the source
// tree this binary was built from.
std::string DataDir();
std::string DefaultScenarioPath();

// A scenario with every key at its default.
Scenario DefaultScenario();

// Reads the file, applies the overrides ("key=value") in order and checks the result. Throws
// ConfigError with a one-line message naming the file, line and key.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides);

// The scenario as a YAML document that LoadScenario reads back to the same values.
std::string ScenarioToYaml(const Scenario& scenario);

// A scenario recorded in a sensor log (ScenarioToYaml's text; label names it in errors), with the
// overrides applied. A recorded world or vehicle file not on this machine stays as a path only
// and *world_here is false: the SLAM needs neither, the map scores and the report need both.
// Throws ConfigError.
Scenario LoadRecordedScenario(const std::string& yaml, const std::string& label,
                              const std::vector<std::string>& overrides, bool* world_here);

// One entry per key: type, range, default and meaning.
std::string ScenarioKeyReference();

// The SLAM configuration with the choices that other keys imply filled in.
slam::SlamConfig ResolvedSlamConfig(const Scenario& scenario);

// The scenario's world with its vehicle, the servo on the scenario's axis: the one model a run
// flies, scores its maps against and renders. Throws sim::SimError naming the file.
sim::WorldModel LoadWorld(const Scenario& scenario);

// The origin of a key's value, or the scenario file when it kept its default.
std::string OriginOf(const Scenario& scenario, const std::string& key);

}  // namespace nodlab::scenario
