#include "core/tracking/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

#include "tests/support/tiny_sequence.h"

namespace triact {
namespace {

using test::idealRig;

constexpr double kFrameMs = 71.4;

SceneFlowFrame frameWithObjects(int frame, const std::vector<Eigen::Vector3d>& centres) {
  SceneFlowFrame f;
  f.frame = frame;
  f.time_ms = kFrameMs * frame;
  f.has_velocity = true;
  for (const auto& c : centres) {
    SceneObject o;
    o.ellipsoid.center = c;
    o.ellipsoid.axes = Eigen::Vector3d(60, 40, 30);
    f.objects.push_back(o);
  }
  return f;
}

// A grid of moving points 4 mm apart, `columns` along x and `rows` along y from `corner`
// (row by row), all with one velocity, depth step and image change.
void addMovingGrid(SceneFlowFrame& sf, const Eigen::Vector3d& corner, int columns, int rows,
                   const Eigen::Vector3f& velocity, float depth_step, float image_change) {
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < columns; ++k) {
      ScenePoint s;
      s.world = (corner + Eigen::Vector3d(4.0 * k, 4.0 * i, 0.0)).cast<float>();
      s.depth = s.world.z();
      s.velocity = velocity;
      s.depth_step = depth_step;
      s.image_change = image_change;
      s.moving = true;
      sf.points.push_back(s);
    }
}

TEST(Tracker, ClustersStartTracksAndAStaticTrackIsDeletedAfterFiveSteps) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}, {400, 0, 2500}}), images);
  ASSERT_EQ(f.born.size(), 2u);
  // Nothing moves: uniform images, no moving points. Deleted after more than 5 static steps.
  int deleted_at = -1;
  for (int step = 1; step <= 8 && deleted_at < 0; ++step) {
    f = tracker.step(frameWithObjects(step, {}), images);
    if (!f.deleted.empty()) deleted_at = step;
  }
  EXPECT_EQ(deleted_at, 6);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, DuplicatesMergeAndExplainedClustersStartNoTrack) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}}), images);
  ASSERT_EQ(f.born.size(), 1u);
  f = tracker.step(frameWithObjects(1, {{20, 10, 2500}}), images);  // the same object again
  EXPECT_TRUE(f.born.empty());
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

// A point of stage 1 at world point p of the ideal rig (world = cam0: y down, z depth), which
// moved by `step` since the previous frame. As stage 1 gives them: its velocity is the lateral
// part of the step (x, y in this rig), its depth step the part along z.
ScenePoint pointAt(const Eigen::Vector3d& p, const Eigen::Vector3d& step = Eigen::Vector3d::Zero(),
                   bool moving = true) {
  static const Rig rig = idealRig();
  ScenePoint s;
  s.world = p.cast<float>();
  const Eigen::Vector2d pixel = rig.cam(0).project(p);
  s.pixel = cv::Point2f(static_cast<float>(pixel.x()), static_cast<float>(pixel.y()));
  s.velocity = (Eigen::Vector3d(step.x(), step.y(), 0.0) * (1000.0 / kFrameMs)).cast<float>();
  s.depth = static_cast<float>(p.z());
  s.depth_step = static_cast<float>(step.z());
  s.moving = moving;
  return s;
}

// Moving points on a synthetic arm in the ideal rig: a forearm from the elbow down to the
// wrist, then a denser hand below it. `step`: how far the arm moved since the last frame (the
// points' scene flow).
void addArm(SceneFlowFrame& f, const Eigen::Vector3d& wrist, const Eigen::Vector3d& step = Eigen::Vector3d::Zero(),
            bool moving = true) {
  auto add = [&](const Eigen::Vector3d& p) { f.points.push_back(pointAt(p, step, moving)); };
  for (int i = 0; i < 40; ++i)  // forearm: 260 mm up from the wrist, 30 mm thick
    for (int k = 0; k < 3; ++k) add(wrist + Eigen::Vector3d(-15.0 + 15.0 * k, -260.0 + 6.5 * i, 0.0));
  for (int i = 0; i < 30; ++i)  // hand: 150 mm down from the wrist, 60 mm wide
    for (int k = 0; k < 5; ++k) add(wrist + Eigen::Vector3d(-30.0 + 15.0 * k, 5.0 + 5.0 * i, 0.0));
}

// The seed is the wrist (the point hand.csv reports): the first frame's estimate is the seed,
// and the hand's track (its palm) lies wrist_offset_mm below it, down the arm as assumed.
TEST(Tracker, HandHasATrackFromTheFirstFrameAtTheSeedPoint) {
  const TrackerOptions o;
  Tracker tracker(idealRig(), o);
  const Eigen::Vector3d seed(100, 0, 2500);
  tracker.setHandSeed(seed);
  const TrackerFrame f = tracker.step(frameWithObjects(0, {}), test::uniformImages(128));
  ASSERT_GE(f.hand_track, 0);
  ASSERT_EQ(f.tracks.size(), 1u);
  ASSERT_TRUE(f.hand.has_value());
  EXPECT_NEAR((*f.hand - seed).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.tracks[0].ellipsoid.center - (seed + Eigen::Vector3d(0, o.wrist_offset_mm, 0))).norm(), 0.0, 1e-9);
}

TEST(Tracker, HandFollowsTheEndOfTheArmAndNotTheForearm) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const Eigen::Vector3d wrist(0, 0, 2500);
  // Seeded at the wrist, 75 mm from the palm (the hand's middle is 80 mm below the wrist).
  tracker.setHandSeed(wrist);
  const auto images = test::uniformImages(128);
  TrackerFrame f;
  Eigen::Vector3d w = wrist;
  const Eigen::Vector3d motion(12.0, 4.0, 0.0);  // the arm moves by 12.6 mm per step
  for (int step = 0; step < 12; ++step) {
    SceneFlowFrame sf = frameWithObjects(step, {});
    addArm(sf, w, motion);
    f = tracker.step(sf, images);
    w += motion;
  }
  w -= motion;
  ASSERT_TRUE(f.hand.has_value());
  // The wrist estimate is near the true wrist, not up the forearm (the plain centroid of the
  // arm's points lies 60 mm up the arm, the forearm's middle 130 mm).
  EXPECT_LT((*f.hand - w).norm(), 30.0) << f.hand->transpose();
  EXPECT_FALSE(f.hand_reinitialised);
}

// A tracker with options `o` over steps + 1 frames of the synthetic arm moving by `motion` per
// frame, seeded at its wrist; `extra(frame, wrist)` may add points to each frame. Returns the
// wrist estimates of the first and of the last frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> followArm(
    const TrackerOptions& o, const Eigen::Vector3d& motion, int steps,
    const std::function<void(SceneFlowFrame&, const Eigen::Vector3d&)>& extra = nullptr) {
  Tracker tracker(idealRig(), o);
  const Eigen::Vector3d wrist(0, 0, 2500);
  tracker.setHandSeed(wrist);
  const auto images = test::uniformImages(128);
  Eigen::Vector3d w = wrist, first = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
  for (int step = 0; step <= steps; ++step) {
    SceneFlowFrame sf = frameWithObjects(step, {});
    addArm(sf, w, motion);
    if (extra) extra(sf, w);
    const TrackerFrame f = tracker.step(sf, images);
    EXPECT_TRUE(f.hand.has_value()) << "step " << step;
    if (!f.hand) break;
    if (step == 0) first = *f.hand;
    last = *f.hand;
    w += motion;
  }
  return {first, last};
}

