#pragma once
// Helpers for the widget tests: showing a widget and waiting until it is on screen, and
// turning what it shows into an OpenCV image.

#include <QApplication>
#include <QImage>
#include <QTest>
#include <QWidget>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace triact::test {

// Shows `widget` and waits until it is on screen and the active window (what window
// shortcuts need). Xvfb has no window manager to hand out the focus, so Qt is told directly.
inline bool showAndWait(QWidget* widget) {
  widget->show();
  if (!QTest::qWaitForWindowExposed(widget)) return false;
  widget->activateWindow();
  QApplication::setActiveWindow(widget->window());
  QApplication::processEvents();
  return QApplication::activeWindow() == widget->window();
}

// An 8-bit BGR copy of `image` (what OpenCV writes as PNG).
inline cv::Mat toBgr(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  const cv::Mat wrapped(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constBits()),
                        static_cast<size_t>(rgb.bytesPerLine()));
  cv::Mat bgr;
  cv::cvtColor(wrapped, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// What `widget` shows, OpenGL children included, as 8-bit BGR.
inline cv::Mat grabBgr(QWidget* widget) { return toBgr(widget->grab().toImage()); }

}  // namespace triact::test
