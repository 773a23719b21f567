#include "ui/options_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>

namespace triact {
namespace {

TEST(OptionsPanelTest, AFieldPerFlagEditsTheOptionsAndAnInvalidOneIsExplained) {
  OptionsPanel panel;
  EXPECT_TRUE(panel.isValid());
  auto* sigma = qobject_cast<QDoubleSpinBox*>(panel.field("hand-sigma"));
  auto* particles = qobject_cast<QSpinBox*>(panel.field("particles"));
  auto* appearance = qobject_cast<QCheckBox*>(panel.field("hand-appearance"));
  ASSERT_TRUE(sigma && particles && appearance);
  EXPECT_DOUBLE_EQ(sigma->value(), PipelineOptions{}.tracker.hand_sigma_mm);
  EXPECT_TRUE(sigma->toolTip().startsWith("--hand-sigma"));

  QSignalSpy changed(&panel, &OptionsPanel::optionsChanged);
  sigma->setValue(38.0);
  particles->setValue(300);
  appearance->setChecked(true);
  EXPECT_EQ(changed.count(), 3);
  EXPECT_DOUBLE_EQ(panel.options().tracker.hand_sigma_mm, 38.0);
  EXPECT_EQ(panel.options().recognition.particles, 300);
  EXPECT_TRUE(panel.options().tracker.hand_appearance);

  // M new particles cannot outnumber the N particles: check() says so.
  qobject_cast<QSpinBox*>(panel.field("fresh-particles"))->setValue(400);
  EXPECT_FALSE(panel.isValid());
  EXPECT_FALSE(panel.problem().isEmpty());

  PipelineOptions o;
  o.tracker.merge_distance_mm = 80.0;
  panel.setOptions(o);
  EXPECT_TRUE(panel.isValid());
  EXPECT_DOUBLE_EQ(qobject_cast<QDoubleSpinBox*>(panel.field("merge-distance"))->value(), 80.0);
}

}  // namespace
}  // namespace triact
