#include "tests/support/tiny_sequence.h"
#include "core/sceneflow/scene_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/synth/renderer.h"

namespace triact {
namespace {

using test::idealRig;

synth::Primitive texturedBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, unsigned seed) {
  synth::Primitive p;
  p.shape = synth::Shape::kBox;
  p.center = centre;
  p.size = half;
  p.material.texture = synth::Texture::kNoise;
  p.material.amplitude = 0.3f;
  p.material.scale = 25.0f;
  p.material.seed = seed;
  return p;
}

// The textured wall at 3.5 m that every scene here has behind it.
synth::Primitive wall() { return texturedBox({0, 0, 3500}, {3000, 3000, 10}, 1); }

// The three cameras' images of a scene (no noise).
std::array<cv::Mat, 3> render(const Rig& rig, const std::vector<synth::Primitive>& scene) {
  std::array<cv::Mat, 3> images;
  for (int c = 0; c < 3; ++c) {
    const synth::CameraRenderer r(rig.cam(c));
    synth::RenderBuffers b = r.clearBuffers();
    r.render(scene, synth::Lighting{}, &b);
    cv::Mat grey = b.radiance * 255.0;
    grey.convertTo(images[c], CV_8U);
  }
  return images;
}

TEST(SceneFlow, ObjectMovingAtAKnownSpeedHasThatVelocity) {
  const Rig rig = idealRig();
  SceneFlow flow(rig, SceneFlowOptions{});
  const Eigen::Vector3d speed(250.0, -100.0, 0.0);  // mm/s, lateral: about 6 px per frame
  const double dt = 71.0;
  SceneFlowFrame last;
  for (int f = 0; f < 3; ++f) {
    const Eigen::Vector3d centre = Eigen::Vector3d(-150.0, 40.0, 2600.0) + speed * (f * dt / 1000.0);
    last = flow.process(f, f * dt, render(rig, {wall(), texturedBox(centre, {100, 80, 40}, 2)}));
  }
  ASSERT_TRUE(last.has_velocity);
  ASSERT_GE(last.objects.size(), 1u);
  // The box is the largest moving object; its velocity is the box's (DIS's ultrafast preset
  // is known to come out some 15 % short).
  const SceneObject& box = last.objects.front();
  EXPECT_NEAR(box.velocity.x(), speed.x(), 0.2 * speed.norm());
  EXPECT_NEAR(box.velocity.y(), speed.y(), 0.2 * speed.norm());
  EXPECT_EQ(box.velocity.z(), 0.0f);  // not computed along depth
  const Eigen::Vector3d expected = Eigen::Vector3d(-150.0, 40.0, 2600.0) + speed * (2 * dt / 1000.0);
  EXPECT_LT((box.ellipsoid.center.head<2>() - expected.head<2>()).norm(), 30.0);
  EXPECT_NEAR(box.ellipsoid.center.z(), 2600.0, 60.0);
  // The wall stays still.
  int wall_moving = 0, wall_points = 0;
  for (const auto& p : last.points)
    if (p.depth > 3300.0) {
      ++wall_points;
      wall_moving += p.moving;
    }
  EXPECT_GT(wall_points, 1000);
  EXPECT_LT(wall_moving, 0.01 * wall_points);
}

// The depth step: a box moving towards the camera (and sideways, so that it moves in cam0's
// image) by 30 mm per frame. Its points' median depth step is -30 mm give or take the stereo's
// pixel locking (+-20 mm a frame at 2.5 m), which does not add up over frames: the sum of the
// medians follows the box. The wall's is 0.
TEST(SceneFlow, PointsKnowHowFarTheirDepthChangedAlongTheFlow) {
  const Rig rig = idealRig();
  SceneFlow flow(rig, SceneFlowOptions{});
  const Eigen::Vector3d step(15.0, 0.0, -30.0);  // mm per frame
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  double sum = 0.0;
  const int frames = 7;
  for (int f = 0; f < frames; ++f) {
    const SceneFlowFrame sf = flow.process(
        f, f * 71.0, render(rig, {wall(), texturedBox(Eigen::Vector3d(0, 0, 2600) + f * step, {120, 100, 40}, 2)}));
    std::vector<float> box, still;
    for (const auto& p : sf.points) {
      if (!std::isfinite(p.depth_step)) continue;
      (p.depth < 3000.0f ? box : still).push_back(p.depth_step);
    }
    if (f == 0) {
      EXPECT_TRUE(box.empty() && still.empty());  // no previous frame
      continue;
    }
    ASSERT_GT(box.size(), 200u);
    ASSERT_GT(still.size(), 1000u);
    EXPECT_NEAR(median(box), step.z(), 25.0) << "frame " << f;
    EXPECT_NEAR(median(still), 0.0, 3.0) << "frame " << f;
    sum += median(box);
  }
  EXPECT_NEAR(sum, (frames - 1) * step.z(), 15.0);
  // After reset() there are no previous depths.
  flow.reset();
  const SceneFlowFrame first = flow.process(frames, frames * 71.0, render(rig, {wall()}));
  for (const auto& p : first.points) ASSERT_FALSE(std::isfinite(p.depth_step));
}

// The image change tells a surface that moves from a still one, whatever the flow says
// there: with the sensor's noise (2.5 grey levels), the wall's points see about the noise,
// the moving box's far more. The first frame has nothing to compare with.
TEST(SceneFlow, ImageChangeTellsAMovingSurfaceFromAStillOne) {
  const Rig rig = idealRig();
  SceneFlow flow(rig, SceneFlowOptions{});
  const Eigen::Vector3d speed(250.0, -100.0, 0.0);  // mm/s: about 6 px per frame
  cv::RNG rng(5);
  for (int f = 0; f < 3; ++f) {
    const Eigen::Vector3d centre = Eigen::Vector3d(-150.0, 40.0, 2600.0) + speed * (f * 71.0 / 1000.0);
    std::array<cv::Mat, 3> images = render(rig, {wall(), texturedBox(centre, {100, 80, 40}, 2)});
    for (auto& image : images) test::addNoise(image, rng, 2.5);
    const SceneFlowFrame sf = flow.process(f, f * 71.0, images);
    std::vector<float> box, still;
    for (const auto& p : sf.points) {
      if (f == 0) {
        ASSERT_FALSE(std::isfinite(p.image_change));
        continue;
      }
      (p.depth < 3000.0f ? box : still).push_back(p.image_change);
    }
    if (f == 0) continue;
    ASSERT_GT(box.size(), 200u);
    ASSERT_GT(still.size(), 1000u);
    auto share_below = [](const std::vector<float>& v, float t) {
      return static_cast<double>(std::count_if(v.begin(), v.end(), [t](float x) { return x < t; })) / v.size();
    };
    EXPECT_GT(share_below(still, 1.4f), 0.85) << "frame " << f;
    EXPECT_LT(share_below(box, 1.4f), 0.1) << "frame " << f;
  }
}

// Flow bleeds past a moving outline onto the still wall beside it; those points move, but
// their image did not change, and they form no objects: every clustered point lies on the
// box. With the filter off (cluster_min_change 0) the same scene clusters wall points, so the
// scene does bleed and the assertion can fail.
TEST(SceneFlow, PointsTheFlowBledOntoAStillWallFormNoObjects) {
  const Rig rig = idealRig();
  auto clustered = [&rig](double min_change) {
    SceneFlowOptions options;
    options.cluster_min_change = min_change;
    SceneFlow flow(rig, options);
    const Eigen::Vector3d speed(300.0, -120.0, 0.0);  // mm/s
    cv::RNG rng(7);
    std::pair<int, int> box_wall{0, 0};
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d centre = Eigen::Vector3d(-150.0, 40.0, 3300.0) + speed * (f * 71.0 / 1000.0);
      std::array<cv::Mat, 3> images = render(rig, {wall(), texturedBox(centre, {160, 120, 40}, 2)});
      for (auto& image : images) test::addNoise(image, rng, 2.5);
      const SceneFlowFrame sf = flow.process(f, f * 71.0, images);
      for (const auto& p : sf.points)
        if (p.cluster >= 0) ++(p.depth < 3400.0f ? box_wall.first : box_wall.second);
    }
    return box_wall;
  };
  const auto all = clustered(0.0);
  const auto filtered = clustered(SceneFlowOptions{}.cluster_min_change);
  ASSERT_GT(all.second, 20) << "the wall's bled points should cluster without the filter";
  // Measured: box 3380 -> 3430, wall 771 -> 109 clustered points over the 3 frames with flow.
  EXPECT_GT(filtered.first, 0.8 * all.first) << "the box keeps its points";
  EXPECT_LT(filtered.second, 0.2 * all.second) << "the wall loses most of its";
}

