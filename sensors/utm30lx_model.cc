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

// Whether step i's beam may straddle a depth edge: a neighbour's return is off another surface
// much nearer or farther, or one of them has none. A steep but continuous surface (one geom) is
// no edge.
bool NearEdge(const std::vector<std::optional<BeamHit>>& centre, int i, double gap_m) {
  for (int j : {i - 1, i + 1}) {
    if (j < 0 || j >= static_cast<int>(centre.size())) continue;
    if (centre[i].has_value() != centre[j].has_value()) return true;
    if (centre[i] && centre[i]->geom_id != centre[j]->geom_id &&
        std::abs(centre[i]->range_m - centre[j]->range_m) > gap_m) {
      return true;
    }
  }
  return false;
}

}  // namespace

Utm30lxModel::Utm30lxModel(const LidarConfig& config, const SensedWorld* world, uint64_t seed)
    : config_(config),
      world_(world),
      seed_(seed),
      min_cos_incidence_(config.grazing_dropout ? std::cos(config.max_incidence_rad) : 0.0) {
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    directions_.push_back(BeamDirection(Utm30lx::StepAngleRad(i)));
  }
}

LidarScan Utm30lxModel::Scan(double t_start_s, uint64_t scan_index,
                             const std::vector<BeamOrigin>& origins) {
  assert(origins.size() == static_cast<size_t>(Utm30lx::kSteps));
  ScanRandom rng(SplitMix64(seed_ ^ SplitMix64(scan_index)));
  LidarScan scan;
  scan.t_s = t_start_s;
  scan.timestamp_ms =
      static_cast<uint32_t>(static_cast<uint64_t>(std::floor(t_start_s * 1e3)) & 0xFFFFFFu);
  scan.echo_count = config_.multi_echo ? Utm30lx::kMaxEchoes : 1;
  scan.range_m.assign(Utm30lx::kSteps * scan.echo_count, 0.0f);
  scan.intensity.assign(Utm30lx::kSteps * scan.echo_count, 0u);

  // All centre rays at once, then each translucent hit decided in step order.
  world_->CastFan(origins, directions_, config_.max_range_m, &centre_);
  rays_cast_ += Utm30lx::kSteps;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    centre_[i] = PassTranslucent(origins[i], directions_[i], centre_[i], &rng);
  }
  const bool footprint = config_.mixed_pixels || config_.multi_echo;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    Echoes echoes;
    if (footprint && NearEdge(centre_, i, config_.edge_gap_m)) {
      echoes = FootprintEchoes(origins[i], Utm30lx::StepAngleRad(i), &rng);
    } else if (const std::optional<BeamHit>& hit = centre_[i]) {
      echoes.echo[0] = {hit->range_m, hit->cos_incidence, world_->reflectivity(hit->geom_id), 1.0};
      echoes.count = 1;
    }
    Report(echoes, i, &rng, &scan);
  }
  return scan;
}

// The first surface that stops the beam.
std::optional<BeamHit> Utm30lxModel::CastBeam(const BeamOrigin& origin, const Eigen::Vector3d& dir,
                                              ScanRandom* rng) {
  ++rays_cast_;
  return PassTranslucent(origin, dir, world_->Cast(origin, dir, 0.0, config_.max_range_m), rng);
}

// A translucent geom stops the beam with the probability of its opacity, else the beam goes on
// through it (its far side included) to whatever lies behind.
std::optional<BeamHit> Utm30lxModel::PassTranslucent(const BeamOrigin& origin,
                                                     const Eigen::Vector3d& dir,
                                                     std::optional<BeamHit> hit, ScanRandom* rng) {
  int passed_geom = -1;
  while (hit && config_.translucency) {
    const double opacity = world_->opacity(hit->geom_id);
    if (hit->geom_id != passed_geom && (opacity >= 1.0 || rng->Uniform() < opacity)) {
      return hit;
    }
    passed_geom = hit->geom_id;
    ++rays_cast_;
    hit = world_->Cast(origin, dir, hit->range_m + 1e-6, config_.max_range_m);
  }
  return hit;
}

