// The tracks of a schedule (post::makeTracks): keyframe times never decrease, also where the
// arithmetic of a step's times rounds: start + (end - start) * 1 is 3.1500000000000004 for a step
// over [0.53, 3.15], after which the next step starts at 3.15 (the mirror example of
// examples/pddlstream-2d, seed 1, had such a pair: "times decrease at keyframe 11").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/world_loader.hpp"
#include "post/postprocess.hpp"
#include "solution_builder.hpp"

namespace asymov::post {
namespace {

using testing::SolutionBuilder;

std::shared_ptr<const geometry::World> testWorld() {
  static auto world = io::loadWorld(std::string(ASYMOV_SOURCE_DIR) + "/tests/post/data/two-forklifts.yaml");
  return world;
}

void expectNeverDecreasing(const Track& track) {
  for (std::size_t k = 1; k < track.times.size(); ++k)
    EXPECT_GE(track.times[k], track.times[k - 1]) << "keyframe " << k << " of " << track.times.size();
}

TEST(Tracks, TimesNeverDecreaseWhereStepsMeet) {
  // The rounding this test relies on.
  const double start = 0.53, end = 3.15, after = 6.8;
  ASSERT_GT(start + (end - start) * 1.0, end);

  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.place("forklift-1", {-4, 0, 0, 0});
  b.motion("forklift-1", {{-3, 0, 0, 0}, {-2, 0, 0, 0}});
  b.symbolic("(wait forklift-1)", "forklift-1");
  b.motion("forklift-1", {{-2, 1, 0, 0}});
  const hybrid::Solution solution = b.done();
  const std::vector<TimedStep> schedule{{0, start, end}, {1, end, end}, {2, end, after}};
  const std::vector<Track> tracks = makeTracks(*testWorld(), solution, schedule, 0.05);
  ASSERT_EQ(tracks.size(), 1u);  // forklift-1 alone moves
  const Track& track = tracks.front();
  expectNeverDecreasing(track);
  // The keyframes: 0 where it starts, the first motion's three waypoints, the symbolic step at
  // its start and end, the second motion's two; each step's ends are its scheduled times exactly.
  const std::vector<double> expected{0.0, start, (start + end) / 2, end, end, end, end, after};
  ASSERT_EQ(track.times.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    if (k == 2) {
      EXPECT_NEAR(track.times[k], expected[k], 1e-12);  // halfway along the first motion
    } else {
      EXPECT_EQ(track.times[k], expected[k]) << "keyframe " << k;
    }
  }
  EXPECT_EQ(track.configs.back(), (std::vector<double>{-2, 1, 0, 0}));
}

}  // namespace
}  // namespace asymov::post
