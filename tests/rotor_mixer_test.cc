// Control allocation against the allocation matrix written out by hand for the H-frame.
#include <catch2/catch.hpp>

#include "sim/rotor_mixer.h"

using namespace nodlab::sim;

namespace {
const std::array<RotorGeometry, 4> kHFrame = {{{{0.14, 0.195}, 0.016},
                                               {{0.14, -0.195}, -0.016},
                                               {{-0.14, 0.195}, -0.016},
                                               {{-0.14, -0.195}, 0.016}}};

Eigen::Vector4d WrenchOf(const std::array<double, 4>& t) {
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) {
    w(0) += t[i];
    w(1) += kHFrame[i].xy_from_com_m.y() * t[i];
    w(2) += -kHFrame[i].xy_from_com_m.x() * t[i];
    w(3) += kHFrame[i].yaw_torque_per_n_m * t[i];
  }
  return w;
}
}  // namespace

TEST_CASE("within the rotors' range the mixer delivers the wrench exactly") {
  const RotorMixer mixer(kHFrame, 10.0);
  const Wrench want{20.0, Eigen::Vector3d(0.3, -0.2, 0.05)};
  const std::array<double, 4> t = mixer.Allocate(want);
  const Eigen::Vector4d got = WrenchOf(t);
  CHECK(got(0) == Approx(20.0));
  CHECK(got(1) == Approx(0.3));
  CHECK(got(2) == Approx(-0.2));
  CHECK(got(3) == Approx(0.05));
  // Hover: equal thrust on every rotor.
  const std::array<double, 4> hover = mixer.Allocate(Wrench{20.0, Eigen::Vector3d::Zero()});
  for (double ti : hover) CHECK(ti == Approx(5.0));
}

TEST_CASE("when the rotors saturate, yaw gives way and roll and pitch are kept") {
  const RotorMixer mixer(kHFrame, 10.0);
  const Wrench want{20.0, Eigen::Vector3d(0.5, 0.0, 2.0)};  // far more yaw than 4 rotors can give
  const std::array<double, 4> t = mixer.Allocate(want);
  for (double ti : t) {
    CHECK(ti >= 0.0);
    CHECK(ti <= 10.0);
  }
  const Eigen::Vector4d got = WrenchOf(t);
  CHECK(got(0) == Approx(20.0));
  CHECK(got(1) == Approx(0.5));
  CHECK(got(3) > 0.0);
  CHECK(got(3) < 2.0);
}
