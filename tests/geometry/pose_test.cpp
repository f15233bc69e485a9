#include "geometry/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.hpp"

namespace asymov::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Pose, RpyRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    double r = rng.uniform(-kPi, kPi), p = rng.uniform(-kPi / 2 + 1e-3, kPi / 2 - 1e-3), y = rng.uniform(-kPi, kPi);
    Eigen::Vector3d back = rpyFromRotation(rotationFromRpy(r, p, y));
    EXPECT_NEAR(back.x(), r, 1e-9);
    EXPECT_NEAR(back.y(), p, 1e-9);
    EXPECT_NEAR(back.z(), y, 1e-9);
  }
}

TEST(Pose, RpyAtGimbalLockGivesTheSameRotation) {
  Eigen::Matrix3d R = rotationFromRpy(0.3, kPi / 2, -0.4);
  Eigen::Vector3d rpy = rpyFromRotation(R);
  EXPECT_TRUE(rotationFromRpy(rpy.x(), rpy.y(), rpy.z()).isApprox(R, 1e-9));
}

TEST(Pose, RollIsAboutXThenPitchAboutYThenYawAboutZ) {
  // Roll 90 degrees takes y to z.
  EXPECT_TRUE((rotationFromRpy(kPi / 2, 0, 0) * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Yaw 90 degrees takes x to y.
  EXPECT_TRUE((rotationFromRpy(0, 0, kPi / 2) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Roll then yaw (fixed axes): z -> -y (roll) -> x (yaw).
  EXPECT_TRUE(
      (rotationFromRpy(kPi / 2, 0, kPi / 2) * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(Pose, PlanarPoseAndPoseFromXyzRpyAgree) {
  EXPECT_TRUE(planarPose(1, 2, 0.7).isApprox(poseFromXyzRpy(1, 2, 0, 0, 0, 0.7), 1e-12));
}

TEST(Pose, ComposeRigidIsTheIsometryProduct) {
  Rng rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    auto random = [&] {
      return poseFromXyzRpy(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi),
                            rng.uniform(-kPi / 2, kPi / 2), rng.uniform(-kPi, kPi));
    };
    const Eigen::Isometry3d a = random();
    const Eigen::Isometry3d b = random();
    Eigen::Isometry3d out;
    out.matrix().setConstant(std::nan(""));  // every coefficient must be written
    composeRigid(a, b, out);
    EXPECT_TRUE(out.matrix().isApprox((a * b).matrix(), 1e-12)) << trial;
    EXPECT_EQ(out.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(7 * 2 * kPi + 0.25), 0.25, 1e-9);
}

}  // namespace
}  // namespace asymov::geometry
