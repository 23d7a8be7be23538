// LOAM's odometry end to end on synthetic sweeps with a known answer: a nodding sensor inside a
// box room, its scan lines turned into features by eq. (1), the previous sweep as reference, and
// the current sweep taken while the sensor moves by a known motion. The odometry finds its own
// correspondences (eq. (2), (3)) and must recover the motion, whether it keeps correspondences
// between rounds and estimates or finds them again each time.
#include <catch2/catch.hpp>

#include <cmath>

#include "sensors/sensor_types.h"
#include "slam/feature_extractor.h"
#include "slam/kept_correspondences.h"
#include "slam/lidar_odometry.h"

using namespace nodlab;
using Eigen::Vector3d;
using sensors::Utm30lx;
using slam::Vector6d;

namespace {

const Vector3d kHalf(4.0, 3.0, 1.5);  // an 8 m x 6 m x 3 m room
constexpr int kLines = 40;            // one sweep's scan lines
constexpr double kNodRad = 0.8;       // the nod's half range

// Where a beam from `origin` (inside the room) along `d` meets the walls.
Vector3d HitRoom(const Vector3d& origin, const Vector3d& d) {
  double t = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) continue;
    t = std::min(t, ((d[a] > 0 ? kHalf[a] : -kHalf[a]) - origin[a]) / d[a]);
  }
  return origin + t * d;
}

// Scan line k of a sweep during which the sensor moves by `motion` (start frame): beams in the
// plane tilted by the nod angle about y, each point seen from the pose at its line's fraction of
// the sweep and given in the body frame there, as the sensor reports it.
slam::ScanLine Line(int k, const Vector6d& motion) {
  const double s = static_cast<double>(k) / (kLines - 1);
  const double nod = -kNodRad + 2.0 * kNodRad * s;
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(nod, Vector3d::UnitY()).toRotationMatrix();
  const slam::Pose3 T_start_body = slam::MotionToPose(motion, s);
  slam::ScanLine line;
  line.t_s = s;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    const double a = Utm30lx::StepAngleRad(i);
    const Vector3d d = T_start_body.linear() * (tilt * Vector3d(std::cos(a), std::sin(a), 0.0));
    const Vector3d q = HitRoom(T_start_body.translation(), d);
    slam::ScanPoint p;
    p.step = i;
    p.t_s = s;
    p.range_m = static_cast<float>((q - T_start_body.translation()).norm());
    p.p_scan = p.range_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    p.p_body = T_start_body.inverse() * q;
    line.points.push_back(p);
  }
  return line;
}

// The features of the first `lines` scan lines of a sweep.
slam::SweepFeatures Features(const Vector6d& motion, int lines) {
  slam::FeatureConfig config;
  config.range_sigma_m = 0.0;  // exact ranges
  slam::SweepFeatures sweep;
  for (int k = 0; k < lines; ++k) {
    const slam::ScanLine line = Line(k, motion);
    const slam::Features f = slam::ExtractFeatures(line, config);
    const auto add = [&](const std::vector<int>& indices, std::vector<slam::FeaturePoint>* out) {
      for (int i : indices) out->push_back({line.points[i].p_body, line.points[i].t_s, k});
    };
    add(f.sharp, &sweep.sharp);
    add(f.less_sharp, &sweep.less_sharp);
    add(f.flat, &sweep.flat);
    add(f.less_flat, &sweep.less_flat);
  }
  return sweep;
}

// The previous sweep, taken standing still at the current sweep's start.
slam::ProjectedSweep Reference() {
  return slam::ProjectToEnd(Features(Vector6d::Zero(), kLines), 0.0, 1.0, Vector6d::Zero());
}

Vector6d TrueMotion() {
  Vector6d x;
  x << 0.01, -0.02, 0.25, 0.45, -0.15, 0.05;  // 0.45 m and 14 degrees over the sweep
  return x;
}

}  // namespace

TEST_CASE("the odometry recovers a known motion from a nodding sweep in a box room", "[slam]") {
  const Vector6d truth = TrueMotion();
  const slam::SweepFeatures current = Features(truth, kLines);
  for (double rematch_m : {0.0, 0.02}) {
    slam::OdometryConfig config;
    config.rematch_distance_m = rematch_m;
    slam::LidarOdometry odometry(config);
    odometry.SetReference(Reference());
    slam::OdometryReport report;
    const Vector6d x = odometry.Estimate(current, 0.0, 1.0, Vector6d::Zero(), &report);
    INFO("rematch " << rematch_m << " m: " << report.edge_matches << " edge and "
                    << report.plane_matches << " plane matches, x " << x.transpose());
    CHECK(report.plane_matches > 100);
    CHECK((x.head<3>() - truth.head<3>()).norm() < 2e-3);
    CHECK((x.tail<3>() - truth.tail<3>()).norm() < 1e-2);
  }
}

