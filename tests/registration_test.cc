// LOAM's registration geometry against hand computation and known answers: the paper's point-to-
// line and point-to-plane distances (eq. (2), (3)), analytic Jacobians against finite
// differences, and Levenberg-Marquardt recovering a known 6-DoF motion, with and without the
// per-point interpolation that de-skews a sweep.
#include <catch2/catch.hpp>

#include <random>

#include "slam/lidar_odometry.h"
#include "slam/registration.h"

using namespace nodlab;
using Eigen::Vector3d;
using slam::Correspondence;
using slam::Vector6d;

namespace {

Vector6d Motion(double wx, double wy, double wz, double tx, double ty, double tz) {
  Vector6d x;
  x << wx, wy, wz, tx, ty, tz;
  return x;
}

// Points on the six faces of a box room and on its vertical edges, with the plane or line each
// lies on: exact correspondences, as a converged matcher would give.
struct Sample {
  Vector3d q;  // on the surface, target frame
  Correspondence c;
};

std::vector<Sample> RoomSamples(int n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d half(4.0, 3.0, 1.5);
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i) {
    Sample s;
    const int face = i % 8;
    if (face < 6) {
      const int axis = face / 2;
      const double sign = face % 2 ? 1.0 : -1.0;
      Vector3d q(half.x() * u(*rng), half.y() * u(*rng), half.z() * u(*rng));
      q[axis] = sign * half[axis];
      s.q = q;
      s.c.kind = Correspondence::Kind::kPlane;
      s.c.anchor = q;
      s.c.axis = Vector3d::Unit(axis) * sign;
    } else {
      const double sx = face == 6 ? 1.0 : -1.0;
      s.q = Vector3d(sx * half.x(), half.y(), half.z() * u(*rng));
      s.c.kind = Correspondence::Kind::kLine;
      s.c.anchor = Vector3d(sx * half.x(), half.y(), 0.0);
      s.c.axis = Vector3d::UnitZ();
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("eq. (2) and (3) distances match hand computation", "[slam]") {
  // Line through j = (0,0,0) and l = (2,0,0); the point (1, 3, 4) is 5 from it.
  const Correspondence line =
      slam::LineThrough(Vector3d(1, 3, 4), 1.0, Vector3d(0, 0, 0), Vector3d(2, 0, 0));
  CHECK(slam::Residual(line, Vector6d::Zero(), nullptr) == Approx(5.0));
  // Eq. (2) literally: |(X_i - X_j) x (X_i - X_l)| / |X_j - X_l|.
  const Vector3d i(1, 3, 4), j(0, 0, 0), l(2, 0, 0);
  CHECK(((i - j).cross(i - l)).norm() / (j - l).norm() == Approx(5.0));
  // Plane z = 1 through three points; (0.3, -2, 3.5) is 2.5 above it.
  const Correspondence plane = slam::PlaneThrough(Vector3d(0.3, -2, 3.5), 1.0, Vector3d(0, 0, 1),
                                                  Vector3d(1, 0, 1), Vector3d(0, 1, 1));
  CHECK(std::abs(slam::Residual(plane, Vector6d::Zero(), nullptr)) == Approx(2.5));
  // A motion moves the point before measuring: +1 m along z brings it to 3.5 above.
  CHECK(std::abs(slam::Residual(plane, Motion(0, 0, 0, 0, 0, 1), nullptr)) == Approx(3.5));
  // Half the motion for a point that underwent half of it.
  Correspondence half = plane;
  half.s = 0.5;
  CHECK(std::abs(slam::Residual(half, Motion(0, 0, 0, 0, 0, 1), nullptr)) == Approx(3.0));
}

TEST_CASE("analytic Jacobians match central finite differences", "[slam]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Correspondence c;
    c.kind = trial % 2 ? Correspondence::Kind::kLine : Correspondence::Kind::kPlane;
    c.point = Vector3d(3 * u(rng), 3 * u(rng), 3 * u(rng));
    c.s = 0.5 + 0.5 * u(rng);
    c.anchor = Vector3d(u(rng), u(rng), u(rng));
    c.axis = Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Vector6d x = Motion(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    Eigen::Matrix<double, 1, 6> J;
    slam::Residual(c, x, &J);
    for (int k = 0; k < 6; ++k) {
      const double h = 1e-6;
      Vector6d xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      const double fd = (slam::Residual(c, xp, nullptr) - slam::Residual(c, xm, nullptr)) / (2 * h);
      INFO("trial " << trial << " component " << k);
      CHECK(J[k] == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("Levenberg-Marquardt recovers a known 6-DoF motion between two sweeps", "[slam]") {
  std::mt19937_64 rng(5);
  const Vector6d truth = Motion(0.05, -0.08, 0.6, 0.7, -0.4, 0.15);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Correspondence> cs;
  for (const Sample& s : RoomSamples(600, &rng)) {
    Correspondence c = s.c;
    // The source point is where the sensor saw q before moving by `truth`, plus range noise.
    c.point =
        slam::MotionToPose(truth).inverse() * s.q + Vector3d(noise(rng), noise(rng), noise(rng));
    cs.push_back(c);
  }
  // A few wrong matches, as a real matcher makes; the bisquare weights must ignore them.
  for (int k = 0; k < 30; ++k) {
    cs[k * 7].anchor += Vector3d(0, 0, 0.8) + 0.5 * cs[k * 7].axis;
  }
  slam::LmReport report;
  const Vector6d x = slam::SolveLm(cs, Vector6d::Zero(), slam::LmConfig{}, &report);
  INFO("iterations " << report.iterations << ", rms " << report.rms_m);
  CHECK((x.head<3>() - truth.head<3>()).norm() < 2e-3);
  CHECK((x.tail<3>() - truth.tail<3>()).norm() < 5e-3);
  CHECK(report.degenerate_directions == 0);
}

TEST_CASE("an LM run stopped while its steps are still long is reported as not converged",
          "[slam]") {
  std::mt19937_64 rng(7);
  const Vector6d truth = Motion(0.02, -0.03, 0.4, 0.5, -0.3, 0.1);
  std::vector<Correspondence> cs;
  for (const Sample& s : RoomSamples(400, &rng)) {
    Correspondence c = s.c;
    c.point = slam::MotionToPose(truth).inverse() * s.q;
    cs.push_back(c);
  }
  slam::LmConfig cut_short;
  cut_short.max_iterations = 2;
  slam::LmReport report;
  slam::SolveLm(cs, Vector6d::Zero(), cut_short, &report);
  INFO("cut short: last step " << report.last_step);
  CHECK(report.last_step > cut_short.unconverged_step);
  CHECK_FALSE(report.converged);
  // Given its iterations, the same run settles at the truth and says so.
  const Vector6d x = slam::SolveLm(cs, Vector6d::Zero(), slam::LmConfig{}, &report);
  INFO("full: last step " << report.last_step << ", iterations " << report.iterations);
  CHECK((x - truth).norm() < 1e-3);
  CHECK(report.last_step < slam::LmConfig{}.unconverged_step);
  CHECK(report.converged);
}

TEST_CASE("per-point interpolation de-skews a sweep taken under constant motion", "[slam]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> s01(0.0, 1.0);
  const Vector6d truth = Motion(0.0, 0.02, 0.9, 1.8, 0.3, -0.05);  // one sweep at 2 m/s, 1 rad/s
  std::vector<Correspondence> cs;
  for (const Sample& sample : RoomSamples(800, &rng)) {
    Correspondence c = sample.c;
    c.s = s01(rng);
    // Seen at fraction s of the sweep: from the pose reached after s of the motion.
    c.point = slam::MotionToPose(truth, c.s).inverse() * sample.q;
    cs.push_back(c);
  }
  const Vector6d x = slam::SolveLm(cs, Vector6d::Zero(), slam::LmConfig{}, nullptr);
  CHECK((x - truth).norm() < 1e-6);
  // Solved as if the sweep had been taken all at once (no de-skew), the answer is wrong.
  std::vector<Correspondence> skewed = cs;
  for (Correspondence& c : skewed) c.s = 1.0;
  CHECK((slam::SolveLm(skewed, Vector6d::Zero(), slam::LmConfig{}, nullptr) - truth).norm() > 0.1);
}

TEST_CASE("a corridor leaves its long axis unconstrained, and LM keeps the prior there", "[slam]") {
  // Points on the two walls, floor and ceiling of a corridor along x: nothing fixes x.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Correspondence> cs;
  const Vector6d truth = Motion(0, 0, 0.02, 0.5, 0.1, 0.0);
  for (int i = 0; i < 400; ++i) {
    Correspondence c;
    const int face = i % 4;
    const Vector3d normal =
        face < 2 ? Vector3d(0, face ? 1 : -1, 0) : Vector3d(0, 0, face == 3 ? 1 : -1);
    Vector3d q(20 * u(rng), 1.2 * u(rng), 1.5 * u(rng));
    if (face < 2)
      q.y() = normal.y() * 1.2;
    else
      q.z() = normal.z() * 1.5;
    c.anchor = q;
    c.axis = normal;
    c.point = slam::MotionToPose(truth).inverse() * q;
    cs.push_back(c);
  }
  const Vector6d prior = Motion(0, 0, 0, 0.3, 0, 0);
  slam::LmReport report;
  const Vector6d x = slam::SolveLm(cs, prior, slam::LmConfig{}, &report);
  CHECK(report.degenerate_directions == 1);
  CHECK(x[3] == Approx(0.3).margin(1e-9));  // along the corridor: the prior, untouched
  CHECK(x[4] == Approx(truth[4]).margin(1e-3));
  CHECK(x[2] == Approx(truth[2]).margin(1e-3));
}

TEST_CASE("the odometry treats a corridor's axis fixed by a handful of matches as degenerate",
          "[slam]") {
  // Walls, floor and ceiling of a corridor along x, and four door-frame matches (1% of all)
  // that fix x, all four wrong by 0.4 m, as matches made from a poor guess are.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector6d truth = Motion(0, 0, 0.01, 1.0, 0.05, 0.0);
  std::vector<Correspondence> cs;
  for (int i = 0; i < 400; ++i) {
    const int face = i % 4;
    Correspondence c;
    c.axis = face < 2 ? Vector3d(0, face ? 1 : -1, 0) : Vector3d(0, 0, face == 3 ? 1 : -1);
    Vector3d q(20 * u(rng), 0.9 * u(rng), 1.3 * u(rng));
    if (face < 2) q.y() = c.axis.y() * 0.9;
    if (face >= 2) q.z() = c.axis.z() * 1.3;
    c.anchor = q;
    c.point = slam::MotionToPose(truth).inverse() * q;
    cs.push_back(c);
  }
  for (int k = 0; k < 4; ++k) {
    Correspondence c;
    const Vector3d q(6.0 + k, 0.9, 0.5 * k);
    c.axis = Vector3d::UnitX();
    c.anchor = q + Vector3d(0.4, 0, 0);
    c.point = slam::MotionToPose(truth).inverse() * q;
    cs.push_back(c);
  }
  const Vector6d guess = Motion(0, 0, 0, 0.95, 0, 0);  // the IMU-carried prediction
  slam::LmReport loose, odometry;
  slam::LmConfig old_threshold = slam::OdometryConfig{}.lm;
  old_threshold.degenerate_eigenvalue = 2e-3;
  const Vector6d x_loose = slam::SolveLm(cs, guess, old_threshold, &loose);
  const Vector6d x = slam::SolveLm(cs, guess, slam::OdometryConfig{}.lm, &odometry);
  // With the threshold at 0.2% of a correspondence the four wrong matches decide x.
  CHECK(loose.degenerate_directions == 0);
  CHECK(std::abs(x_loose[3] - truth[3]) > 0.2);
  // The odometry's 2% keeps the guess along the axis and solves the rest from the walls.
  CHECK(odometry.degenerate_directions == 1);
  CHECK(x[3] == Approx(guess[3]).margin(1e-9));
  CHECK(x[4] == Approx(truth[4]).margin(2e-3));
  CHECK(x[2] == Approx(truth[2]).margin(1e-3));
}
