#include "core/io/task.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;

TEST(Task, ReadsTheExampleOfTheFormat) {
  TempDir dir;
  test::writeText(dir.file("task.yaml"), R"(%YAML:1.0
---
actions:
   - { name: screw1, location: [ -210., 120., 2650. ] }
   - { name: screw2, location: [   40., 135., 2600. ] }
   - { name: clean,  location: [  180.,  60., 2700. ] }
   - { name: plug,   location: [   -5., -30., 2580. ] }
cycle: [ screw1, screw2, clean, plug ]
)");
  const Task t = readTask(dir.file("task.yaml"));
  ASSERT_EQ(t.actions.size(), 4u);
  EXPECT_EQ(t.actions[2].name, "clean");
  EXPECT_EQ(t.actions[3].location, Eigen::Vector3d(-5., -30., 2580.));
  EXPECT_EQ(t.cycle, (std::vector<std::string>{"screw1", "screw2", "clean", "plug"}));
  EXPECT_EQ(t.classNames(), (std::vector<std::string>{"unknown", "transfer", "screw1", "screw2", "clean", "plug"}));
}

TEST(Task, RoundTripWithOtherActionsInAnotherOrder) {
  TempDir dir;
  Task t;
  t.actions = {{"weld", {1.5, 2.0, 3000.0}}, {"inspect", {-100.0, 0.0, 2500.0}}, {"glue_2", {0.0, 50.0, 2800.0}}};
  t.cycle = {"inspect", "weld", "glue_2", "weld"};
  writeTask(dir.file("task.yaml"), t);
  const Task back = readTask(dir.file("task.yaml"));
  ASSERT_EQ(back.actions.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.actions[i].name, t.actions[i].name);
    EXPECT_EQ(back.actions[i].location, t.actions[i].location);
  }
  EXPECT_EQ(back.cycle, t.cycle);
}

TEST(Task, RulesAreChecked) {
  TempDir dir;
  auto readWith = [&](const std::string& actions, const std::string& cycle) {
    test::writeText(dir.file("t.yaml"), "%YAML:1.0\n---\n" + actions + cycle);
    return readTask(dir.file("t.yaml"));
  };
  const std::string ok = "actions:\n   - { name: a, location: [ 0., 0., 1. ] }\n";
  EXPECT_ERROR_WITH(readWith(ok, "cycle: [ a, b ]\n"), "t.yaml", "cycle[1]", "'b' is not an action");
  EXPECT_ERROR_WITH(readWith(ok, ""), "key 'cycle'", "missing");
  EXPECT_ERROR_WITH(readWith("", "cycle: [ a ]\n"), "key 'actions'", "missing");
  EXPECT_ERROR_WITH(readWith("actions:\n   - { name: Screw, location: [ 0., 0., 1. ] }\n", "cycle: [ Screw ]\n"),
                    "actions[0].name", "lowercase identifier");
  EXPECT_ERROR_WITH(readWith("actions:\n   - { name: transfer, location: [ 0., 0., 1. ] }\n", "cycle: [ transfer ]\n"),
                    "reserved");
  EXPECT_ERROR_WITH(readWith("actions:\n   - { name: a, location: [ 0., 1. ] }\n", "cycle: [ a ]\n"),
                    "actions[0].location", "3 numbers");
  EXPECT_ERROR_WITH(readWith(ok + "   - { name: a, location: [ 0., 0., 2. ] }\n", "cycle: [ a ]\n"), "listed twice");
}

TEST(Task, ResourceFileIsTheDefaultTask) {
  // resources/default_task.yaml is the template users copy; it must not drift from the code.
  const Task file = readTask(std::string(TRIACT_SOURCE_DIR) + "/resources/default_task.yaml");
  const Task code = Task::defaultTask();
  ASSERT_EQ(file.actions.size(), code.actions.size());
  for (size_t i = 0; i < code.actions.size(); ++i) {
    EXPECT_EQ(file.actions[i].name, code.actions[i].name);
    EXPECT_EQ(file.actions[i].location, code.actions[i].location);
  }
  EXPECT_EQ(file.cycle, code.cycle);
  TempDir dir;
  writeTask(dir.file("t.yaml"), code);
  EXPECT_EQ(test::readText(dir.file("t.yaml")), test::readText(std::string(TRIACT_SOURCE_DIR) + "/resources/default_task.yaml"));
}

}  // namespace
}  // namespace triact
