// Stages 1-2 do not depend on how the rig is mounted: the same scene with the rig upside down
// or with its partners on the other sides gives the same hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "core/pipeline/scene_up.h"
#include "core/synth/generator.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

// Mean distance of the run's wrist from the true one, over the frames with both.
double meanHandError(const Sequence& seq, const RunResult& r) {
  double sum = 0.0;
  int n = 0;
  for (const auto& h : r.hand) {
    const auto it = seq.groundTruth().find(h.frame);
    if (it == seq.groundTruth().end() || !it->second.hasWrist()) continue;
    sum += (h.wrist - it->second.wrist).norm();
    ++n;
  }
  return n ? sum / n : 1e9;
}

struct Mounted {
  double error = 0.0;
  size_t hand_frames = 0;
};

Mounted runMounted(const test::TempDir& dir, const std::string& name, double roll, bool other_sides, bool up) {
  synth::SynthOptions o;
  o.seed = 3001;
  o.person = 301;
  o.viewpoint = 301;
  o.frames = 70;
  o.roll_deg = roll;
  o.partner_left = o.partner_above = other_sides;
  o.write_up = up;
  synth::generateSequence(dir.file(name), o);
  const auto seq = Sequence::open(dir.file(name));
  const RunResult r = RunController(seq, PipelineOptions{}, HandSelection{}).run();
  EXPECT_EQ(r.up_source, up ? "rig.yaml" : "estimated");
  return {meanHandError(*seq, r), r.hand.size()};
}

TEST(MountingRun, TheHandIsTrackedAsWellUpsideDownAndWithThePartnersOnTheOtherSides) {
  test::TempDir dir;
  const Mounted upright = runMounted(dir, "upright", 0.0, false, true);
  ASSERT_LT(upright.error, 60.0);
  for (const auto& [name, roll, other, up] :
       {std::tuple{"upside_down", 180.0, false, true}, std::tuple{"other_sides", 0.0, true, true},
        std::tuple{"upside_down_estimated", 180.0, true, false}}) {
    const Mounted m = runMounted(dir, name, roll, other, up);
    EXPECT_NEAR(m.error, upright.error, 10.0) << name;
    EXPECT_GE(m.hand_frames + 2, upright.hand_frames) << name;
  }
}

TEST(MountingRun, UpComesFromRigYamlOrTheScene) {
  test::TempDir dir;
  synth::SynthOptions o;
  o.frames = 2;
  o.roll_deg = 180.0;
  o.write_up = false;
  synth::generateSequence(dir.file("seq"), o);
  const auto seq = Sequence::open(dir.file("seq"));
  const SceneUp up = sceneUp(*seq);
  EXPECT_EQ(up.source, "estimated");
  EXPECT_GT(up.up.dot(synth::SyntheticSequence(o).up()), std::cos(10.0 * 3.14159265358979323846 / 180.0));
  // The upright cam0 of a rig upside down is cam0 turned round its axis.
  const Camera upright = uprightRig(*seq).uprightCam0();
  EXPECT_LT(upright.R.row(1).dot(seq->rig().cam(0).R.row(1)), -0.99);
  EXPECT_NEAR(upright.R.row(2).dot(seq->rig().cam(0).R.row(2)), 1.0, 1e-12);
  EXPECT_TRUE(upright.center().isApprox(seq->rig().cam(0).center(), 1e-9) || upright.center().norm() < 1e-9);
}

}  // namespace
}  // namespace triact