// Flow bleeds past a moving outline onto the still surface beside it (a workpiece the hand
// works at): stage 1 marks those points moving, but cam0's image did not change there. A
// dense patch of them next to the hand says that the hand moves, not where it is: the hand
// stays on its own points. Taken for the hand's (halo_change 0), they pull it off.
TEST(Tracker, PointsOfAStillSurfaceNextToTheHandDoNotPullIt) {
  const Eigen::Vector3d motion(6.0, 2.0, 0.0);
  auto halo = [](SceneFlowFrame& sf, const Eigen::Vector3d& w) {
    // 95-131 mm beside the palm, 30 mm nearer to cam0
    addMovingGrid(sf, w + Eigen::Vector3d(95.0, 45.0, -30.0), 10, 16, Eigen::Vector3f(80.0f, 30.0f, 0.0f), 0.0f, 0.6f);
  };
  double error[2];
  for (const bool discount : {true, false}) {
    TrackerOptions o;
    if (!discount) o.hand_halo_change = 0.0;
    const auto [first, last] = followArm(o, motion, 12, halo);
    (void)first;
    error[discount] = (last - 12 * motion - Eigen::Vector3d(0, 0, 2500)).norm();
  }
  EXPECT_LT(error[true], 20.0) << "the hand left its own points";
  EXPECT_GT(error[false], 60.0) << "the still surface's points do not pull (is the test still one?)";
}

// A body beside the hand that moves otherwise (the torso leaning back while the hand reaches
// out) has moving points of its own, denser than the hand's: with the velocity weights the
// palm stays on the points that move with it; without them they pull it off.
TEST(Tracker, PointsMovingOtherwiseThanTheHandDoNotPullIt) {
  const Eigen::Vector3d wrist(0, 0, 2500), motion(30.0, 0.0, 0.0);  // 420 mm/s
  const auto images = test::uniformImages(128);
  double error[2];
  for (const bool weighted : {true, false}) {
    TrackerOptions o;
    o.hand_velocity_sigma_mm_s = weighted ? 150.0 : 0.0;
    Tracker tracker(idealRig(), o);
    tracker.setHandSeed(wrist);
    Eigen::Vector3d w = wrist;
    TrackerFrame f;
    for (int step = 0; step <= 12; ++step) {
      SceneFlowFrame sf = frameWithObjects(step, {});
      addArm(sf, w, motion);
      // 45-105 mm beside the hand (which is 60 mm wide), 20 mm nearer to cam0, moving at 400
      // mm/s the other way (a real motion: image change 3)
      addMovingGrid(sf, w + Eigen::Vector3d(45.0, 50.0, -20.0), 16, 16, Eigen::Vector3f(-400.0f, 0.0f, 0.0f), 0.0f,
                    3.0f);
      f = tracker.step(sf, images);
      w += motion;
    }
    w -= motion;
    const auto hand =
        std::find_if(f.tracks.begin(), f.tracks.end(), [&](const Track& t) { return t.id == f.hand_track; });
    ASSERT_NE(hand, f.tracks.end());
    // the palm: the hand's middle, 80 mm below the wrist
    error[weighted] = (hand->ellipsoid.center - (w + Eigen::Vector3d(0.0, 80.0, 0.0))).norm();
  }
  EXPECT_LT(error[true], 30.0) << "the palm left the hand's points; without weights " << error[false];
  EXPECT_GT(error[false], error[true] + 20.0)
      << "the other body's points do not pull (is the test still one?) " << error[true];
}

// Stage 1's flow (from a coarse pyramid level) may see a fast hand hardly move; the hand's own
// flow, at full resolution, sees the arm's texture move and the hand follows it. Here stage 1
// says every point holds still: without the hand's own flow the hand stays where it was.
TEST(Tracker, TheHandsOwnFlowMovesItWhereStageOnesFlowDoesNot) {
  const Rig rig = idealRig();
  const Eigen::Vector3d wrist(0, 0, 2500), motion(12.5, 0.0, 0.0);  // 4 px per frame at 2.5 m
  cv::Mat texture(150, 44, CV_8U);
  cv::RNG rng(7);
  rng.fill(texture, cv::RNG::UNIFORM, 40, 220);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  double error[2];
  for (const bool own_flow : {true, false}) {
    TrackerOptions o;
    o.hand_fine_flow = own_flow;
    Tracker tracker(rig, o);
    tracker.setHandSeed(wrist);
    Eigen::Vector3d w = wrist;
    TrackerFrame f;
    for (int step = 0; step <= 10; ++step) {
      // cam0 sees the arm textured, from 95 px up the forearm to 55 px down the hand
      auto images = test::uniformImages(128);
      const Eigen::Vector2d px = rig.cam(0).project(w);
      const cv::Rect arm(cvRound(px.x()) - texture.cols / 2, cvRound(px.y()) - 95, texture.cols, texture.rows);
      texture.copyTo(images[0](arm));
      SceneFlowFrame sf = frameWithObjects(step, {});
      addArm(sf, w, Eigen::Vector3d::Zero(), false);
      f = tracker.step(sf, images);
      w += motion;
    }
    w -= motion;
    ASSERT_TRUE(f.hand.has_value());
    error[own_flow] = (*f.hand - w).norm();
  }
  EXPECT_LT(error[true], 25.0) << "the hand did not follow its own flow";
  EXPECT_GT(error[false], 100.0) << "without its own flow the hand moved (is the test still one?)";
}

// An untextured hand has no points of its own, only those its flow bled onto around it: then
// they count, and the hand is seen and moves with them (not hidden, later re-initialised).
TEST(Tracker, AHandWithOnlyHaloPointsAroundItIsStillSeen) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const Eigen::Vector3d start(0, 0, 2500), motion(8.0, 0.0, 0.0);
  tracker.setHandSeed(start);
  const auto images = test::uniformImages(128);
  TrackerFrame f;
  for (int step = 0; step < 6; ++step) {
    SceneFlowFrame sf = frameWithObjects(step, {});
    addMovingGrid(sf, start + step * motion + Eigen::Vector3d(-20.0, -20.0, 0.0), 10, 10,
                  (motion * (1000.0 / kFrameMs)).cast<float>(), 0.0f, 0.5f);
    f = tracker.step(sf, images);
  }
  ASSERT_GE(f.hand_track, 0);
  const auto hand =
      std::find_if(f.tracks.begin(), f.tracks.end(), [&](const Track& t) { return t.id == f.hand_track; });
  ASSERT_NE(hand, f.tracks.end());
  EXPECT_TRUE(hand->observed) << "the hand counts as hidden";
  EXPECT_NEAR(hand->ellipsoid.center.x(), 5 * motion.x(), 10.0);
}