// Three rays across the footprint (centre and both rims), grouped into surfaces nearest first. A
// surface's range is that of the ray nearest the beam's centre, so a steep surface is not biased by
// its curvature in range; rays at grazing incidence block the beam but return no light.
Utm30lxModel::Echoes Utm30lxModel::FootprintEchoes(const BeamOrigin& origin, double angle_rad,
                                                   ScanRandom* rng) {
  // Centre and rims: with the footprint one step wide, every edge between two steps falls within
  // the footprint of one of them.
  const double offset = config_.beam_width_rad / 2.0;
  struct Part {
    BeamHit hit;
    int distance_from_centre;
  };
  std::array<Part, 3> parts;
  int n = 0;
  for (int k = -1; k <= 1; ++k) {
    std::optional<BeamHit> hit = CastBeam(origin, BeamDirection(angle_rad + k * offset), rng);
    if (hit && hit->cos_incidence >= min_cos_incidence_) parts[n++] = {*hit, std::abs(k)};
  }
  for (int a = 1; a < n; ++a) {  // nearest first
    for (int b = a; b > 0 && parts[b].hit.range_m < parts[b - 1].hit.range_m; --b) {
      std::swap(parts[b], parts[b - 1]);
    }
  }
  Echoes surfaces;
  std::array<int, 3> best{};  // distance from centre of the ray giving the surface's range
  for (int k = 0; k < n; ++k) {
    const Part& p = parts[k];
    const bool same = k > 0 && (p.hit.geom_id == parts[k - 1].hit.geom_id ||
                                p.hit.range_m - parts[k - 1].hit.range_m <= config_.edge_gap_m);
    if (!same) {
      surfaces.echo[surfaces.count] = {p.hit.range_m, p.hit.cos_incidence,
                                       world_->reflectivity(p.hit.geom_id), 0.0};
      best[surfaces.count++] = p.distance_from_centre;
    }
    Echo& s = surfaces.echo[surfaces.count - 1];
    if (same && p.distance_from_centre < best[surfaces.count - 1]) {
      s.range_m = p.hit.range_m;
      s.cos_incidence = p.hit.cos_incidence;
      best[surfaces.count - 1] = p.distance_from_centre;
    }
    s.fraction += 1.0 / 3.0;
  }
  if (config_.multi_echo || surfaces.count < 2) return surfaces;
  // One echo from several surfaces: the sensor reports a range between them.
  Echo mixed{0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < surfaces.count; ++k) {
    const Echo& s = surfaces.echo[k];
    const double w = s.fraction;
    mixed.range_m += w * s.range_m;
    mixed.cos_incidence += w * s.cos_incidence;
    mixed.reflectivity += w * s.reflectivity;
    mixed.fraction += w;
  }
  mixed.range_m /= mixed.fraction;
  mixed.cos_incidence /= mixed.fraction;
  mixed.reflectivity /= mixed.fraction;
  Echoes one;
  one.echo[0] = mixed;
  one.count = 1;
  return one;
}

void Utm30lxModel::Report(const Echoes& echoes, int step, ScanRandom* rng, LidarScan* scan) {
  int slot = 0;
  for (int k = 0; k < echoes.count; ++k) {
    const Echo& echo = echoes.echo[k];
    if (slot == scan->echo_count) break;
    if (echo.cos_incidence < min_cos_incidence_) continue;
    double r = echo.range_m;
    if (config_.noise) {
      const double sigma = r <= config_.near_limit_m ? config_.sigma_near_m : config_.sigma_far_m;
      r += sigma * rng->Normal();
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
  const double r = echo.range_m / config_.intensity_half_range_m;
  const double falloff = 1.0 / (1.0 + r * r);
  const double value =
      config_.intensity_white * echo.reflectivity * echo.cos_incidence * echo.fraction * falloff;
  return static_cast<uint32_t>(std::clamp(std::lround(value), 0l, long{Utm30lx::kMaxIntensity}));
}

}  // namespace nodlab::sensors
