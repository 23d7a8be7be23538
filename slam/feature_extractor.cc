#include "slam/feature_extractor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace nodlab::slam {
namespace {

// Eq. (1): c = |sum_j (X_i - X_j)| / (|S| |X_i|) over the window; -1 where the window is not one
// continuous stretch of the scan.
std::vector<float> Smoothness(const ScanLine& line, const FeatureConfig& c) {
  const auto q = [&](int i) -> const Eigen::Vector2d& { return line.points[i].p_scan; };
  const int n = static_cast<int>(line.points.size());
  std::vector<float> s(n, -1.0f);
  // gaps_before[i]: how many of the steps between points 0..i skip more than max_step_gap, so a
  // window's continuity is one subtraction.
  std::vector<int> gaps_before(n, 0);
  for (int i = 1; i < n; ++i) {
    const bool gap = line.points[i].step - line.points[i - 1].step > c.max_step_gap;
    gaps_before[i] = gaps_before[i - 1] + gap;
  }
  // The window sum from prefix sums of the points: sum_j (X_i - X_j) = |S| X_i - sum_j X_j, one
  // subtraction per point rather than a loop over the window. The prefix sums stay below 1e5 m,
  // so their rounding (1e-11 m) is far below any sum that decides a feature.
  std::vector<Eigen::Vector2d> prefix(n + 1, Eigen::Vector2d::Zero());
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + q(i);
  const int h = c.half_window;
  for (int i = h; i < n - h; ++i) {
    if (gaps_before[i + h] != gaps_before[i - h]) continue;
    const Eigen::Vector2d sum = (2 * h + 1) * q(i) - (prefix[i + h + 1] - prefix[i - h]);
    s[i] = static_cast<float>(sum.norm() / (2 * h * q(i).norm()));
  }
  return s;
}

// Marks points LOAM will not pick: near-parallel surfaces and the far side of occlusions.
std::vector<uint8_t> Unreliable(const ScanLine& line, const FeatureConfig& c) {
  const int n = static_cast<int>(line.points.size());
  std::vector<uint8_t> bad(n, 0);
  for (int i = 1; i + 1 < n; ++i) {
    const double r = line.points[i].range_m;
    const double prev = std::abs(r - line.points[i - 1].range_m);
    const double next = std::abs(line.points[i + 1].range_m - r);
    if (prev > c.parallel_ratio * r && next > c.parallel_ratio * r) bad[i] = true;
  }
  for (int i = 0; i + 1 < n; ++i) {
    const double gap = line.points[i + 1].range_m - line.points[i].range_m;
    if (std::abs(gap) <= c.occlusion_gap_m) continue;
    // The farther side is the one that may be occluded.
    if (gap > 0) {
      for (int k = i + 1; k <= std::min(n - 1, i + c.half_window); ++k) bad[k] = true;
    } else {
      for (int k = std::max(0, i - c.half_window + 1); k <= i; ++k) bad[k] = true;
    }
  }
  return bad;
}

void PickRegion(const ScanLine& line, int begin, int end, const std::vector<float>& s,
                const FeatureConfig& c, std::vector<uint8_t>* picked, Features* f) {
  const auto noise = [&](int i) { return 1.05 * c.range_sigma_m / line.points[i].range_m; };
  const auto edge_at = [&](int i) { return c.edge_threshold + c.edge_noise_factor * noise(i); };
  const auto plane_at = [&](int i) { return c.plane_threshold + c.plane_noise_factor * noise(i); };
  std::vector<int> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return s[a] > s[b]; });
  const auto suppress = [&](int i) {
    for (int k = std::max(begin, i - c.half_window); k < std::min(end, i + c.half_window + 1); ++k)
      (*picked)[k] = true;
  };
  int edges = 0;
  for (int i : order) {
    if (edges >= c.less_sharp_per_region || s[i] <= c.edge_threshold) break;
    if ((*picked)[i] || s[i] <= edge_at(i)) continue;
    if (edges++ < c.sharp_per_region) f->sharp.push_back(i);
    f->less_sharp.push_back(i);
    suppress(i);
  }
  int planes = 0;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int i = *it;
    if (s[i] < 0.0f) continue;
    if (planes >= c.less_flat_per_region) break;
    if ((*picked)[i] || s[i] >= plane_at(i)) continue;
    if (planes++ < c.flat_per_region) f->flat.push_back(i);
    f->less_flat.push_back(i);
    suppress(i);
  }
}

}  // namespace

Features ExtractFeatures(const ScanLine& line, const FeatureConfig& config) {
  Features f;
  f.smoothness = Smoothness(line, config);
  const std::vector<uint8_t> bad = Unreliable(line, config);
  const int n = static_cast<int>(line.points.size());
  std::vector<uint8_t> picked(n, 0);
  for (int i = 0; i < n; ++i) picked[i] = bad[i] || f.smoothness[i] < 0.0f;
  for (int r = 0; r < config.regions; ++r) {
    PickRegion(line, n * r / config.regions, n * (r + 1) / config.regions, f.smoothness, config,
               &picked, &f);
  }
  for (auto* v : {&f.sharp, &f.less_sharp, &f.flat, &f.less_flat}) std::sort(v->begin(), v->end());
  return f;
}

Eigen::Vector3d EdgePosition(const ScanLine& line, int i, const FeatureConfig& config) {
  const std::vector<ScanPoint>& points = line.points;
  const ScanPoint& edge = points[i];
  if (!config.occlusion_edge_shift) return edge.p_body;
  const int n = static_cast<int>(points.size());
  const auto adjacent = [&](int j) {
    return j >= 0 && j < n && std::abs(points[j].step - edge.step) == 1;
  };
  for (const int side : {1, -1}) {
    const int beyond = i + side, before = i - side;
    if (!adjacent(beyond) || !adjacent(before)) continue;
    if (points[beyond].range_m - edge.range_m <= config.occlusion_gap_m) continue;
    if (std::abs(points[before].range_m - edge.range_m) > config.occlusion_gap_m) continue;
    return edge.p_body + 0.5 * (edge.p_body - points[before].p_body);
  }
  return edge.p_body;
}

}  // namespace nodlab::slam