// With no mean-shift correction at all, the hand follows its points' scene flow alone, and
// without the flow it stays where it was.
TEST(Tracker, HandMovesWithTheSceneFlowOfItsPoints) {
  const Eigen::Vector3d motion(10.0, -5.0, 0.0);
  for (const bool flow : {true, false}) {
    TrackerOptions o;
    o.hand_flow = flow;
    o.hand_shift_gain = 0.0;
    const auto [first, last] = followArm(o, motion, 10);
    // The arm moved 112 mm. Without the flow the palm stays; its wrist estimate turns a little
    // with the hand's axis, which it takes from whatever points are still under it.
    const Eigen::Vector3d expected = flow ? Eigen::Vector3d(10.0 * motion) : Eigen::Vector3d::Zero();
    EXPECT_LT((last - first - expected).norm(), flow ? 2.0 : 20.0) << "flow " << flow << ": " << (last - first).transpose();
  }
  // With hand_flow_gain 1.5 (against a flow that reads a fast hand short), the palm runs ahead
  // of these points, which move exactly with the arm, along it (the mean shift, off here,
  // brings it back).
  TrackerOptions o;
  o.hand_shift_gain = 0.0;
  o.hand_flow_gain = 1.5;
  const auto [first, last] = followArm(o, motion, 10);
  const Eigen::Vector3d moved = last - first;
  EXPECT_NEAR(moved.norm() / (10.0 * motion.norm()), 1.5, 0.05) << moved.transpose();
  EXPECT_GT(moved.normalized().dot(motion.normalized()), 0.999) << moved.transpose();
}

// The same along depth, where the points have no velocity but a depth step: the palm moves
// by their median depth step; without the depth flow it stays at its depth.
TEST(Tracker, HandMovesInDepthWithTheDepthStepsOfItsPoints) {
  const Eigen::Vector3d motion(0.0, 0.0, 25.0);
  // Points at the outline whose depth step is wrong (the stereo depth before was another
  // surface's): a mean would follow them by some 20 mm per step, the median does not.
  auto outline = [](SceneFlowFrame& sf, const Eigen::Vector3d& w) {
    for (int k = 0; k < 40; ++k) {
      ScenePoint s;
      s.world = (w + Eigen::Vector3d(-20.0 + 1.0 * k, 90.0, 0.0)).cast<float>();
      s.depth = s.world.z();
      s.depth_step = -80.0f;
      s.moving = true;
      sf.points.push_back(s);
    }
  };
  for (const bool depth_flow : {true, false}) {
    TrackerOptions o;
    o.hand_depth_flow = depth_flow;
    o.hand_shift_gain = 0.0;
    o.hand_start_radius_mm = 0.0;  // else, 90 mm behind its points, the hand's cells move it in depth
    const auto [first, last] = followArm(o, motion, 6, outline);
    EXPECT_NEAR(last.z() - first.z(), depth_flow ? 6 * motion.z() : 0.0, depth_flow ? 3.0 : 10.0)
        << "depth flow " << depth_flow;
  }
}

// Where the arm has moved off the background, the points there are the background's, far
// behind, and their depth step is the depth between: faster than any hand, it is no motion of
// the hand's. Taken for one (no speed limit), the hand jumps a metre deep in a step. And the
// palm moves at most as fast as a hand can.
TEST(Tracker, DepthStepsFasterThanAHandDoNotMoveItAndItMovesNoFasterThanOne) {
  const Eigen::Vector3d motion(4.0, 0.0, 0.0);
  auto uncovered = [](SceneFlowFrame& sf, const Eigen::Vector3d& w) {
    // 1.5 m behind the palm; a step ago the arm was in front
    addMovingGrid(sf, w + Eigen::Vector3d(-40.0, -40.0, 1500.0), 20, 20, Eigen::Vector3f(60.0f, 0.0f, 0.0f), 1500.0f,
                  5.0f);
  };
  // The depth steps of the uncovered background, 1500 mm in a step: over the depth speed limit
  // they do not move the hand, whatever its speed limit across; without either, they do.
  for (const auto& [max_speed, max_depth_speed] : {std::pair{3000.0, 1500.0}, {1e5, 1500.0}, {1e5, 1e5}}) {
    TrackerOptions o;
    o.hand_max_speed_mm_s = max_speed;
    o.hand_max_depth_speed_mm_s = max_depth_speed;
    o.hand_max_recede_speed_mm_s = max_depth_speed;  // (deeper steps have a limit of their own)
    const auto [first, last] = followArm(o, motion, 6, uncovered);
    if (max_depth_speed < 1e4)
      EXPECT_NEAR(last.z(), first.z(), 20.0) << "the uncovered background moved the hand at " << max_speed;
    else
      EXPECT_GT(last.z() - first.z(), 500.0)
          << "no speed limit, and the background did not move it (is the test still one?)";
  }
  // An arm moving 25 mm a step, a hand allowed 7.1 mm (100 mm/s): it lags, a step at a time.
  TrackerOptions slow;
  slow.hand_max_speed_mm_s = 100.0;
  const auto [first, last] = followArm(slow, Eigen::Vector3d(25.0, 0.0, 0.0), 6);
  EXPECT_LE((last - first).norm(), 6 * 100.0 * kFrameMs / 1000.0 + 1.0);
  EXPECT_GT((last - first).norm(), 6 * 5.0);
}

// A hand raised or drawn back uncovers a surface not far behind it (the torso), whose depth
// steps are slower than hand_max_depth_speed_mm_s: with hand_max_recede_speed_mm_s under them
// they do not move the hand deeper; a surface coming nearer as fast still moves it.
TEST(Tracker, DepthStepsAwayFasterThanTheRecedeLimitDoNotMoveTheHand) {
  const Eigen::Vector3d motion(4.0, 0.0, 0.0);
  const double step_mm = 150.0;  // 2.1 m/s: under the 3 m/s of hand_max_depth_speed_mm_s
  for (const double sign : {1.0, -1.0}) {
    auto surface = [&](SceneFlowFrame& sf, const Eigen::Vector3d& w) {
      addMovingGrid(sf, w + Eigen::Vector3d(-40.0, -40.0, sign * step_mm), 20, 20, Eigen::Vector3f(60.0f, 0.0f, 0.0f),
                    static_cast<float>(sign * step_mm), 5.0f);
    };
    for (const double recede : {1500.0, 3000.0}) {
      TrackerOptions o;
      o.hand_max_recede_speed_mm_s = recede;
      const auto [first, last] = followArm(o, motion, 6, surface);
      const double moved = last.z() - first.z();
      // Taken for the hand's, the surface's step moves it onto the surface (then its points lie
      // behind the kernel's reach).
      if (sign > 0 && recede < 2000.0)
        EXPECT_NEAR(moved, 0.0, 20.0) << "the uncovered surface moved the hand deeper";
      else
        EXPECT_NEAR(sign * moved, step_mm, 20.0) << "the surface did not move the hand (sign " << sign << ", limit "
                                                 << recede << "): is the test still one?";
    }
  }
}

// The synthetic arm of addArm with its wrist 75 mm above `palm`, mirrored about the palm: the
// hand's points lie about the same place, the forearm below it instead of above.
void addArmReversed(SceneFlowFrame& f, const Eigen::Vector3d& palm) {
  SceneFlowFrame upright;
  addArm(upright, palm - Eigen::Vector3d(0, 75, 0));
  for (ScenePoint p : upright.points) {
    p.world = (2.0 * palm - p.world.cast<double>()).cast<float>();
    f.points.push_back(p);
  }
}

