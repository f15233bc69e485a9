#pragma once
// The configuration space of one robot (or composed robot): an ordered list of joints, each
// contributing one or more coordinates of a Config vector, with bounds, a weighted metric and
// geodesic interpolation.
//
//   ConfigurationSpace space({JointSpec::planar("base", {0, 10}, {0, 8}, 1.0, 0.4),
//                             JointSpec::real("lift", 0.0, 1.5)});
//   Config q = space.sample(rng);          // [x, y, yaw, lift]
//   double d = space.distance(a, b);       // metres (weights convert radians to metres)
//
// Joint kinds:
//   real    one bounded coordinate (prismatic joint, revolute joint with limits)
//   angle   one SO(2) coordinate in [-pi, pi) that wraps around (continuous revolute joint)
//   planar  SE(2) = x, y (bounded) and yaw (wrapping): three coordinates
//
// The metric is the weighted Euclidean distance sqrt(sum (w_i * d_i)^2) where d_i is the plain
// difference on a real coordinate and the shortest signed arc on an angle coordinate; it is a
// true metric and interpolate() follows its geodesic, so splitting a segment never changes its
// length. Choose the weight of an angle as the largest distance of a body point from the joint
// axis: then no point of the robot moves more than sqrt(2) times the metric distance.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace asymov::motion {

using Config = Eigen::VectorXd;

enum class JointKind { kReal, kAngle, kPlanar };

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

// One joint of the space. Build with the named constructors.
struct JointSpec {
  JointKind kind = JointKind::kReal;
  std::string name;
  Interval bounds;           // real: the coordinate's range; planar: x range
  Interval yBounds;          // planar: y range
  double weight = 1.0;       // real and angle: metric weight; planar: weight of x and y
  double angleWeight = 1.0;  // planar: metric weight of yaw (metres per radian)

  static JointSpec real(std::string name, double lower, double upper, double weight = 1.0);
  static JointSpec angle(std::string name, double weight = 1.0);
  static JointSpec planar(std::string name, Interval x, Interval y, double weight = 1.0, double angleWeight = 1.0);
};

// Normalises an angle into [-pi, pi).
double wrapAngle(double a);

class ConfigurationSpace {
 public:
  // Throws std::invalid_argument on an empty joint list, an empty or inverted range, a
  // non-finite bound or a weight that is not positive.
  explicit ConfigurationSpace(std::vector<JointSpec> joints);

  const std::vector<JointSpec>& joints() const { return joints_; }
  // Number of coordinates of a Config.
  int dimension() const { return static_cast<int>(coords_.size()); }
  // "base.x", "base.y", "base.yaw", "lift", ...
  const std::string& coordinateName(int i) const { return coords_.at(i).name; }
  bool isAngle(int i) const { return coords_.at(i).angle; }
  // Bounds of coordinate i ([-pi, pi) for an angle).
  Interval coordinateBounds(int i) const;
  double coordinateWeight(int i) const { return coords_.at(i).weight; }
  // The largest distance between two configurations of the space.
  double maxExtent() const { return maxExtent_; }

  double distance(const Config& a, const Config& b) const;
  // The point at fraction t in [0, 1] of the geodesic from a to b (t = 0 gives a); writes into
  // `out` (resized if needed, no allocation when already the right size). `out` may alias a/b.
  void interpolate(const Config& a, const Config& b, double t, Config& out) const;
  Config interpolate(const Config& a, const Config& b, double t) const;

  // Uniform over the bounded box (angles uniform on the circle).
  Config sample(Rng& rng) const;
  void sample(Rng& rng, Config& out) const;
  // Uniform on the box of half-width `radius / weight_i` around q in every coordinate, clamped
  // to the bounds (angles wrapped).
  void sampleNear(Rng& rng, const Config& q, double radius, Config& out) const;
  // Each coordinate normal around q with standard deviation sigma / weight_i, clamped/wrapped.
  void sampleGaussian(Rng& rng, const Config& q, double sigma, Config& out) const;

  // Right dimension, finite, every real coordinate within its bounds (angles may be any value).
  bool satisfiesBounds(const Config& q) const;
  // Clamps real coordinates into their bounds and wraps angles into [-pi, pi).
  void enforceBounds(Config& q) const;
  // Throws std::invalid_argument naming the coordinate when q has the wrong size, a non-finite
  // value or a real coordinate out of bounds. `what` says which argument ("--from").
  void checkConfig(const Config& q, const std::string& what) const;

  // "x=1.000 y=2.000 yaw=0.500".
  std::string format(const Config& q) const;
  // Parses a configuration written as numbers separated by commas or spaces, or as
  // name=value pairs (every coordinate named exactly once). Throws std::invalid_argument.
  Config parse(const std::string& text) const;

 private:
  struct Coordinate {
    std::string name;
    bool angle = false;
    double lower = 0.0;
    double upper = 0.0;
    double weight = 1.0;
  };
  std::vector<JointSpec> joints_;
  std::vector<Coordinate> coords_;
  double maxExtent_ = 0.0;
};

}  // namespace asymov::motion