TEST_CASE("kept correspondences carry over from one estimate of a sweep to the next", "[slam]") {
  // Half the sweep first, then all of it, as the odometry runs during a sweep; the second
  // estimate keeps the first's correspondences where the features have not moved. It must
  // agree with an odometry that sees the whole sweep afresh.
  const Vector6d truth = TrueMotion();
  slam::LidarOdometry growing{slam::OdometryConfig{}};
  growing.SetReference(Reference());
  const Vector6d half =
      growing.Estimate(Features(truth, kLines / 2), 0.0, (kLines / 2 - 1.0) / (kLines - 1),
                       Vector6d::Zero(), nullptr);
  CHECK(half.tail<3>().norm() > 0.1);  // moved, so the guess for the whole sweep is not trivial
  const Vector6d guess = half * (kLines - 1.0) / (kLines / 2 - 1.0);
  const Vector6d whole = growing.Estimate(Features(truth, kLines), 0.0, 1.0, guess, nullptr);
  slam::LidarOdometry fresh{slam::OdometryConfig{}};
  fresh.SetReference(Reference());
  const Vector6d afresh = fresh.Estimate(Features(truth, kLines), 0.0, 1.0, guess, nullptr);
  CHECK((whole - afresh).norm() < 2e-3);
  CHECK((whole.tail<3>() - truth.tail<3>()).norm() < 1e-2);
  // A new reference forgets what was kept. The room seen 0.2 m further along x: the odometry
  // that kept correspondences with the old reference must answer as one that never saw it (kept
  // lines and planes of the old reference would pull it back to the old answer).
  slam::ProjectedSweep shifted = Reference();
  for (Vector3d& p : shifted.edges) p.x() += 0.2;
  for (Vector3d& p : shifted.planes) p.x() += 0.2;
  fresh.SetReference(shifted);
  const Vector6d again = fresh.Estimate(Features(truth, kLines), 0.0, 1.0, guess, nullptr);
  slam::LidarOdometry never{slam::OdometryConfig{}};
  never.SetReference(shifted);
  const Vector6d first = never.Estimate(Features(truth, kLines), 0.0, 1.0, guess, nullptr);
  CHECK((again - afresh).norm() > 0.05);
  CHECK((again - first).norm() == Approx(0.0).margin(1e-12));
}

TEST_CASE("kept correspondences tell a matching that changed nothing from one that did", "[slam]") {
  // Rounds stop once a matching gives back the last round's lines and planes: changed() must be
  // false exactly then.
  slam::KeptCorrespondences kept;
  const Vector3d q(1.0, 2.0, 3.0);
  slam::Correspondence plane;
  plane.kind = slam::Correspondence::Kind::kPlane;
  plane.anchor = Vector3d(1.0, 2.0, 0.0);
  plane.axis = Vector3d::UnitZ();
  int lookups = 0;
  const auto find = [&](const slam::Correspondence& answer, bool found) {
    return [&, answer, found](slam::Correspondence* c) {
      ++lookups;
      *c = answer;
      return found;
    };
  };
  kept.StartMatching();
  REQUIRE(kept.Get(0, 0.5, q, 0.02, find(plane, true)) != nullptr);
  CHECK(kept.changed());  // a new feature found its plane
  kept.StartMatching();
  kept.Get(0, 0.5, q + Vector3d(0.01, 0, 0), 0.02, find(plane, true));
  CHECK(lookups == 1);  // within the rematch distance: kept, not looked up
  CHECK(!kept.changed());
  kept.StartMatching();
  kept.Get(0, 0.5, q + Vector3d(0.05, 0, 0), 0.02, find(plane, true));
  CHECK(lookups == 2);     // moved: looked up again,
  CHECK(!kept.changed());  // but the same plane came back
  slam::Correspondence tilted = plane;
  tilted.axis = Vector3d(0.0, 0.1, 1.0).normalized();
  kept.StartMatching();
  kept.Get(0, 0.5, q + Vector3d(0.10, 0, 0), 0.02, find(tilted, true));
  CHECK(kept.changed());  // another plane
  kept.StartMatching();
  CHECK(kept.Get(0, 0.5, q + Vector3d(0.15, 0, 0), 0.02, find(tilted, false)) == nullptr);
  CHECK(kept.changed());  // lost its plane
  kept.StartMatching();
  kept.Get(0, 0.5, q + Vector3d(0.20, 0, 0), 0.02, find(tilted, false));
  CHECK(!kept.changed());  // still none: nothing changed
}