TEST(SceneFlow, StaticSceneGivesNoObjects) {
  const Rig rig = idealRig();
  SceneFlow flow(rig, SceneFlowOptions{});
  const auto scene = render(rig, {wall(), texturedBox({200, 100, 2500}, {150, 150, 50}, 3)});
  cv::RNG rng(9);
  for (int f = 0; f < 4; ++f) {
    std::array<cv::Mat, 3> noisy = {scene[0].clone(), scene[1].clone(), scene[2].clone()};
    for (auto& image : noisy) test::addNoise(image, rng, 2.5);  // sensor noise changes every frame
    const SceneFlowFrame r = flow.process(f, f * 71.0, noisy);
    EXPECT_EQ(r.has_velocity, f > 0);
    EXPECT_TRUE(r.objects.empty()) << "frame " << f << ": " << r.objects.size() << " objects";
  }
}

TEST(SceneFlow, NoVelocitiesAcrossALongGap) {
  const Rig rig = idealRig();
  SceneFlow flow(rig, SceneFlowOptions{});
  const auto scene = render(rig, {wall()});
  flow.process(0, 0.0, scene);
  EXPECT_TRUE(flow.process(1, 71.0, scene).has_velocity);
  EXPECT_FALSE(flow.process(9, 9 * 71.0, scene).has_velocity);  // 8 frames dropped
}

}  // namespace
}  // namespace triact