// A frame whose points make the hand's axis point the other way does not turn the wrist
// estimate round; only as many such frames in a row as hand_axis_flip_steps do. With the
// measured axis alone (rate 1, one step) a single frame does.
TEST(Tracker, OneFrameOfAReversedAxisDoesNotTurnTheHandRound) {
  for (const bool smoothed : {true, false}) {
    TrackerOptions o;
    o.hand_shift_gain = 0.0;  // the palm stays where it is seeded: only the axis changes
    o.hand_tip_mm = 0.0;      // (the hand's distal end would move it too)
    o.hand_flow = false;
    o.hand_axis_prior = -1.0;  // the arm's points alone sign the axis
    if (!smoothed) o.hand_axis_rate = 1.0, o.hand_axis_flip_steps = 1;
    Tracker tracker(idealRig(), o);
    const Eigen::Vector3d wrist(0, 0, 2500), palm = wrist + Eigen::Vector3d(0, 75, 0);
    tracker.setHandSeed(wrist);
    const auto images = test::uniformImages(128);
    TrackerFrame f;
    for (int step = 0; step < 4; ++step) {
      SceneFlowFrame sf = frameWithObjects(step, {});
      addArm(sf, wrist);
      f = tracker.step(sf, images);
    }
    ASSERT_TRUE(f.hand.has_value());
    EXPECT_LT((*f.hand - wrist).norm(), 20.0) << "upright, smoothed " << smoothed;
    // One frame in which the hand's points lie the other way round about the palm.
    SceneFlowFrame flipped = frameWithObjects(4, {});
    addArmReversed(flipped, palm);
    f = tracker.step(flipped, images);
    const double towards_old = (*f.hand - palm).dot(wrist - palm) / 75.0;
    if (smoothed) EXPECT_GT(towards_old, 0.9) << "one reversed frame turned the axis round";
    else EXPECT_LT(towards_old, -0.9) << "the measurement alone follows the reversed frame";
    if (!smoothed) continue;
    // Reversed for hand_axis_flip_steps frames in a row: the axis turns round.
    for (int step = 5; step < 4 + o.hand_axis_flip_steps; ++step) {
      SceneFlowFrame sf = frameWithObjects(step, {});
      addArmReversed(sf, palm);
      f = tracker.step(sf, images);
    }
    EXPECT_LT((*f.hand - palm).dot(wrist - palm) / 75.0, -0.9) << "a lasting reversal is taken";
  }
}

// The arm's points lie below the palm (as when the torso or the other arm moves below the
// hand): they alone turn the axis round after hand_axis_flip_steps frames, and the wrist
// estimate goes down below the palm. The wrist lies up the arm (hand_axis_prior), so by
// default it stays above the palm; an arm lying level is signed by its points whatever the
// prior.
TEST(Tracker, TheWristStaysUpTheArmWhenTheArmsPointsLieBelowThePalm) {
  const Eigen::Vector3d wrist(0, 0, 2500), palm = wrist + Eigen::Vector3d(0, 75, 0);
  // How far the last wrist estimate lies towards `side` of the palm, after `frames` frames
  // of `arm`, as a fraction of the wrist offset.
  auto towards = [&](double prior, const std::function<void(SceneFlowFrame&)>& arm, const Eigen::Vector3d& side) {
    TrackerOptions o;
    o.hand_shift_gain = 0.0;  // the palm stays where it is seeded: only the axis changes
    o.hand_tip_mm = 0.0;      // (the hand's distal end would move it too)
    o.hand_flow = false;
    o.hand_axis_prior = prior;
    Tracker tracker(idealRig(), o);
    tracker.setHandSeed(wrist);
    const auto images = test::uniformImages(128);
    TrackerFrame f;
    for (int step = 0; step < 3 * o.hand_axis_flip_steps; ++step) {
      SceneFlowFrame sf = frameWithObjects(step, {});
      arm(sf);
      f = tracker.step(sf, images);
    }
    EXPECT_TRUE(f.hand.has_value());
    return f.hand ? (*f.hand - palm).dot(side.normalized()) / o.wrist_offset_mm : 0.0;
  };
  const Eigen::Vector3d up(0, -1, 0);
  auto below = [&](SceneFlowFrame& sf) { addArmReversed(sf, palm); };
  EXPECT_LT(towards(-1.0, below, up), -0.9) << "without the prior, the arm's points turn the axis down";
  EXPECT_GT(towards(0.2, below, up), 0.9) << "with it, the wrist stays up the arm";
  // Level: the arm along x, to the right of the palm. Turned by 90 degrees about the depth
  // axis, the upright arm's points lie to the right (+x) of the palm.
  auto level = [&](SceneFlowFrame& sf) {
    SceneFlowFrame upright;
    addArm(upright, wrist);
    for (ScenePoint p : upright.points) {
      const Eigen::Vector3d d = p.world.cast<double>() - palm;
      p.world = (palm + Eigen::Vector3d(-d.y(), d.x(), d.z())).cast<float>();
      sf.points.push_back(p);
    }
  };
  const Eigen::Vector3d right(1, 0, 0);
  EXPECT_GT(towards(0.2, level, right), 0.9) << "a level arm is signed by its points";
  EXPECT_GT(towards(-1.0, level, right), 0.9);
}

TEST(Tracker, HandHoldsStillWithoutPointsAndIsReinitialisedFromAMovingTrackNearIt) {
  TrackerOptions o;
  o.max_hand_hidden_steps = 2;
  Tracker tracker(idealRig(), o);
  tracker.setHandSeed(Eigen::Vector3d(410, 0, 2500));
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}, {400, 0, 2500}}), images);
  ASSERT_GE(f.hand_track, 0);
  const int hand_id = f.hand_track;
  EXPECT_FALSE(f.hand_reinitialised);
  ASSERT_TRUE(f.hand.has_value());
  EXPECT_NEAR((*f.hand - Eigen::Vector3d(400, 0, 2500)).norm(), o.wrist_offset_mm, 1e-6);
  // No points: the hand stays where it was, and is not deleted for standing still.
  for (int step = 1; step <= 3; ++step) {
    f = tracker.step(frameWithObjects(step, {}), images);
    EXPECT_EQ(f.hand_track, hand_id);
    EXPECT_FALSE(f.hand_reinitialised);
  }
  // Hidden for more than 2 steps: a new object 210 mm away takes the hand over; one 700 mm
  // away does not.
  f = tracker.step(frameWithObjects(4, {{600, 60, 2500}, {-300, 0, 2500}}), images);
  ASSERT_GE(f.hand_track, 0);
  EXPECT_NE(f.hand_track, hand_id);
  EXPECT_TRUE(f.hand_reinitialised);
  for (const auto& t : f.tracks) {
    EXPECT_NE(t.id, hand_id);
    if (t.id == f.hand_track) {
      EXPECT_NEAR(t.ellipsoid.center.x(), 600.0, 1e-9);
    }
  }
}

