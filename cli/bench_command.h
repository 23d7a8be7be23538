// `nodlab bench ...`: figures of merit, as a table or one JSON object.
#pragma once

#include <string>

namespace nodlab::cli {

// Physics + controller real-time factor over the whole default mission, on the calling thread.
int BenchSim(const std::string& scenario_path, bool json);

// The LiDAR's rays per CPU second over the first duration_s of the mission, pose interpolation
// included, and what the moving airframe costs per physics step.
int BenchRays(const std::string& scenario_path, double duration_s, bool json);

// The SLAM core alone over the mission's recorded sensor stream, or a sensor log's (log_path,
// with the settings it was recorded with; not with scenario_path): CPU per second of sensor data
// by stage, real-time factor and peak memory, of the fastest of `repeats` passes (and their
// median), and whether every pass gave the same poses.
int BenchSlam(const std::string& scenario_path, const std::string& log_path, bool json,
              int repeats);

}  // namespace nodlab::cli
