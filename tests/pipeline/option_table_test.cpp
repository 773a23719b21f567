#include "core/pipeline/option_table.h"

#include <gtest/gtest.h>

#include <set>

namespace triact {
namespace {

TEST(OptionTable, EveryFieldReadsAndWritesItsOwnOption) {
  std::set<std::string> flags;
  for (const PipelineOptionField& f : pipelineOptionFields()) {
    EXPECT_TRUE(flags.insert(f.flag).second) << f.flag << " twice";
    PipelineOptions o;
    const double before = f.get(o);
    EXPECT_GE(before, f.min) << f.flag << ": the default lies in the field's range";
    EXPECT_LE(before, f.max) << f.flag;
    // A value in range that differs from the default comes back, and only this field changed.
    const double value = f.kind == PipelineOptionField::Kind::kBool ? 1.0 - before
                         : before + 1.0 <= f.max                    ? before + 1.0
                                                                    : before - 1.0;
    f.set(o, value);
    EXPECT_DOUBLE_EQ(f.get(o), value) << f.flag;
    for (const PipelineOptionField& g : pipelineOptionFields())
      if (&g != &f) {
        EXPECT_DOUBLE_EQ(g.get(o), g.get(PipelineOptions{})) << f.flag << " changed " << g.flag;
      }
  }
  EXPECT_NE(findPipelineOption("hand-sigma"), nullptr);
  EXPECT_EQ(findPipelineOption("no-such-flag"), nullptr);
}

TEST(OptionTable, IntegerFieldsRound) {
  PipelineOptions o;
  findPipelineOption("particles")->set(o, 250.6);
  EXPECT_EQ(o.recognition.particles, 251);
  findPipelineOption("hand-sigma")->set(o, 40.5);
  EXPECT_DOUBLE_EQ(o.tracker.hand_sigma_mm, 40.5);
  findPipelineOption("hand-appearance")->set(o, 1.0);
  EXPECT_TRUE(o.tracker.hand_appearance);
}

}  // namespace
}  // namespace triact
