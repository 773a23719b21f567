#include "ui/label_document.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <filesystem>

#include "core/io/labels.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using Segments = std::vector<Segment>;

QString qpath(const test::TempDir& dir) { return QString::fromStdString(dir.path()); }

TEST(LabelDocumentTest, EveryEditCanBeUndoneAndRedone) {
  test::TempDir dir;
  LabelDocument doc;
  doc.reset(qpath(dir), Task::defaultTask(), {{0, 9, "screw1"}});
  EXPECT_FALSE(doc.isModified());
  QSignalSpy changed(&doc, &LabelDocument::changed);
  EXPECT_TRUE(doc.apply({{0, 4, "screw1"}, {5, 9, "clean"}}, "split"));
  EXPECT_TRUE(doc.isModified());
  EXPECT_FALSE(doc.apply(doc.segments(), "nothing"));           // no change: no edit
  EXPECT_FALSE(doc.apply({{0, 4, "hammer"}}, "unknown action"));  // invalid: refused
  EXPECT_FALSE(doc.apply({{5, 9, "clean"}, {0, 4, "plug"}}, "unsorted"));
  EXPECT_EQ(doc.undoStack()->count(), 1);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.segments(), (Segments{{0, 9, "screw1"}}));
  EXPECT_FALSE(doc.isModified());
  doc.undoStack()->redo();
  EXPECT_EQ(doc.segments(), (Segments{{0, 4, "screw1"}, {5, 9, "clean"}}));
  EXPECT_EQ(changed.count(), 3);
}

TEST(LabelDocumentTest, AKeyPressAndTheFramesAfterItAreOneEdit) {
  test::TempDir dir;
  LabelDocument doc;
  doc.reset(qpath(dir), Task::defaultTask(), {});
  doc.press("screw1", 0);
  for (int f = 1; f <= 6; ++f) doc.advanceTo(f);
  doc.press("transfer", 7);
  doc.advanceTo(9);
  doc.finish(10);
  EXPECT_FALSE(doc.isLiveOpen());
  EXPECT_EQ(doc.segments(), (Segments{{0, 6, "screw1"}, {7, 10, "transfer"}}));
  EXPECT_EQ(doc.undoStack()->count(), 2);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.segments(), (Segments{{0, 6, "screw1"}}));
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.segments().empty());
  doc.press("hammer", 3);  // no such action: nothing
  EXPECT_TRUE(doc.segments().empty());
}

TEST(LabelDocumentTest, SaveKeepsABackupAndRemovesTheRecoveryFile) {
  test::TempDir dir;
  writeLabels(dir.file("labels.csv"), {{0, 9, "plug"}});
  LabelDocument doc;
  doc.setAutosaveInterval(10);
  doc.reset(qpath(dir), Task::defaultTask(), readLabels(dir.file("labels.csv"), Task::defaultTask()));
  doc.apply({{0, 9, "clean"}}, "relabel");
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(doc.recoveryPath()); }, 2000));
  EXPECT_EQ(readLabels(doc.recoveryPath().toStdString(), Task::defaultTask()), doc.segments());
  EXPECT_TRUE(LabelDocument::hasRecovery(qpath(dir)));
  doc.save();
  EXPECT_FALSE(doc.isModified());
  EXPECT_FALSE(QFile::exists(doc.recoveryPath()));
  EXPECT_EQ(readLabels(dir.file("labels.csv"), Task::defaultTask()), (Segments{{0, 9, "clean"}}));
  EXPECT_EQ(readLabels(dir.file("labels.csv.bak"), Task::defaultTask()), (Segments{{0, 9, "plug"}}));
}

TEST(LabelDocumentTest, ARecoveryFileComesBackAsAnUnsavedEdit) {
  test::TempDir dir;
  writeLabels(dir.file("labels.csv.autosave"), {{2, 5, "screw2"}});
  LabelDocument doc;
  doc.reset(qpath(dir), Task::defaultTask(), {});
  ASSERT_TRUE(LabelDocument::hasRecovery(qpath(dir)));
  doc.recover();
  EXPECT_EQ(doc.segments(), (Segments{{2, 5, "screw2"}}));
  EXPECT_TRUE(doc.isModified());
  doc.undoStack()->undo();  // undoable like any edit
  EXPECT_TRUE(doc.segments().empty());
}

TEST(LabelDocumentTest, UndoingBackToTheSavedStateRemovesTheRecoveryFile) {
  test::TempDir dir;
  LabelDocument doc;
  doc.setAutosaveInterval(10);
  doc.reset(qpath(dir), Task::defaultTask(), {});
  doc.apply({{0, 3, "plug"}}, "label");
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(doc.recoveryPath()); }, 2000));
  doc.undoStack()->undo();
  EXPECT_TRUE(QTest::qWaitFor([&] { return !QFile::exists(doc.recoveryPath()); }, 2000));
}

}  // namespace
}  // namespace triact
