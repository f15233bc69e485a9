#include "geometry/shape.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/pose.hpp"

namespace asymov::geometry {
namespace {

TEST(Shape, KindBounds) {
  auto b = kindBounds(Box{Eigen::Vector3d(1, 2, 3)});
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d(-0.5, -1, -1.5)));
  auto c = kindBounds(Cylinder{0.5, 2});
  EXPECT_TRUE(c.max().isApprox(Eigen::Vector3d(0.5, 0.5, 1)));
  auto s = kindBounds(Sphere{0.25});
  EXPECT_TRUE(s.sizes().isApprox(Eigen::Vector3d::Constant(0.5)));
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 2, 3}};
  mesh->triangles = {{0, 1, 2}};
  auto m = kindBounds(Mesh{mesh});
  EXPECT_TRUE(m.max().isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Shape, BoundsOfARotatedBox) {
  Shape s;
  s.kind = Box{Eigen::Vector3d(2, 1, 1)};
  s.pose = poseFromXyzRpy(1, 0, 0, 0, 0, std::numbers::pi / 2);
  auto b = shapeBounds(s);
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d(0.5, -1, -0.5), 1e-12));
  EXPECT_TRUE(b.max().isApprox(Eigen::Vector3d(1.5, 1, 0.5), 1e-12));
}

TEST(Shape, ValidateRejectsBadSizesAndMeshes) {
  Shape s;
  s.kind = Box{Eigen::Vector3d(1, 0, 1)};
  EXPECT_THROW(validateShape(s, "s"), std::invalid_argument);
  s.kind = Cylinder{-1, 1};
  EXPECT_THROW(validateShape(s, "s"), std::invalid_argument);
  s.kind = Sphere{0};
  EXPECT_THROW(validateShape(s, "s"), std::invalid_argument);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}};
  mesh->triangles = {{0, 1, 2}};
  s.kind = Mesh{mesh};
  EXPECT_THROW(validateShape(s, "s"), std::invalid_argument);
  s.kind = Mesh{};
  EXPECT_THROW(validateShape(s, "s"), std::invalid_argument);
  s.kind = Sphere{1};
  EXPECT_NO_THROW(validateShape(s, "s"));
  EXPECT_STREQ(kindName(s.kind), "sphere");
}

}  // namespace
}  // namespace asymov::geometry
