#include "motion/path.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::xy;

TEST(MotionPath, LengthAndArcLengthInterpolation) {
  const ConfigurationSpace space({JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)});
  const Path p({xy(0, 0), xy(3, 0), xy(3, 4)});
  EXPECT_DOUBLE_EQ(p.length(space), 7.0);
  EXPECT_EQ(p.at(space, -1.0), xy(0, 0));
  EXPECT_EQ(p.at(space, 1.5), xy(1.5, 0));
  EXPECT_EQ(p.at(space, 5.0), xy(3, 2));
  EXPECT_EQ(p.at(space, 99.0), xy(3, 4));
  EXPECT_DOUBLE_EQ(Path().length(space), 0.0);
  EXPECT_THROW(Path().at(space, 0.0), std::logic_error);
}

TEST(MotionPath, DensifiedKeepsShapeAndBoundsSteps) {
  const ConfigurationSpace space({JointSpec::real("x", 0, 10), JointSpec::angle("a")});
  Config a(2), b(2), c(2);
  a << 0, 3.0;
  b << 1, -3.0;
  c << 1, -2.0;
  const Path p({a, b, c});
  const Path d = p.densified(space, 0.1);
  EXPECT_NEAR(d.length(space), p.length(space), 1e-9);
  for (std::size_t i = 1; i < d.size(); ++i)
    EXPECT_LE(space.distance(d.waypoints()[i - 1], d.waypoints()[i]), 0.1 + 1e-12);
  EXPECT_EQ(d.front(), a);
  EXPECT_EQ(d.back(), c);
  // The angle goes the short way, through pi: no waypoint near 0.
  for (const Config& q : d.waypoints()) EXPECT_GE(std::abs(q[1]), 2.0 - 1e-12);
  EXPECT_THROW(p.densified(space, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::motion
