#include "ui/model_document.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QUndoStack>

#include "tests/support/temp_dir.h"

namespace triact {
namespace {

// The built-in model: a real one, with a reference for every state.
const QString kBuiltIn = TRIACT_SOURCE_DIR "/resources/model";

TEST(ModelDocumentTest, ReferenceEditsAreUndoableAndSavedWithTheirNames) {
  ModelDocument doc;
  doc.load(kBuiltIn);
  ASSERT_TRUE(doc.isLoaded());
  const size_t n = doc.model().references.size();
  ReferenceTrajectory r = doc.model().references[0];
  r.recorded = true;
  r.sequence = "mine";
  doc.addReference(r);
  EXPECT_EQ(doc.model().references.size(), n + 1);
  EXPECT_TRUE(doc.isModified());
  EXPECT_TRUE(doc.renameReference(static_cast<int>(n), "slow one"));
  EXPECT_EQ(doc.model().references[n].name, "slow one");
  doc.undoStack()->undo();
  EXPECT_EQ(doc.model().references[n].name, "");
  doc.undoStack()->redo();
  EXPECT_FALSE(doc.renameReference(99999, "x"));

  test::TempDir dir;
  doc.setModel(doc.model(), QString::fromStdString(dir.file("model")));
  doc.save();
  EXPECT_FALSE(doc.isModified());
  ModelDocument again;
  again.load(QString::fromStdString(dir.file("model")));
  ASSERT_EQ(again.model().references.size(), n + 1);
  EXPECT_EQ(again.model().references[n].name, "slow one");
  EXPECT_TRUE(again.model().references[n].recorded);
  EXPECT_FALSE(again.model().references[0].recorded);
}

TEST(ModelDocumentTest, TheLastReferenceOfAStateStays) {
  ModelDocument doc;
  doc.load(kBuiltIn);
  const int state = doc.model().references[0].state;
  // Delete the state's references until one is left.
  for (int i = static_cast<int>(doc.model().references.size()) - 1; i >= 0; --i) {
    int left = 0;
    for (const auto& r : doc.model().references) left += r.state == state;
    if (doc.model().references[i].state == state && left > 1) {
      EXPECT_TRUE(doc.removeReference(i));
    }
  }
  int left = 0, index = -1;
  for (size_t i = 0; i < doc.model().references.size(); ++i)
    if (doc.model().references[i].state == state) ++left, index = static_cast<int>(i);
  ASSERT_EQ(left, 1);
  EXPECT_FALSE(doc.removeReference(index));
  EXPECT_FALSE(doc.stateName(index).isEmpty());
}

TEST(ModelDocumentTest, ABrokenFolderIsRefusedAndWhatWasOpenStays) {
  ModelDocument doc;
  doc.load(kBuiltIn);
  test::TempDir dir;
  EXPECT_THROW(doc.load(QString::fromStdString(dir.path())), std::exception);
  EXPECT_TRUE(doc.isLoaded());
  EXPECT_EQ(doc.dir(), kBuiltIn);
}

}  // namespace
}  // namespace triact
