#pragma once
// cam0's depth map of the current frame as a 3D point cloud: every valid depth pixel
// (subsampled by DepthCloudOptions::stride) back-projected into world coordinates and
// coloured by depth. The default view looks along cam0's viewing direction and fits the
// cloud; the mouse turns it (VTK's trackball camera), resetView() brings it back.

#include <QVTKOpenGLStereoWidget.h>
#include <vtkNew.h>

#include <QColor>
#include <algorithm>
#include <QElapsedTimer>
#include <QPoint>
#include <QString>
#include <memory>
#include <optional>
#include <vector>
#include <opencv2/core.hpp>

#include "core/geometry/camera.h"
#include "core/geometry/ellipsoid.h"
#include "core/geometry/rig.h"
#include "ui/camera_overlay.h"
#include "ui/depth_cloud.h"

class QTimer;
class vtkActor;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace triact {

class DepthCloudView : public QVTKOpenGLStereoWidget {
  Q_OBJECT

 public:
  explicit DepthCloudView(QWidget* parent = nullptr);
  ~DepthCloudView() override;

  // Throws triact::Error (DepthCloudOptions::check) and keeps the old options on bad ones.
  void setOptions(const DepthCloudOptions& options);
  const DepthCloudOptions& options() const { return options_; }

  // The camera whose depth maps come next (cam0 of a new sequence): clears the cloud,
  // forgets the colour range and puts the view back to the default.
  void setCamera(const Camera& camera);
  // Shows `depth` (CV_16UC1 mm, 0 = none) of frame `frame`; an empty Mat shows that the
  // frame has no depth. Throws triact::Error for a map of the wrong type or size.
  void setDepth(const cv::Mat& depth, int frame);
  // Shows other points instead of the depth map's (stage 1's scene-flow points), each in
  // its own colour; `what` says in the caption what they are and what the colour means.
  void setColouredPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<QColor>& colours,
                         const QString& what, int frame);
  // Shows no cloud but `message` (nothing open, or the depth map could not be read) for
  // frame `frame` (-1: none).
  void setMessage(const QString& message, int frame = -1);

  // Lines drawn over the cloud in world coordinates (mm): the hand's trail, reference
  // trajectories. Replaces the ones before; an empty list removes them.
  struct Polyline {
    std::vector<Eigen::Vector3d> points;
    QColor colour;
  };
  void setPolylines(const std::vector<Polyline>& lines);
  int numPolylines() const { return num_polylines_; }
  vtkPolyData* polylineData() const;

  // What the frame holds besides the cloud: the tracks' ellipsoids as translucent surfaces
  // in their colours, and markers (ground-truth hand points, the task's action locations)
  // as small spheres. Replaces the ones before.
  void setScene(const SceneOverlay& scene);
  int numEllipsoids() const { return num_ellipsoids_; }
  const std::vector<SceneOverlay::Glyph>& ellipsoids() const { return glyphs_; }
  int numMarkers() const { return num_markers_; }
  // The rig's three cameras as frusta (lines to the image corners, 120 mm deep).
  void setRig(const Rig& rig);
  vtkPolyData* frustaData() const;

  // Picking: the cloud point drawn nearest widget position `pos` (within a few pixels), if
  // any. A click (press and release in one place) picks it; the last two picked points are
  // drawn in white with the line between them, and the caption gives both and their
  // distance, mm.
  std::optional<Eigen::Vector3d> pointAt(const QPoint& pos) const;
  void pick(const Eigen::Vector3d& point);
  // The track whose ellipsoid is drawn under widget position `pos` (the smallest when
  // several are), or -1. A click on one selects its track (trackClicked).
  int trackAt(const QPoint& pos) const;
  void clearPicks();
  const std::vector<Eigen::Vector3d>& picks() const { return picks_; }
  // The distance between the two picked points, mm (0 with fewer than two).
  double pickedDistance() const;

 signals:
  void pointPicked(double x, double y, double z);
  void trackClicked(int track_id);

