// main() of ui_test: Google Test inside a QApplication, which the widgets need.

#include <QVTKOpenGLStereoWidget.h>
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <cstdio>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests needs no display (and gets none when ctest or a person asks).
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();
  // As in triact-gui: VTK needs this format, set before QApplication exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  // The main window remembers which overlays are on (QSettings): tests must neither read a
  // person's settings nor leave theirs behind, so each run gets an empty store of its own.
  QTemporaryDir settings;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
  const int result = RUN_ALL_TESTS();
  // ctest runs suites by --gtest_filter; a filter that matches nothing must not pass.
  if (::testing::UnitTest::GetInstance()->test_to_run_count() == 0) {
    std::fprintf(stderr, "ui_test: no test matches the filter\n");
    return 1;
  }
  return result;
}