// Stage 3 may find the hand on another track (see PipelineOptions::hand_handover_steps): the
// hand is that track from the next step on, recorded as a re-initialisation there; the old
// hand's track stays as an ordinary track. Not a track within handover_min_distance_mm of
// the palm (a piece of the same arm), and a track that no longer exists changes nothing.
TEST(Tracker, TheHandIsHandedOverToAnotherTrackOnRequest) {
  const TrackerOptions o;
  ASSERT_EQ(o.handover_min_distance_mm, 200.0);
  Tracker tracker(idealRig(), o);
  tracker.setHandSeed(Eigen::Vector3d(410, 0, 2500));
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}, {400, 0, 2500}, {580, 0, 2500}}), images);
  const int hand_id = f.hand_track;
  ASSERT_GE(hand_id, 0);
  int other = -1, near = -1;
  for (const auto& t : f.tracks) {
    if (t.id == hand_id) continue;
    (t.ellipsoid.center.x() < 100.0 ? other : near) = t.id;
  }
  ASSERT_GE(other, 0);
  ASSERT_GE(near, 0);
  tracker.handOver(near);  // 180 mm from the palm
  f = tracker.step(frameWithObjects(1, {}), images);
  EXPECT_EQ(f.hand_track, hand_id);
  EXPECT_FALSE(f.hand_reinitialised);
  tracker.handOver(other);  // 400 mm from it
  f = tracker.step(frameWithObjects(2, {}), images);
  EXPECT_EQ(f.hand_track, other);
  EXPECT_TRUE(f.hand_reinitialised);
  EXPECT_EQ(f.tracks.size(), 3u);  // the old hand's track is kept
  ASSERT_TRUE(f.hand.has_value());
  EXPECT_LT((*f.hand - Eigen::Vector3d(0, 0, 2500)).norm(), 100.0);  // the wrist estimate moved with it
  // Once: the next step reports no re-initialisation; an unknown track changes nothing.
  tracker.handOver(9999);
  f = tracker.step(frameWithObjects(3, {}), images);
  EXPECT_EQ(f.hand_track, other);
  EXPECT_FALSE(f.hand_reinitialised);
}

// The hand's track in a tracker frame.
const Track& handTrack(const TrackerFrame& f) {
  for (const auto& t : f.tracks)
    if (t.id == f.hand_track) return t;
  throw std::runtime_error("no hand track");
}

// A hand re-initialised on another track starts with the axis the method assumes (up the arm,
// see hand_axis_prior), not with the lost hand's: a palm lost on the forearm had turned its axis
// round, and with that axis the hand's distal end (hand_tip_mm) drew the new palm up the arm
// again (test_12, frames 201-209: 25 -> 112 mm off).
TEST(Tracker, AHandHandedOverStartsWithItsAxisUpTheArm) {
  TrackerOptions o;
  o.hand_shift_gain = 0.0;  // the palm stays where it is seeded: only the axis changes
  o.hand_tip_mm = 0.0;
  o.hand_flow = false;
  o.hand_axis_prior = -1.0;  // the arm's points alone sign the axis (below the palm: down)
  Tracker tracker(idealRig(), o);
  const Eigen::Vector3d wrist(0, 0, 2500), palm = wrist + Eigen::Vector3d(0, 75, 0);
  tracker.setHandSeed(wrist);
  const auto images = test::uniformImages(128);
  TrackerFrame f;
  const int steps = 3 * o.hand_axis_flip_steps;
  for (int step = 0; step < steps; ++step) {
    SceneFlowFrame sf = frameWithObjects(
        step, step + 1 == steps ? std::vector<Eigen::Vector3d>{{600, 0, 2500}} : std::vector<Eigen::Vector3d>{});
    addArmReversed(sf, palm);
    f = tracker.step(sf, images);
  }
  ASSERT_TRUE(f.hand.has_value());
  EXPECT_GT((*f.hand - palm).dot(Eigen::Vector3d(0, 1, 0)) / o.wrist_offset_mm, 0.9) << "the axis turned down";
  int other = -1;
  for (const auto& t : f.tracks)
    if (t.id != f.hand_track) other = t.id;
  ASSERT_GE(other, 0);
  tracker.handOver(other);
  f = tracker.step(frameWithObjects(steps, {}), images);
  ASSERT_EQ(f.hand_track, other);
  ASSERT_TRUE(f.hand.has_value());
  const Eigen::Vector3d up_the_arm = Eigen::Vector3d(0, -1, 0.5).normalized();  // cam0's R = I
  EXPECT_GT((*f.hand - handTrack(f).ellipsoid.center).dot(up_the_arm) / o.wrist_offset_mm, 0.99);
}

// A hand that stops has no moving points of its own, and an arm swinging past 100-150 mm from
// its palm is all that moves under its kernel: the mean shift would follow it from the
// kernel's edge. With hand_start_radius_mm the hand's own cells, which still see it, hold it,
// as its mean shifts had settled on its points (hand_start_settled_mm); a hand whose shifts
// had not is not held (here: a limit no shift is under).
TEST(Tracker, AHandThatStopsIsNotTakenByAnArmSwingingPast) {
  const Eigen::Vector3d wrist(0, 0, 2500), motion(6.0, 0.0, 0.0), none = Eigen::Vector3d::Zero();
  const auto images = test::uniformImages(128);
  auto drift = [&](const TrackerOptions& o) {
    Tracker tracker(idealRig(), o);
    tracker.setHandSeed(wrist);
    Eigen::Vector3d w = wrist;
    TrackerFrame f;
    int frame = 0;
    for (; frame < 6; ++frame, w += motion) {
      SceneFlowFrame sf = frameWithObjects(frame, {});
      addArm(sf, w, motion);
      f = tracker.step(sf, images);
    }
    w -= motion;
    const Eigen::Vector3d stopped = handTrack(f).ellipsoid.center;
    for (int swing = 0; swing < 8; ++swing, ++frame) {
      SceneFlowFrame sf = frameWithObjects(frame, {});
      addArm(sf, w, none, false);
      // the other arm: 100-140 mm to the side of the palm, going down at 280 mm/s
      addMovingGrid(sf, stopped + Eigen::Vector3d(100.0, -60.0 + 20.0 * swing, 0.0), 11, 16,
                    Eigen::Vector3f(0.0f, 280.0f, 0.0f), 0.0f, 3.0f);
      f = tracker.step(sf, images);
    }
    return (handTrack(f).ellipsoid.center - stopped).norm();
  };
  TrackerOptions held, off, unsettled;
  off.hand_start_radius_mm = 0.0;
  unsettled.hand_start_settled_mm = 0.0;
  const double with_radius = drift(held), without = drift(off);
  EXPECT_LT(with_radius, 10.0) << "the stopped hand followed the other arm; without the radius " << without;
  EXPECT_GT(without, 40.0) << "the other arm does not pull (is the test still one?) " << with_radius;
  EXPECT_GT(drift(unsettled), 40.0) << "a hand whose shifts had not settled was held";
}

