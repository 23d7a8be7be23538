// LOAM's feature points of one scan line (Zhang & Singh 2014, eq. (1) of the paper): the
// smoothness c of each point over its neighbours on the line, then per sub-region the sharpest
// points as edges and the smoothest as planar points. Odometry uses the few strongest; mapping
// uses about ten times as many ("less sharp", "less flat").
//
// Unreliable points are never features: points whose neighbourhood spans a gap in the scan,
// points on surfaces nearly parallel to the beam, and points on the far side of an occlusion
// boundary, whose apparent edge moves with the viewpoint.
#pragma once

#include <vector>

#include "slam/scan_line.h"

namespace nodlab::slam {

struct FeatureConfig {
  // Neighbours on each side in the smoothness sum (LOAM: 5).
  int half_window = 5;
  // Sub-regions each scan line is split into (the paper: 4).
  int regions = 4;
  // Per region: edge and planar points for odometry (the paper: 2 and 4), and for mapping.
  int sharp_per_region = 2;
  int flat_per_region = 4;
  int less_sharp_per_region = 20;
  int less_flat_per_region = 40;
  // Smoothness above which a point is an edge, below which planar. Eq. (1) is normalised by the
  // range, so these are dimensionless: a right-angled corner seen at 0.25 degree steps scores
  // about 0.01, a plane about 1e-4 plus range noise (about 1.05 sigma / r: 0.003 at 3 m for the
  // UTM-30LX's 10 mm). LOAM's 0.1 is for its unnormalised squared sum.
  double edge_threshold = 0.005;
  double plane_threshold = 0.005;
  // Range noise makes a plane look curved: its smoothness is about 1.05 sigma / r. The
  // thresholds are raised by these multiples of that, so noise at short range makes neither
  // false edges nor hides true planes. sigma is the sensor's range noise [m].
  double range_sigma_m = 0.01;
  double edge_noise_factor = 3.0;
  double plane_noise_factor = 2.5;
  // A range jump between neighbours larger than this is an occlusion boundary [m].
  double occlusion_gap_m = 0.1;
  // A point is on a surface nearly parallel to the beam when the range changes to both its
  // neighbours by more than this fraction of its range.
  double parallel_ratio = 0.02;
  // Neighbours of a step must be within this many steps (no-return gaps break a surface).
  int max_step_gap = 2;
  // Whether an edge point before an occlusion boundary stands half a sample spacing further on
  // (EdgePosition). Off, each edge is its sampled point, as in LOAM.
  bool occlusion_edge_shift = true;
};

struct Features {
  std::vector<int> sharp, less_sharp, flat, less_flat;  // indices into ScanLine::points
  std::vector<float> smoothness;                        // per point; < 0 where not computed
};

Features ExtractFeatures(const ScanLine& line, const FeatureConfig& config);

// Where the edge feature at point i stands, body frame. A point whose next return on one side
// lies more than occlusion_gap_m farther is the last sample of its surface before an occlusion
// boundary: the surface's true edge lies somewhere between it and where the next beam would have
// met the surface, a sample spacing on, so its expected place is half the spacing (to the point
// on its other side) beyond it. Taken as sampled, such edges sit short of the corner by an
// amount that grows with range and incidence, so one seen first from afar and then from nearby
// appears to move toward the vehicle. Any other point is its own position.
Eigen::Vector3d EdgePosition(const ScanLine& line, int i, const FeatureConfig& config);

}  // namespace nodlab::slam