namespace {

// One planar feature at `p` against a hand-made reference, with the plane check at
// `max_offset_m`: how many plane correspondences the odometry made.
int PlaneMatchesAt(const slam::ProjectedSweep& reference, const Vector3d& p, double max_offset_m) {
  slam::OdometryConfig config;
  config.plane_max_offset_m = max_offset_m;
  slam::LidarOdometry odometry(config);
  odometry.SetReference(reference);
  slam::SweepFeatures current;
  current.flat.push_back({p, 0.5, 0});
  slam::OdometryReport report;
  odometry.Estimate(current, 0.0, 1.0, Vector6d::Zero(), &report);
  return report.plane_matches;
}

void AddRow(slam::ProjectedSweep* reference, int line, double y, double z, double step_m = 0.2) {
  for (double x = -1.0; x <= 1.0 + 1e-9; x += step_m) {
    reference->planes.push_back(Vector3d(x, y, z));
    reference->plane_lines.push_back(line);
  }
}

}  // namespace

TEST_CASE("eq. (3)'s plane is refused where j, l and m straddle a floor and a wall", "[slam]") {
  // A floor at z = -1.5 meeting a wall at y = 0.9. Near the corner the nearest reference point j
  // and the nearest on its line l lie on the floor, the nearest on a neighbouring line m on the
  // wall just above it: the plane through them is tilted 63 degrees between the two surfaces,
  // and the floor's next row lies 4.5 cm off it.
  slam::ProjectedSweep corner;
  AddRow(&corner, 0, 0.8, -1.5);   // floor, by the wall
  AddRow(&corner, 1, 0.9, -1.45);  // wall, 5 cm up
  AddRow(&corner, 2, 0.7, -1.5);   // floor, farther out
  const Vector3d by_corner(0.0, 0.82, -1.49);
  CHECK(PlaneMatchesAt(corner, by_corner, 1e9) == 1);  // no check: the tilted plane is taken
  CHECK(PlaneMatchesAt(corner, by_corner, slam::OdometryConfig().plane_max_offset_m) == 0);
  // Out on the floor, with floor rows on either side, the plane is the floor: kept.
  slam::ProjectedSweep floor;
  AddRow(&floor, 0, 0.3, -1.5);
  AddRow(&floor, 1, 0.4, -1.5);
  AddRow(&floor, 2, 0.2, -1.5);
  CHECK(PlaneMatchesAt(floor, Vector3d(0.0, 0.32, -1.49),
                       slam::OdometryConfig().plane_max_offset_m) == 1);
}

TEST_CASE("eq. (3)'s plane is refused where m alone holds it off j's scan line", "[slam]") {
  // j's line runs along the floor by a wall, its points 5 cm apart, and the wall's line climbs
  // across the wall from m: the six nearest are j's line and m, all on the plane through them,
  // tilted 63 degrees. The wall line's next point is 5 cm off it, the floor's next line 13 cm.
  slam::ProjectedSweep corner;
  AddRow(&corner, 0, 0.8, -1.5, 0.05);  // floor, by the wall
  for (double x = 0.0; x <= 1.0 + 1e-9; x += 0.2) {
    corner.planes.push_back(Vector3d(x, 0.9, -1.45 + 0.3 * x));  // wall, from 5 cm up
    corner.plane_lines.push_back(1);
  }
  AddRow(&corner, 2, 0.5, -1.5);  // floor, farther out
  const double max_offset_m = slam::OdometryConfig().plane_max_offset_m;
  CHECK(PlaneMatchesAt(corner, Vector3d(0.0, 0.81, -1.49), max_offset_m) == 0);
  // With the wall's line gone, m is on the floor's next line, whose other points lie on the
  // plane: the floor, kept.
  slam::ProjectedSweep floor;
  AddRow(&floor, 0, 0.8, -1.5, 0.05);
  AddRow(&floor, 2, 0.5, -1.5);
  CHECK(PlaneMatchesAt(floor, Vector3d(0.0, 0.81, -1.49), max_offset_m) == 1);
}