// A textured sleeve and less textured skin: the forearm's points are dense (260 mm up from the
// wrist at (0, 0, 2500), 3 across), the hand's lie in `columns` lines, `width` mm wide, every
// 10 mm from `gap` + 10 mm to `gap` + 150 mm below the wrist. Returns the hand's track centre
// (the palm) after 30 steps from `palm`; nothing moves, so only the mean shifts and the rules
// move it.
Eigen::Vector3d palmOnAnArmWithADenseForearm(const TrackerOptions& o, const Eigen::Vector3d& palm, int columns,
                                             double width, double gap = 0.0) {
  const Eigen::Vector3d wrist(0, 0, 2500);
  Tracker tracker(idealRig(), o);
  tracker.setHandSeed(palm - Eigen::Vector3d(0, o.wrist_offset_mm, 0));  // its wrist
  const auto images = test::uniformImages(128);
  TrackerFrame f;
  for (int step = 0; step < 30; ++step) {
    SceneFlowFrame sf = frameWithObjects(step, {});
    auto add = [&](const Eigen::Vector3d& p) { sf.points.push_back(pointAt(p)); };
    for (int i = 0; i < 60; ++i)  // forearm
      for (int k = 0; k < 3; ++k) add(wrist + Eigen::Vector3d(-20.0 + 20.0 * k, -260.0 + 4.33 * i, 0.0));
    for (int i = 0; i < 15; ++i)  // hand
      for (int k = 0; k < columns; ++k)
        add(wrist +
            Eigen::Vector3d(columns > 1 ? -width / 2 + width * k / (columns - 1) : 0.0, gap + 10.0 * (i + 1), 0.0));
    f = tracker.step(sf, images);
  }
  return handTrack(f).ellipsoid.center;
}

// Untextured skin: the hand has points only at its outlines (its middle, the palm, is 80 mm
// down). Seeded on the forearm, 60 mm up from the wrist, the palm is held there by its mean
// shift; the hand's distal end brings it back down.
TEST(Tracker, ThePalmComesBackDownFromADenseForearmTowardsTheHandsEnd) {
  const Eigen::Vector3d wrist(0, 0, 2500);
  auto palmAfter = [](const TrackerOptions& o, const Eigen::Vector3d& palm) {
    return palmOnAnArmWithADenseForearm(o, palm, 2, 60.0);
  };
  const Eigen::Vector3d on_forearm = wrist + Eigen::Vector3d(0, -60, 0), on_hand = wrist + Eigen::Vector3d(0, 80, 0);
  // The rule alone (no mean-shift correction, and the arm does not move): the palm comes down
  // to 90 mm above the 5 % quantile of the points along the axis (the 10th from the end of the
  // 192 within 250 mm of it there: the outline points 110 mm below the wrist), so 20 mm below
  // the wrist; a palm already lower is not moved up.
  TrackerOptions alone;
  alone.hand_shift_gain = 0.0;
  EXPECT_NEAR(palmAfter(alone, on_forearm).y(), 20.0, 1.0);
  EXPECT_NEAR(palmAfter(alone, on_hand).y(), 80.0, 1e-6);
  TrackerOptions off = alone;
  off.hand_tip_mm = 0.0;
  EXPECT_NEAR(palmAfter(off, on_forearm).y(), -60.0, 1e-6);
  // With the mean shift (drawn to the forearm, where it stays without the rule) it comes down
  // more than half of the way to the wrist.
  TrackerOptions shift_only;
  shift_only.hand_tip_mm = 0.0;
  const double up = palmAfter(shift_only, on_forearm).y(), down = palmAfter(TrackerOptions{}, on_forearm).y();
  EXPECT_LT(up, -60.0);
  EXPECT_GT(down, up + 40.0);
}

// A palm left on the forearm (hand_probe_mm): the hand's points, sparser than the forearm's, lie
// beyond the reach of its mean shift's mode there. Run again from down the hand's axis, the mean
// shift converges on the hand, and the palm goes there; without the probe it stays up the
// forearm. Points that begin 70 mm below the wrist, where the probe converges more than a
// hand's length (150 mm) below the palm, do not take it.
TEST(Tracker, TheProbeDownTheHandsAxisFindsTheHandBelowAPalmLeftOnTheForearm) {
  const Eigen::Vector3d on_forearm(0, -60, 2500);
  TrackerOptions probe, none;
  probe.hand_tip_mm = none.hand_tip_mm = 0.0;  // the other rule that brings it down
  none.hand_probe_mm = 0.0;
  const double with_probe = palmOnAnArmWithADenseForearm(probe, on_forearm, 5, 40.0).y();
  const double without = palmOnAnArmWithADenseForearm(none, on_forearm, 5, 40.0).y();
  EXPECT_LT(without, -40.0) << "the mean shift alone came down (is the test still one?)";
  EXPECT_GT(with_probe, 40.0) << "without the probe " << without;
  const double too_far_down = palmOnAnArmWithADenseForearm(probe, on_forearm, 5, 40.0, 60.0).y();
  EXPECT_LT(too_far_down, -40.0);
}

// The probe's way from the palm must be covered by moving points that are not halo: a line of
// points 10 mm apart covers it; with 70 mm of it empty, or only halo there, it does not.
TEST(Tracker, JoinedByPointsNeedsPointsThatAreNotHaloAllAlongTheWay) {
  const Eigen::Vector3d a(0, 0, 2500), b(0, 160, 2500);
  auto line = [&](double gap_from, double gap_to, bool halo_in_gap) {
    std::vector<Eigen::Vector3f> points;
    std::vector<char> halo;
    for (double y = 0.0; y <= 160.0; y += 10.0) {
      const bool in_gap = y >= gap_from && y <= gap_to;
      if (in_gap && !halo_in_gap) continue;
      for (double x : {-5.0, 0.0, 5.0}) {
        points.push_back(Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), 2500.0f));
        halo.push_back(in_gap);
      }
    }
    return joinedByPoints(a, b, points, halo);
  };
  EXPECT_TRUE(line(1.0, 0.0, false));      // no gap
  EXPECT_FALSE(line(50.0, 110.0, false));  // nothing within 30 mm of the middle (80 mm)
  EXPECT_FALSE(line(50.0, 110.0, true));   // only halo there
  EXPECT_TRUE(line(70.0, 90.0, false));    // a 30 mm gap: points within 20 mm of the middle
}

