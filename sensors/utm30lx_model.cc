#include "sensors/utm30lx_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nodlab::sensors {
namespace {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

Eigen::Vector3d BeamDirection(double angle_rad) {
  return Eigen::Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0.0);
}

// Whether step i's beam may straddle a depth edge: a neighbour's return differs much, or one of
// them has none.
bool NearEdge(const std::vector<std::optional<BeamHit>>& centre, int i, double gap_m) {
  for (int j : {i - 1, i + 1}) {
    if (j < 0 || j >= static_cast<int>(centre.size())) continue;
    if (centre[i].has_value() != centre[j].has_value()) return true;
    if (centre[i] && std::abs(centre[i]->range_m - centre[j]->range_m) > gap_m) return true;
  }
  return false;
}

}  // namespace

Utm30lxModel::Utm30lxModel(const LidarConfig& config, const SensedWorld* world, uint64_t seed)
    : config_(config), world_(world), seed_(seed) {}

LidarScan Utm30lxModel::Scan(double t_start_s, uint64_t scan_index,
                             const std::vector<BeamOrigin>& origins) {
  assert(origins.size() == static_cast<size_t>(Utm30lx::kSteps));
  std::mt19937_64 rng(SplitMix64(seed_ ^ SplitMix64(scan_index)));
  LidarScan scan;
  scan.t_s = t_start_s;
  scan.timestamp_ms = static_cast<uint32_t>(static_cast<uint64_t>(std::floor(t_start_s * 1e3)) &
                                            0xFFFFFFu);
  scan.echo_count = config_.multi_echo ? Utm30lx::kMaxEchoes : 1;
  scan.range_m.assign(Utm30lx::kSteps * scan.echo_count, 0.0f);
  scan.intensity.assign(Utm30lx::kSteps * scan.echo_count, 0u);

  std::vector<std::optional<BeamHit>> centre(Utm30lx::kSteps);
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    centre[i] = CastBeam(origins[i], Utm30lx::StepAngleRad(i), &rng);
  }
  const bool footprint = config_.mixed_pixels || config_.multi_echo;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    std::vector<Echo> echoes;
    if (footprint && NearEdge(centre, i, config_.edge_gap_m)) {
      echoes = FootprintEchoes(origins[i], Utm30lx::StepAngleRad(i), &rng);
    } else if (const std::optional<BeamHit>& hit = centre[i]) {
      echoes.push_back({hit->range_m, hit->cos_incidence, world_->reflectivity(hit->geom_id), 1.0});
    }
    Report(echoes, i, &rng, &scan);
  }
  return scan;
}

// The first surface that stops the beam: a translucent one stops it with the probability of its
// opacity, else the beam goes on from just behind it.
std::optional<BeamHit> Utm30lxModel::CastBeam(const BeamOrigin& origin, double angle_rad,
                                              std::mt19937_64* rng) {
  const Eigen::Vector3d dir = BeamDirection(angle_rad);
  double from_m = 0.0;
  for (;;) {
    ++rays_cast_;
    std::optional<BeamHit> hit = world_->Cast(origin, dir, from_m, config_.max_range_m);
    if (!hit || !config_.translucency) return hit;
    const double opacity = world_->opacity(hit->geom_id);
    if (opacity >= 1.0 || std::uniform_real_distribution<double>(0.0, 1.0)(*rng) < opacity) {
      return hit;
    }
    from_m = hit->range_m + 1e-6;
  }
}

// Three rays across the footprint, grouped into surfaces nearest first.
std::vector<Utm30lxModel::Echo> Utm30lxModel::FootprintEchoes(const BeamOrigin& origin,
                                                              double angle_rad,
                                                              std::mt19937_64* rng) {
  const double offset = config_.beam_width_rad / 3.0;
  std::vector<BeamHit> hits;
  for (double a : {angle_rad - offset, angle_rad, angle_rad + offset}) {
    if (std::optional<BeamHit> hit = CastBeam(origin, a, rng)) hits.push_back(*hit);
  }
  std::sort(hits.begin(), hits.end(),
            [](const BeamHit& a, const BeamHit& b) { return a.range_m < b.range_m; });
  std::vector<Echo> surfaces;
  std::vector<int> counts;
  for (size_t k = 0; k < hits.size(); ++k) {
    const BeamHit& h = hits[k];
    if (k == 0 || h.range_m - hits[k - 1].range_m > config_.edge_gap_m) {
      surfaces.push_back({0.0, 0.0, world_->reflectivity(h.geom_id), 0.0});
      counts.push_back(0);
    }
    Echo& s = surfaces.back();
    s.range_m += h.range_m;
    s.cos_incidence += h.cos_incidence;
    s.fraction += 1.0 / 3.0;
    ++counts.back();
  }
  for (size_t k = 0; k < surfaces.size(); ++k) {
    surfaces[k].range_m /= counts[k];
    surfaces[k].cos_incidence /= counts[k];
  }
  if (config_.multi_echo || surfaces.size() < 2) return surfaces;
  // One echo from several surfaces: the sensor reports a range between them.
  Echo mixed{0.0, 0.0, 0.0, 0.0};
  for (const Echo& s : surfaces) {
    const double w = s.fraction;
    mixed.range_m += w * s.range_m;
    mixed.cos_incidence += w * s.cos_incidence;
    mixed.reflectivity += w * s.reflectivity;
    mixed.fraction += w;
  }
  mixed.range_m /= mixed.fraction;
  mixed.cos_incidence /= mixed.fraction;
  mixed.reflectivity /= mixed.fraction;
  return {mixed};
}

void Utm30lxModel::Report(const std::vector<Echo>& echoes, int step, std::mt19937_64* rng,
                          LidarScan* scan) {
  const double min_cos = std::cos(config_.max_incidence_rad);
  int slot = 0;
  for (const Echo& echo : echoes) {
    if (slot == scan->echo_count) break;
    if (config_.grazing_dropout && echo.cos_incidence < min_cos) continue;
    double r = echo.range_m;
    if (config_.noise) {
      const double sigma = r <= config_.near_limit_m ? config_.sigma_near_m : config_.sigma_far_m;
      r += sigma * std::normal_distribution<double>(0.0, 1.0)(*rng);
    }
    if (config_.quantise) r = std::round(r * 1e3) * 1e-3;
    if (r > config_.max_range_m) continue;
    const int index = step * scan->echo_count + slot++;
    // Below DMIN the sensor sends an error code, not a distance.
    if (r < Utm30lx::kMinRangeM) continue;
    scan->range_m[index] = static_cast<float>(r);
    scan->intensity[index] = Intensity(echo);
  }
}

uint32_t Utm30lxModel::Intensity(const Echo& echo) const {
  const double falloff = 1.0 / (1.0 + std::pow(echo.range_m / config_.intensity_half_range_m, 2));
  const double value =
      config_.intensity_white * echo.reflectivity * echo.cos_incidence * echo.fraction * falloff;
  return static_cast<uint32_t>(std::clamp(std::lround(value), 0l, long{Utm30lx::kMaxIntensity}));
}

}  // namespace nodlab::sensors