 protected:
  // The embedded window's mouse events, for picking (the window gets them, not the widget).
  bool eventFilter(QObject* watched, QEvent* event) override;

 public:

  // Half the main window's height is a good start (the native window has no hint of its own).
  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

  // Renders now rather than when Qt next paints the view.
  void renderNow();
  // What the view shows, rendered now. (The view is a native OpenGL window in the widget,
  // so that the rest of the main window is not composed through OpenGL, which is slow with
  // software rendering; QWidget::grab() cannot see into it.)
  QImage picture();
  // The view renders at most this often while changes come faster (default 66 ms: 15 Hz).
  void setMinRenderInterval(int ms) { min_render_interval_ms_ = ms; }
  // How long until the view renders a change at once again (0: now).
  int msUntilRenderDue() const {
    if (!last_render_.isValid()) return 0;
    return static_cast<int>(std::max<qint64>(0, min_render_interval_ms_ - last_render_.elapsed()));
  }

  // Several changes drawn as one: between beginChanges() and endChanges() the view does
  // not render; endChanges() renders once if anything changed. (Each render of a large
  // cloud costs tens of ms with software OpenGL; a frame changes cloud, scene and lines.)
  void beginChanges() { ++deferring_; }
  void endChanges();

  // Looks along the camera's viewing direction (image up is up) from far enough back
  // that the whole cloud is in view.
  void resetView();

  const DepthCloud& cloud() const { return cloud_; }
  // The colours' depth range, mm: fixed by the first cloud after setCamera() so that a
  // colour means the same depth in every frame.
  double colorMinDepth() const { return color_range_[0]; }
  double colorMaxDepth() const { return color_range_[1]; }
  const QString& message() const { return message_; }
  int frame() const { return frame_; }
  vtkPolyData* polyData() const;
  vtkRenderer* renderer() const;

 private:
  void updateCaption();
  void render();

  DepthCloudOptions options_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<DepthCloudBuilder> builder_;
  DepthCloud cloud_;
  double color_range_[2] = {0.0, 0.0};
  bool has_color_range_ = false;
  bool has_view_ = false;  // resetView() done for the current camera with a cloud
  QString message_;
  int frame_ = -1;

  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkPolyData> poly_data_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkLookupTable> lookup_table_;
  vtkNew<vtkScalarBarActor> scalar_bar_;
  vtkNew<vtkTextActor> caption_;
  vtkNew<vtkTextActor> message_actor_;
  void updatePicks();
  // World to widget coordinates (x, y in pixels, z normalised depth) with the view now.
  struct DisplayProjection {
    Eigen::Matrix4d composite = Eigen::Matrix4d::Identity();
    int width = 0, height = 0;
    double ratio = 1.0;
    std::optional<Eigen::Vector3d> toWidget(const Eigen::Vector3d& world) const;
  };
  DisplayProjection displayProjection() const;
  std::vector<SceneOverlay::Glyph> glyphs_;
  // Unit-sphere glyphs placed and scaled into `out`, one colour per glyph.
  vtkNew<vtkPolyData> ellipsoids_, markers_, frusta_, picked_;
  vtkNew<vtkPolyDataMapper> ellipsoids_mapper_, markers_mapper_, frusta_mapper_, picked_mapper_;
  vtkNew<vtkActor> ellipsoids_actor_, markers_actor_, frusta_actor_, picked_actor_;
  int num_ellipsoids_ = 0, num_markers_ = 0;
  QString points_note_;  // what setColouredPoints shows ("": the depth map)
  int deferring_ = 0;
  qint64 min_render_interval_ms_ = 66;
  QElapsedTimer last_render_;
  QTimer* throttle_ = nullptr;
  bool render_pending_ = false;
  std::vector<Eigen::Vector3d> picks_;
  QPoint press_pos_;
  vtkNew<vtkPolyData> lines_;
  vtkNew<vtkPolyDataMapper> lines_mapper_;
  vtkNew<vtkActor> lines_actor_;
  int num_polylines_ = 0;
};

}  // namespace triact