// A hand that stops moving holds still, observed, while its cells still see it at its depth and
// grey (the palm follows their depth), and is not re-initialised however long it holds; once
// they see something else, it is unobserved, stays where it was and counts as hidden.
TEST(Tracker, AHandHoldingStillIsObservedAndOneThatHasGoneIsNot) {
  TrackerOptions o;
  o.max_hand_hidden_steps = 2;
  Tracker tracker(idealRig(), o);
  const Eigen::Vector3d motion(10.0, 0.0, 0.0), none = Eigen::Vector3d::Zero();
  Eigen::Vector3d w(0, 0, 2500);
  tracker.setHandSeed(w);
  const auto images = test::uniformImages(128);
  TrackerFrame f;
  int frame = 0;
  // Each step's record (TrackerFrame::hand_step, `triact run --hand-trace`) tells how the palm
  // moved: from where the last step left it, to the hand track's centre.
  auto expectStep = [&](const TrackerFrame& now, const Eigen::Vector3d& before, bool found, bool held) {
    ASSERT_TRUE(now.hand_step) << "frame " << now.frame;
    const HandStep& s = *now.hand_step;
    EXPECT_EQ(s.start, before) << "frame " << now.frame;
    EXPECT_EQ(s.palm, handTrack(now).ellipsoid.center) << "frame " << now.frame;
    EXPECT_EQ(s.shift_found, found) << "frame " << now.frame;
    EXPECT_EQ(s.held_still, held) << "frame " << now.frame;
    EXPECT_FALSE(s.speed_limited);
    EXPECT_NEAR(s.axis.norm(), 1.0, 1e-9);
    EXPECT_TRUE((s.palm + o.wrist_offset_mm * s.axis).isApprox(*now.raw_hand, 1e-9)) << "frame " << now.frame;
  };
  for (; frame < 4; ++frame, w += motion) {
    SceneFlowFrame sf = frameWithObjects(frame, {});
    addArm(sf, w, motion);
    const std::optional<Eigen::Vector3d> before =
        f.hand_track >= 0 ? std::optional(handTrack(f).ellipsoid.center) : std::nullopt;
    f = tracker.step(sf, images);
    EXPECT_TRUE(handTrack(f).observed);
    if (frame == 0) {
      EXPECT_FALSE(f.hand_step) << "the hand's track was chosen in this step, it did not step as the hand";
    } else {
      expectStep(f, *before, true, false);
      EXPECT_GT(f.hand_step->near_start, o.hand_min_points);
      EXPECT_NEAR((f.hand_step->flow - motion).norm(), 0.0, 3.0) << "the scene flow's step is the arm's";
    }
  }
  w -= motion;
  const int hand_id = f.hand_track;
  const double z = handTrack(f).ellipsoid.center.z();
  // Holding still, 8 mm deeper than when it last moved; a track born 190 mm away after the
  // hidden limit and hand_rebirth_steps does not take it over.
  for (; frame < 9; ++frame) {
    SceneFlowFrame sf =
        frameWithObjects(frame, frame == 8 ? std::vector<Eigen::Vector3d>{w + Eigen::Vector3d(190, 75, 0)}
                                           : std::vector<Eigen::Vector3d>{});
    addArm(sf, w + Eigen::Vector3d(0, 0, 8), none, false);
    const Eigen::Vector3d before = handTrack(f).ellipsoid.center;
    f = tracker.step(sf, images);
    EXPECT_EQ(f.hand_track, hand_id) << "frame " << frame;
    EXPECT_TRUE(handTrack(f).observed) << "frame " << frame;
    expectStep(f, before, false, true);
    EXPECT_EQ(f.hand_step->hidden_steps, 0);
  }
  EXPECT_NEAR(handTrack(f).ellipsoid.center.z(), z + 8.0, 1.0);
  // Gone: its cells see a surface of another grey at its depth, then a wall 200 mm behind. It
  // is held where it was, unobserved, and after the hidden limit a track born near takes it over.
  const Eigen::Vector3d held = handTrack(f).ellipsoid.center;
  const auto other_grey = test::uniformImages(90);
  for (int gone = 0; gone < 3; ++gone, ++frame) {
    SceneFlowFrame sf = frameWithObjects(frame, {});
    addArm(sf, w + Eigen::Vector3d(0, 0, gone == 0 ? 8 : 200), none, false);
    f = tracker.step(sf, gone == 0 ? other_grey : images);
    EXPECT_FALSE(handTrack(f).observed) << "frame " << frame;
    EXPECT_EQ(handTrack(f).ellipsoid.center, held);
    expectStep(f, held, false, false);
    EXPECT_EQ(f.hand_step->hidden_steps, gone + 1);
  }
  f = tracker.step(frameWithObjects(frame, {w + Eigen::Vector3d(-210, 75, 0)}), images);
  EXPECT_NE(f.hand_track, hand_id);
  EXPECT_TRUE(f.hand_reinitialised);
  EXPECT_FALSE(f.hand_step) << "a re-initialised hand's track did not step as the hand";
}

// With a wrist model the hand's track is reported where the model moves the wrist (stage 3
// reads it; hand_track_corrected), the tracker itself going on from its uncorrected palm; a
// hand that has gone keeps its last observed correction, so that it stays where it was (an
// unobserved track does not move). The model here: 20 mm along cam0's x plus 3000 mm times the
// hidden-steps feature, so that the correction of a hidden hand changes every step.
std::shared_ptr<const WristModel> hiddenStepsWristModel() {
  const WristGrid grid;
  const int hidden_feature = 2 * grid.cells() + grid.nx * grid.ny + 3;  // see wristFeatures
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 600;
  Eigen::MatrixXd x(n, grid.features()), y(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < grid.features(); ++k) x(i, k) = u(rng);
    x(i, hidden_feature) = std::floor(u(rng) * 5.0) / 30.0;  // 0-4 hidden steps
    y.row(i) = Eigen::RowVector3d(20.0 + 3000.0 * x(i, hidden_feature), -10.0, 5.0);
  }
  WristForestOptions forest;
  forest.trees = 10;
  forest.active_features = 200;
  return std::make_shared<const WristModel>(WristModel::fit(grid, x, y, forest));
}

TEST(Tracker, TheHandsTrackIsMovedByTheWristModelsCorrectionAndHeldWhileItIsGone) {
  const auto model = hiddenStepsWristModel();
  TrackerOptions o;
  o.max_hand_hidden_steps = 10;
  TrackerOptions uncorrected_track = o;
  uncorrected_track.hand_track_corrected = false;
  Tracker plain(idealRig(), o), corrected(idealRig(), o), unmoved(idealRig(), uncorrected_track);
  corrected.setWristModel(model);
  unmoved.setWristModel(model);
  const Eigen::Vector3d motion(10.0, 0.0, 0.0), none = Eigen::Vector3d::Zero();
  Eigen::Vector3d w(0, 0, 2500);
  for (Tracker* t : {&plain, &corrected, &unmoved}) t->setHandSeed(w);
  const auto images = test::uniformImages(128), other_grey = test::uniformImages(90);
  Eigen::Vector3d last_correction = Eigen::Vector3d::Zero(), held = Eigen::Vector3d::Zero();
  for (int frame = 0; frame < 8; ++frame) {
    const bool gone = frame >= 4;  // its cells see another grey: unobserved
    SceneFlowFrame sf = frameWithObjects(frame, {});
    addArm(sf, w, gone ? none : motion, !gone);
    const auto& imgs = gone ? other_grey : images;
    const TrackerFrame p = plain.step(sf, imgs), c = corrected.step(sf, imgs), m = unmoved.step(sf, imgs);
    ASSERT_TRUE(p.hand && c.hand && m.hand && c.raw_hand) << "frame " << frame;
    // The tracker is the same with and without the model: only what it reports moves.
    EXPECT_TRUE(c.raw_hand->isApprox(*p.hand, 1e-9)) << "frame " << frame;
    EXPECT_TRUE(handTrack(m).ellipsoid.center.isApprox(handTrack(p).ellipsoid.center, 1e-9)) << "frame " << frame;
    const Eigen::Vector3d correction = *c.hand - *c.raw_hand;
    const Eigen::Vector3d moved = handTrack(c).ellipsoid.center - handTrack(p).ellipsoid.center;
    if (!gone) {
      w += motion;
      EXPECT_TRUE(handTrack(c).observed);
      EXPECT_GT(correction.norm(), 10.0) << "frame " << frame;
      EXPECT_NEAR((moved - correction).norm(), 0.0, 1e-9) << "frame " << frame;
      last_correction = correction;
      held = handTrack(c).ellipsoid.center;
    } else {
      EXPECT_FALSE(handTrack(c).observed) << "frame " << frame;
      EXPECT_GT((correction - last_correction).norm(), 50.0) << "frame " << frame << ": the model sees it hidden";
      EXPECT_EQ(handTrack(c).ellipsoid.center, held) << "frame " << frame << ": an unobserved track stays";
      EXPECT_NEAR((moved - last_correction).norm(), 0.0, 1e-9) << "frame " << frame;
    }
  }
}

