// The Hokuyo UTM-30LX(-EW) as a measuring device: each of the 1081 steps of a scan is cast from
// the pose the LiDAR has at that step's own instant (the caller supplies one BeamOrigin per step),
// then turned into what the sensor reports: a noisy, 1 mm-quantised range, an intensity, and
// nothing where the real sensor gets no return. Every effect can be switched off.
//
// Range noise follows the datasheet accuracy (+/-30 mm for 0.1-10 m, +/-50 mm for 10-30 m), read
// as 3-sigma bounds: sigma 10 mm, which matches the ~10 mm repeatability also quoted, and
// 16.7 mm; the datasheet gives nothing past 30 m, so the far sigma is kept to 60 m.
//
// Depth edges: the beam has a footprint, so where it straddles a depth edge the real sensor
// reports a "mixed pixel" between the two surfaces, and the -EW in multi-echo mode reports each
// surface as its own echo. Steps next to a depth jump are re-cast with two more rays across the
// footprint; the spread of the three decides the mixed range or the echoes.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "sensors/sensed_world.h"
#include "sensors/sensor_types.h"

namespace nodlab::sensors {

struct LidarConfig {
  // Gaussian range noise.
  bool noise = true;
  double sigma_near_m = 0.010;  // up to near_limit_m
  double sigma_far_m = 0.0167;  // beyond
  double near_limit_m = 10.0;
  // Ranges reported in whole millimetres, as on the wire.
  bool quantise = true;
  // No return beyond this range [m] (DMAX 60000 mm).
  double max_range_m = 60.0;
  // No return when the beam meets the surface at more than this angle from its normal [rad]
  // (about 85 degrees; the spot smears along the surface until too little light comes back).
  bool grazing_dropout = true;
  double max_incidence_rad = 1.4835;
  // A geom's alpha is the fraction of beams it stops; the rest pass through.
  bool translucency = true;
  // Mixed pixels at depth edges (single-echo output).
  bool mixed_pixels = true;
  // Report up to 3 echoes per step (-EW multi-echo mode); replaces mixed pixels.
  bool multi_echo = false;
  // Full width of the beam's footprint in the scan plane [rad]; Hokuyo publishes no divergence,
  // so one step (0.25 degrees) is assumed.
  double beam_width_rad = 0.25 * M_PI / 180.0;
  // A range jump larger than this between neighbouring steps is a depth edge [m].
  double edge_gap_m = 0.05;
  // Intensity of a white (reflectivity 1) surface at normal incidence close by; it falls with
  // the cosine of incidence and as 1 / (1 + (r / intensity_half_range_m)^2). Shape only: not
  // calibrated against a real unit.
  double intensity_white = 12000.0;
  double intensity_half_range_m = 10.0;
};

class Utm30lxModel {
 public:
  Utm30lxModel(const LidarConfig& config, const SensedWorld* world, uint64_t seed);

  // One scan whose step 0 is fired at t_start_s; origins[i] is the LiDAR's pose at step i's
  // instant. scan_index selects the scan's own random stream, so a scan's noise does not depend
  // on which other scans were taken.
  LidarScan Scan(double t_start_s, uint64_t scan_index, const std::vector<BeamOrigin>& origins);
  // Rays cast so far, re-casts at edges and through translucent surfaces included.
  uint64_t rays_cast() const { return rays_cast_; }
  const LidarConfig& config() const { return config_; }

 private:
  // One scan's random stream. The normal distribution is kept so it can hand out the second
  // value of each pair it draws.
  struct ScanRandom {
    explicit ScanRandom(uint64_t seed) : engine(seed) {}
    double Normal() { return normal(engine); }
    double Uniform() { return uniform(engine); }
    std::mt19937_64 engine;
    std::normal_distribution<double> normal{0.0, 1.0};
    std::uniform_real_distribution<double> uniform{0.0, 1.0};
  };
  struct Echo {
    double range_m;
    double cos_incidence;
    double reflectivity;
    double fraction;  // of the footprint
  };
  std::optional<BeamHit> CastBeam(const BeamOrigin& origin, const Eigen::Vector3d& dir_lidar,
                                  ScanRandom* rng);
  // Whether a translucent surface lets the beam through, and what it meets behind.
  std::optional<BeamHit> PassTranslucent(const BeamOrigin& origin, const Eigen::Vector3d& dir_lidar,
                                         std::optional<BeamHit> hit, ScanRandom* rng);
  // At most one echo per footprint ray.
  struct Echoes {
    std::array<Echo, 3> echo;
    int count = 0;
  };
  Echoes FootprintEchoes(const BeamOrigin& origin, double angle_rad, ScanRandom* rng);
  void Report(const Echoes& echoes, int step, ScanRandom* rng, LidarScan* scan);
  uint32_t Intensity(const Echo& echo) const;

  LidarConfig config_;
  const SensedWorld* world_;
  uint64_t seed_;
  uint64_t rays_cast_ = 0;
  double min_cos_incidence_;                    // 0 without grazing dropout
  std::vector<Eigen::Vector3d> directions_;     // of each step, lidar frame
  std::vector<std::optional<BeamHit>> centre_;  // reused per scan
};

}  // namespace nodlab::sensors
