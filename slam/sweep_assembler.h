// The LiDAR and encoder streams turned into sweeps of scan lines, the first stage of the
// pipeline and the one definition of a sweep that the SLAM and the raw-data export share: sweep
// boundaries are the servo's reversals (SweepDetector on the encoder stream, at latch time); a
// scan is taken once the encoder has run `reversal_certainty_s` past its end, so a reversal
// before it is known for certain, and once the caller's other streams (the IMU) cover it; it
// joins the sweep open at its middle step; its points are placed on the airframe with the
// encoder's angle at each step's instant (AssembleScanLine).
#pragma once

#include <deque>
#include <functional>
#include <optional>

#include "sensors/sensor_types.h"
#include "slam/scan_line.h"
#include "slam/servo_track.h"
#include "slam/sweep_detector.h"

namespace nodlab::slam {

struct SweepAssemblerConfig {
  AssemblyConfig assembly;
  // The encoder's latch-to-receipt latency, as configured on the UAV [s].
  double encoder_latency_s = 0.002;
  // How far the servo must come back from an extreme to count as a reversal [rad] (3 ticks).
  double reversal_hysteresis_rad = 3.0 * sensors::Ax18a::kRadPerTick;
  // A scan is taken only once the encoder has run this far past its end [s].
  double reversal_certainty_s = 0.05;
};

// What the stream gives next, in time order: the end of the open sweep, or a scan taken into it.
struct SweepItem {
  enum class Kind { kSweepEnd, kScan };
  Kind kind = Kind::kScan;
  // The open sweep's start; for kSweepEnd also its end [s].
  double t0_s = 0.0;
  double t1_s = 0.0;
  // kScan: the scan, and its points on the airframe (nullopt where the encoder does not cover it).
  sensors::LidarScan scan;
  std::optional<ScanLine> line;
};

class SweepAssembler {
 public:
  SweepAssembler(const SweepAssemblerConfig& config, const sensors::LidarMount& mount);

  void AddServo(const sensors::ServoSample& sample);
  void AddScan(const sensors::LidarScan& scan);

  // The next item once it is certain, given whether the caller's other streams cover a time.
  std::optional<SweepItem> Next(const std::function<bool(double t_s)>& covered);
  // Whether Next() would give an item now: a check, without the assembly work, so that a caller
  // timing that work does not read its clock for every sample that brings nothing.
  bool HasNext(const std::function<bool(double t_s)>& covered) const;
  // The open sweep's end at the end of the data (its last point), if it has any length. Call it
  // once Next() has nothing more.
  std::optional<SweepItem> Finish();

  const ServoTrack& servo() const { return servo_; }

 private:
  bool Ready(const sensors::LidarScan& scan, const std::function<bool(double)>& covered) const;
  void EndSweep(double t1_s);

  SweepAssemblerConfig config_;
  sensors::LidarMount mount_;
  BeamDirections beams_;
  ServoTrack servo_;
  SweepDetector detector_;
  std::deque<sensors::LidarScan> pending_;
  std::deque<double> reversals_;
  std::deque<SweepItem> ready_;
  bool sweep_open_ = false;
  double sweep_t0_s_ = 0.0;
  double last_line_end_s_ = 0.0;
};

}  // namespace nodlab::slam