// The correction applied moves wrist_smoothing of the way to each frame's own, from the first
// frame's own; the tracker itself is the same.
TEST(Tracker, TheWristModelsCorrectionIsSmoothedOverFrames) {
  const auto model = hiddenStepsWristModel();
  TrackerOptions own, smoothed;
  own.wrist_smoothing = 1.0;
  smoothed.wrist_smoothing = 0.5;
  own.max_hand_hidden_steps = smoothed.max_hand_hidden_steps = 10;
  Tracker a(idealRig(), own), b(idealRig(), smoothed);
  a.setWristModel(model);
  b.setWristModel(model);
  Eigen::Vector3d w(0, 0, 2500);
  a.setHandSeed(w);
  b.setHandSeed(w);
  const auto images = test::uniformImages(128), other_grey = test::uniformImages(90);
  std::optional<Eigen::Vector3d> applied;
  double changed = 0.0;
  for (int frame = 0; frame < 8; ++frame) {
    const bool gone = frame >= 3;  // hidden: the model's correction changes every step
    SceneFlowFrame sf = frameWithObjects(frame, {});
    addArm(sf, w, gone ? Eigen::Vector3d::Zero() : Eigen::Vector3d(10.0, 0.0, 0.0), !gone);
    if (!gone) w += Eigen::Vector3d(10.0, 0.0, 0.0);
    const TrackerFrame fa = a.step(sf, gone ? other_grey : images), fb = b.step(sf, gone ? other_grey : images);
    ASSERT_TRUE(fa.hand && fb.hand && fa.raw_hand && fb.raw_hand) << "frame " << frame;
    EXPECT_TRUE(fa.raw_hand->isApprox(*fb.raw_hand, 1e-9)) << "frame " << frame;
    const Eigen::Vector3d own_correction = *fa.hand - *fa.raw_hand, correction = *fb.hand - *fb.raw_hand;
    const Eigen::Vector3d expected =
        applied ? Eigen::Vector3d(*applied + 0.5 * (own_correction - *applied)) : own_correction;
    EXPECT_NEAR((correction - expected).norm(), 0.0, 1e-6) << "frame " << frame;
    changed = std::max(changed, (correction - own_correction).norm());
    applied = correction;
  }
  EXPECT_GT(changed, 20.0) << "the model's correction did not change (is the test still one?)";
}

// A hand unseen for hand_rebirth_steps steps (no moving points under its kernel, and not
// holding still by its own cells) moves to a track born within hand_rebirth_mm of its palm,
// recorded as a re-initialisation: the hand keeps its track id and the new track goes. Not to a
// track born before, nor sooner, nor with the rule off. (A hand holding still is not taken:
// AHandHoldingStillIsObservedAndOneThatHasGoneIsNot.)
TEST(Tracker, AnUnseenHandMovesToATrackBornNearIt) {
  for (const double rebirth_mm : {200.0, 0.0}) {
    TrackerOptions o;
    o.hand_rebirth_mm = rebirth_mm;
    o.hand_rebirth_steps = 4;
    o.max_hand_hidden_steps = 100;  // not the hidden hand's re-initialisation
    Tracker tracker(idealRig(), o);
    tracker.setHandSeed(Eigen::Vector3d(0, 0, 2500));
    const auto images = test::uniformImages(128);
    TrackerFrame f = tracker.step(frameWithObjects(0, {}), images);
    const int hand_id = f.hand_track;
    ASSERT_GE(hand_id, 0);
    const Eigen::Vector3d palm(0, o.wrist_offset_mm, 2500);  // the seed is the wrist, up the arm
    for (int step = 1; step <= 2; ++step) f = tracker.step(frameWithObjects(step, {}), images);
    // Born 185 mm away after 3 steps unseen: too soon.
    f = tracker.step(frameWithObjects(3, {palm + Eigen::Vector3d(185, 0, 0)}), images);
    ASSERT_EQ(f.born.size(), 1u);
    const int early = f.born[0];
    EXPECT_EQ(f.hand_track, hand_id);
    EXPECT_FALSE(f.hand_reinitialised);
    // The 4th step: of the earlier track and one born now, both 185 mm away, the new one takes
    // the hand; one born 260 mm away does not.
    const Eigen::Vector3d near = palm + Eigen::Vector3d(-185, 0, 0), far = palm + Eigen::Vector3d(0, 0, -260);
    f = tracker.step(frameWithObjects(4, {near, far}), images);
    EXPECT_EQ(f.hand_track, hand_id);
    const auto at = [&](const Eigen::Vector3d& p) {
      return std::count_if(f.tracks.begin(), f.tracks.end(), [&](const Track& t) { return t.ellipsoid.center == p; });
    };
    EXPECT_EQ(at(far), 1);
    EXPECT_TRUE(std::any_of(f.tracks.begin(), f.tracks.end(), [&](const Track& t) { return t.id == early; }));
    if (rebirth_mm == 0.0) {
      EXPECT_FALSE(f.hand_reinitialised);
      EXPECT_EQ(f.born.size(), 2u);
      EXPECT_EQ(at(near), 1);
      EXPECT_EQ(handTrack(f).ellipsoid.center, palm);
      continue;
    }
    EXPECT_TRUE(f.hand_reinitialised);
    EXPECT_EQ(f.born.size(), 1u) << "the track born where the hand was found again goes";
    EXPECT_EQ(f.tracks.size(), 3u);
    EXPECT_EQ(handTrack(f).ellipsoid.center, near);
    ASSERT_TRUE(f.hand.has_value());
    EXPECT_NEAR((*f.hand - (near + o.wrist_offset_mm * Eigen::Vector3d(0, -1, 0))).norm(), 0.0, 1e-6);
    // And it goes on from there.
    f = tracker.step(frameWithObjects(5, {}), images);
    EXPECT_EQ(f.hand_track, hand_id);
    EXPECT_FALSE(f.hand_reinitialised);
    EXPECT_EQ(handTrack(f).ellipsoid.center, near);
  }
}

TEST(Tracker, AHiddenHandWithNoMovingTrackNearIsKeptNotHandedToAFarOne) {
  TrackerOptions o;
  o.max_hand_hidden_steps = 1;
  Tracker tracker(idealRig(), o);
  tracker.setHandSeed(Eigen::Vector3d(0, 0, 2500));
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {}), images);
  const int hand_id = f.hand_track;
  for (int step = 1; step <= 4; ++step) f = tracker.step(frameWithObjects(step, {{900, 0, 2500}}), images);
  EXPECT_EQ(f.hand_track, hand_id);
  EXPECT_FALSE(f.hand_reinitialised);
}

}  // namespace
}  // namespace triact
