#include "ui/depth_cloud_view.h"

#include <QVTKOpenGLWindow.h>
#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkWindowToImageFilter.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkSphereSource.h>
#include <QMouseEvent>
#include <QTimer>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/util/strings.h"

namespace triact {
namespace {

constexpr double kPi = 3.14159265358979323846;

void styleText(vtkTextProperty* text, int size) {
  text->SetFontSize(size);
  text->SetColor(0.9, 0.9, 0.9);
  text->SetFontFamilyToArial();  // VTK's built-in font: the same picture on every machine
  text->ShadowOff();
}

}  // namespace

DepthCloudView::DepthCloudView(QWidget* parent) : QVTKOpenGLStereoWidget(parent) {
  setMinimumSize(160, 120);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  setRenderWindow(window);
  renderWindow()->AddRenderer(renderer_);
  renderer_->SetBackground(0.12, 0.12, 0.14);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor()->SetInteractorStyle(style);

  // Near is red, far is blue, as depth maps are usually shown.
  lookup_table_->SetHueRange(0.0, 0.667);
  lookup_table_->SetSaturationRange(1.0, 1.0);
  lookup_table_->SetValueRange(1.0, 1.0);
  lookup_table_->SetNumberOfTableValues(256);
  lookup_table_->Build();

  mapper_->SetInputData(poly_data_);
  mapper_->SetLookupTable(lookup_table_);
  mapper_->SetScalarModeToUsePointData();
  mapper_->SetColorModeToMapScalars();
  mapper_->ScalarVisibilityOn();
  mapper_->UseLookupTableScalarRangeOn();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetPointSize(2.0f);
  actor_->GetProperty()->LightingOff();  // points have no normals; the colour is the depth
  renderer_->AddActor(actor_);

  scalar_bar_->SetLookupTable(lookup_table_);
  scalar_bar_->SetTitle("depth (mm)");
  scalar_bar_->SetNumberOfLabels(5);
  scalar_bar_->SetLabelFormat("%.0f");
  scalar_bar_->SetMaximumWidthInPixels(80);
  scalar_bar_->UnconstrainedFontSizeOn();
  styleText(scalar_bar_->GetTitleTextProperty(), 13);
  styleText(scalar_bar_->GetLabelTextProperty(), 12);
  scalar_bar_->GetLabelTextProperty()->ItalicOff();
  scalar_bar_->GetTitleTextProperty()->ItalicOff();
  scalar_bar_->GetLabelTextProperty()->BoldOff();
  scalar_bar_->GetPositionCoordinate()->SetValue(0.88, 0.1);
  scalar_bar_->SetWidth(0.1);
  scalar_bar_->SetHeight(0.8);
  renderer_->AddViewProp(scalar_bar_);

  styleText(caption_->GetTextProperty(), 14);
  caption_->SetPosition(8, 8);
  renderer_->AddViewProp(caption_);
  styleText(message_actor_->GetTextProperty(), 16);
  message_actor_->GetTextProperty()->SetColor(0.86, 0.47, 0.31);
  message_actor_->GetTextProperty()->SetJustificationToCentered();
  message_actor_->GetTextProperty()->SetVerticalJustificationToCentered();
  message_actor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  message_actor_->GetPositionCoordinate()->SetValue(0.5, 0.5);
  renderer_->AddViewProp(message_actor_);

  lines_mapper_->SetInputData(lines_);
  lines_mapper_->SetScalarModeToUseCellData();
  lines_mapper_->SetColorModeToDirectScalars();
  lines_actor_->SetMapper(lines_mapper_);
  lines_actor_->GetProperty()->SetLineWidth(2.5f);
  lines_actor_->GetProperty()->LightingOff();
  renderer_->AddActor(lines_actor_);

  // Ellipsoids translucent and lit; markers, frusta and picks flat.
  const struct {
    vtkPolyData* data;
    vtkPolyDataMapper* mapper;
    vtkActor* actor;
  } layers[] = {{ellipsoids_, ellipsoids_mapper_, ellipsoids_actor_},
                {markers_, markers_mapper_, markers_actor_},
                {frusta_, frusta_mapper_, frusta_actor_},
                {picked_, picked_mapper_, picked_actor_}};
  for (const auto& layer : layers) {
    layer.mapper->SetInputData(layer.data);
    layer.mapper->SetScalarModeToUseCellData();
    layer.mapper->SetColorModeToDirectScalars();
    layer.actor->SetMapper(layer.mapper);
    renderer_->AddActor(layer.actor);
  }
  ellipsoids_actor_->GetProperty()->SetOpacity(0.45);
  for (vtkActor* flat : {markers_actor_.Get(), frusta_actor_.Get(), picked_actor_.Get()}) flat->GetProperty()->LightingOff();
  frusta_actor_->GetProperty()->SetLineWidth(1.5f);
  picked_actor_->GetProperty()->SetLineWidth(2.5f);

  throttle_ = new QTimer(this);
  throttle_->setSingleShot(true);
  connect(throttle_, &QTimer::timeout, this, [this] {
    last_render_.start();
    embeddedOpenGLWindow()->update();
  });
  embeddedOpenGLWindow()->installEventFilter(this);

  setMessage(tr("no sequence"));
}

namespace {

// A unit sphere, shared by every glyph.
vtkPolyData* unitSphere() {
  static vtkNew<vtkSphereSource> sphere;
  static bool made = false;
  if (!made) {
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(18);
    sphere->SetPhiResolution(12);
    sphere->Update();
    made = true;
  }
  return sphere->GetOutput();
}

void appendColour(vtkUnsignedCharArray* colours, const QColor& c) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                                static_cast<unsigned char>(c.blue())};
  colours->InsertNextTypedTuple(rgb);
}

// Appends the unit sphere mapped by x -> centre + A x, its cells in `colour`.
void appendSphere(const Eigen::Vector3d& centre, const Eigen::Matrix3d& a, const QColor& colour, vtkPoints* points,
                  vtkCellArray* polys, vtkUnsignedCharArray* colours) {
  vtkPolyData* sphere = unitSphere();
  const vtkIdType base = points->GetNumberOfPoints();
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i) {
    double p[3];
    sphere->GetPoint(i, p);
    const Eigen::Vector3d x = centre + a * Eigen::Vector3d(p[0], p[1], p[2]);
    points->InsertNextPoint(x.x(), x.y(), x.z());
  }
  vtkCellArray* cells = sphere->GetPolys();
  cells->InitTraversal();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkNew<vtkIdList> shifted;
  while (cells->GetNextCell(n, ids)) {
    shifted->Reset();
    for (vtkIdType k = 0; k < n; ++k) shifted->InsertNextId(base + ids[k]);
    polys->InsertNextCell(shifted);
    appendColour(colours, colour);
  }
}

vtkSmartPointer<vtkUnsignedCharArray> colourArray() {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  return colours;
}

}  // namespace

void DepthCloudView::setScene(const SceneOverlay& scene) {
  glyphs_ = scene.ellipsoids;
  const auto& ellipsoids = scene.ellipsoids;
  const auto& markers = scene.markers;
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    auto colours = colourArray();
    for (const SceneOverlay::Glyph& g : ellipsoids)
      appendSphere(g.ellipsoid.center, g.ellipsoid.orientation() * g.ellipsoid.axes.asDiagonal(), g.colour, points, polys,
                   colours);
    ellipsoids_->Initialize();
    ellipsoids_->SetPoints(points);
    ellipsoids_->SetPolys(polys);
    ellipsoids_->GetCellData()->SetScalars(colours);
    num_ellipsoids_ = static_cast<int>(ellipsoids.size());
  }
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    auto colours = colourArray();
    for (const SceneOverlay::Marker& m : markers)
      appendSphere(m.position, Eigen::Matrix3d::Identity() * 12.0, m.colour, points, polys, colours);
    markers_->Initialize();
    markers_->SetPoints(points);
    markers_->SetPolys(polys);
    markers_->GetCellData()->SetScalars(colours);
    num_markers_ = static_cast<int>(markers.size());
  }
  ellipsoids_->Modified();
  markers_->Modified();
  render();
}

void DepthCloudView::setRig(const Rig& rig) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto colours = colourArray();
  const QColor colours_of[] = {QColor(230, 230, 230), QColor(120, 200, 255), QColor(255, 160, 120)};
  for (int c = 0; c < kNumCameras; ++c) {
    const Camera& cam = rig.cam(c);
    const Eigen::Vector3d centre = cam.center();
    const double depth = 120.0;  // short: the default view looks from just behind cam0
    const Eigen::Vector2d corners[] = {{0, 0}, {cam.width - 1.0, 0}, {cam.width - 1.0, cam.height - 1.0}, {0, cam.height - 1.0}};
    vtkIdType ids[4];
    const vtkIdType apex = points->InsertNextPoint(centre.x(), centre.y(), centre.z());
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = cam.backProject(corners[k], depth);
      ids[k] = points->InsertNextPoint(p.x(), p.y(), p.z());
    }
    for (int k = 0; k < 4; ++k) {
      const vtkIdType edge[2] = {apex, ids[k]};
      lines->InsertNextCell(2, edge);
      appendColour(colours, colours_of[c]);
      const vtkIdType side[2] = {ids[k], ids[(k + 1) % 4]};
      lines->InsertNextCell(2, side);
      appendColour(colours, colours_of[c]);
    }
  }
  frusta_->Initialize();
  frusta_->SetPoints(points);
  frusta_->SetLines(lines);
  frusta_->GetCellData()->SetScalars(colours);
  frusta_->Modified();
  render();
}

vtkPolyData* DepthCloudView::frustaData() const { return frusta_.Get(); }

DepthCloudView::DisplayProjection DepthCloudView::displayProjection() const {
  DisplayProjection d;
  const int* size = renderer_->GetSize();
  d.width = size[0];
  d.height = size[1];
  d.ratio = devicePixelRatioF();
  vtkMatrix4x4* m = renderer_->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer_->GetTiledAspectRatio(), -1, 1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) d.composite(r, c) = m->GetElement(r, c);
  return d;
}

std::optional<Eigen::Vector3d> DepthCloudView::DisplayProjection::toWidget(const Eigen::Vector3d& p) const {
  const Eigen::Vector4d h = composite * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (h.w() <= 0 || width <= 0 || height <= 0) return std::nullopt;  // behind the viewer
  // VTK's display origin is bottom-left, the widget's top-left; z: normalised depth.
  return Eigen::Vector3d((h.x() / h.w() + 1.0) * 0.5 * width / ratio, (1.0 - (h.y() / h.w() + 1.0) * 0.5) * height / ratio,
                         h.z() / h.w());
}

std::optional<Eigen::Vector3d> DepthCloudView::pointAt(const QPoint& pos) const {
  if (cloud_.empty()) return std::nullopt;
  const DisplayProjection d = displayProjection();
  double nearest_z = 2.0;  // the view volume ends at 1
  std::optional<Eigen::Vector3d> out;
  for (const auto& p : cloud_.points) {
    const auto w = d.toWidget(p.cast<double>());
    // Of the points within 6 px of the mouse, the one nearest the viewer: what the user sees there.
    if (w && (w->x() - pos.x()) * (w->x() - pos.x()) + (w->y() - pos.y()) * (w->y() - pos.y()) <= 36.0 &&
        w->z() < nearest_z) {
      nearest_z = w->z();
      out = p.cast<double>();
    }
  }
  return out;
}

int DepthCloudView::trackAt(const QPoint& pos) const {
  const DisplayProjection d = displayProjection();
  int best = -1;
  double best_radius = 0.0;
  for (const SceneOverlay::Glyph& g : glyphs_) {
    const auto centre = d.toWidget(g.ellipsoid.center);
    if (!centre) continue;
    // The outline's size on screen from the largest semi-axis, laid across the view.
    double radius = 0.0;
    for (int k = 0; k < 3; ++k) {
      const auto edge = d.toWidget(g.ellipsoid.center + g.ellipsoid.orientation().col(k) * g.ellipsoid.axes[k]);
      if (edge) radius = std::max(radius, std::hypot(edge->x() - centre->x(), edge->y() - centre->y()));
    }
    const double dist = std::hypot(centre->x() - pos.x(), centre->y() - pos.y());
    // Inside, and the smallest of those holding the point: the one in front of a larger one.
    if (dist <= radius && (best < 0 || radius < best_radius)) {
      best = g.track_id;
      best_radius = radius;
    }
  }
  return best;
}

void DepthCloudView::pick(const Eigen::Vector3d& point) {
  if (picks_.size() == 2) picks_.clear();
  picks_.push_back(point);
  updatePicks();
  emit pointPicked(point.x(), point.y(), point.z());
}

void DepthCloudView::clearPicks() {
  picks_.clear();
  updatePicks();
}

double DepthCloudView::pickedDistance() const { return picks_.size() == 2 ? (picks_[1] - picks_[0]).norm() : 0.0; }

void DepthCloudView::updatePicks() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys, lines;
  auto colours = colourArray();
  if (picks_.size() == 2) {
    // Lines come before polys in a poly data's cells: the line's colour goes first.
    const vtkIdType line[2] = {points->InsertNextPoint(picks_[0].data()), points->InsertNextPoint(picks_[1].data())};
    lines->InsertNextCell(2, line);
    appendColour(colours, Qt::white);
  }
  for (const auto& p : picks_) appendSphere(p, Eigen::Matrix3d::Identity() * 10.0, QColor(Qt::white), points, polys, colours);
  picked_->Initialize();
  picked_->SetPoints(points);
  picked_->SetLines(lines);
  picked_->SetPolys(polys);
  picked_->GetCellData()->SetScalars(colours);
  picked_->Modified();
  updateCaption();
  render();
}

bool DepthCloudView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == embeddedOpenGLWindow()) {
    if (event->type() == QEvent::MouseButtonPress) {
      press_pos_ = static_cast<QMouseEvent*>(event)->pos();
    } else if (event->type() == QEvent::MouseButtonRelease) {
      const auto* e = static_cast<QMouseEvent*>(event);
      // A click, not the end of a turn of the view.
      if (e->button() == Qt::LeftButton && (e->pos() - press_pos_).manhattanLength() <= 3) {
        if (const int track = trackAt(e->pos()); track >= 0) emit trackClicked(track);
        if (const auto p = pointAt(e->pos())) pick(*p);
      }
    }
  }
  return QVTKOpenGLStereoWidget::eventFilter(watched, event);
}

QImage DepthCloudView::picture() {
  // Read back from VTK's own framebuffer after a render: the window's is only updated when
  // Qt next paints it.
  renderNow();
  vtkNew<vtkWindowToImageFilter> reader;
  reader->SetInput(renderWindow());
  reader->SetInputBufferTypeToRGB();
  reader->ReadFrontBufferOff();
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  QImage image(dims[0], dims[1], QImage::Format_RGB888);
  const auto* pixels = static_cast<const unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom to top
    std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + static_cast<size_t>(y) * dims[0] * 3, static_cast<size_t>(dims[0]) * 3);
  return image;
}

void DepthCloudView::setPolylines(const std::vector<Polyline>& lines) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  auto colours = colourArray();
  num_polylines_ = 0;
  for (const Polyline& line : lines) {
    if (line.points.size() < 2) continue;
    cells->InsertNextCell(static_cast<vtkIdType>(line.points.size()));
    for (const auto& p : line.points) cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
    appendColour(colours, line.colour);
    ++num_polylines_;
  }
  lines_->SetPoints(points);
  lines_->SetLines(cells);
  lines_->GetCellData()->SetScalars(colours);
  lines_->Modified();
  render();
}

vtkPolyData* DepthCloudView::polylineData() const { return lines_.Get(); }

DepthCloudView::~DepthCloudView() = default;

void DepthCloudView::setOptions(const DepthCloudOptions& options) {
  options.check();
  options_ = options;
  if (camera_) builder_ = std::make_unique<DepthCloudBuilder>(*camera_, options_);
}

void DepthCloudView::setCamera(const Camera& camera) {
  camera_ = std::make_unique<Camera>(camera);
  builder_ = std::make_unique<DepthCloudBuilder>(camera, options_);
  has_color_range_ = false;
  has_view_ = false;
  setMessage(tr("no depth"));
  resetView();
}

void DepthCloudView::setDepth(const cv::Mat& depth, int frame) {
  frame_ = frame;
  if (!builder_) {
    setMessage(tr("no camera"), frame);
    return;
  }
  if (depth.empty()) {
    setMessage(tr("no depth for frame %1").arg(QString::fromStdString(frameFileStem(frame))), frame);
    return;
  }
  cloud_ = builder_->build(depth);
  message_.clear();
  points_note_.clear();
  mapper_->SetColorModeToMapScalars();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(cloud_.size()));
  vtkNew<vtkFloatArray> depths;
  depths->SetName("depth_mm");
  depths->SetNumberOfValues(static_cast<vtkIdType>(cloud_.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(cloud_.size()), static_cast<vtkIdType>(cloud_.size()));
  for (size_t i = 0; i < cloud_.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, cloud_.points[i].x(), cloud_.points[i].y(), cloud_.points[i].z());
    depths->SetValue(id, cloud_.depths[i]);
    vertices->InsertNextCell(1, &id);
  }
  poly_data_->Initialize();
  poly_data_->SetPoints(points);
  poly_data_->SetVerts(vertices);
  poly_data_->GetPointData()->SetScalars(depths);
  poly_data_->Modified();

  if (!has_color_range_ && !cloud_.empty()) {
    color_range_[0] = cloud_.min_depth;
    color_range_[1] = std::max(cloud_.max_depth, cloud_.min_depth + 1.0f);
    lookup_table_->SetTableRange(color_range_);
    has_color_range_ = true;
  }
  actor_->SetVisibility(!cloud_.empty());
  scalar_bar_->SetVisibility(has_color_range_);
  message_actor_->SetInput(cloud_.empty() ? "no valid depth in this frame" : "");
  updateCaption();
  // The first cloud of a camera decides the default view; later frames keep the user's.
  if (!has_view_ && !cloud_.empty()) resetView();
  render();
}

void DepthCloudView::setColouredPoints(const std::vector<Eigen::Vector3f>& world, const std::vector<QColor>& colours,
                                       const QString& what, int frame) {
  frame_ = frame;
  message_.clear();
  points_note_ = what;
  cloud_ = DepthCloud();
  cloud_.points = world;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  auto rgb = colourArray();
  vtkNew<vtkCellArray> vertices;
  for (size_t i = 0; i < world.size(); ++i) {
    const vtkIdType id = points->InsertNextPoint(world[i].x(), world[i].y(), world[i].z());
    appendColour(rgb, i < colours.size() ? colours[i] : QColor(Qt::gray));
    vertices->InsertNextCell(1, &id);
  }
  poly_data_->Initialize();
  poly_data_->SetPoints(points);
  poly_data_->SetVerts(vertices);
  poly_data_->GetPointData()->SetScalars(rgb);
  poly_data_->Modified();
  mapper_->SetColorModeToDirectScalars();
  actor_->SetVisibility(!world.empty());
  scalar_bar_->VisibilityOff();  // the colours are not depths
  message_actor_->SetInput(world.empty() ? "no scene-flow points in this frame" : "");
  updateCaption();
  render();
}

void DepthCloudView::setMessage(const QString& message, int frame) {
  frame_ = frame;
  message_ = message;
  cloud_ = DepthCloud();
  points_note_.clear();
  poly_data_->Initialize();
  poly_data_->Modified();
  actor_->VisibilityOff();
  scalar_bar_->SetVisibility(has_color_range_);
  // VTK does not wrap text; "FILE: problem" is put on two lines so that it fits.
  QString lines = message;
  message_actor_->SetInput(lines.replace(": ", ":\n").toStdString().c_str());
  updateCaption();
  render();
}

void DepthCloudView::resetView() {
  vtkCamera* view = renderer_->GetActiveCamera();
  if (!camera_) {
    renderer_->ResetCamera();
    render();
    return;
  }
  // Camera axes in world coordinates: x_c = R X + t, so the rows of R are the axes.
  const Eigen::Vector3d forward = camera_->opticalAxis();
  const Eigen::Vector3d up = -camera_->R.row(1).transpose();  // image v points down
  const double fov = 2.0 * std::atan(0.5 * camera_->height / camera_->fy());
  Eigen::Vector3d focal = camera_->center() + 1000.0 * forward;
  double distance = 1000.0;
  if (!cloud_.empty()) {
    // Aim at the middle of the cloud (which the mouse then turns it about) and step back
    // until every point is in view with a margin. Standing back further than cam0 shows
    // the cloud's depth as parallax: what is near stands off what is behind it.
    // (vtkRenderer::ResetCamera() would fit a bounding sphere, which leaves a deep cloud
    // small, and it sets the view angle back to 30 degrees.)
    double b[6];
    poly_data_->GetBounds(b);
    focal = Eigen::Vector3d((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
    const Eigen::Vector3d right = forward.cross(up);
    const int* size = renderer_->GetSize();
    const double aspect = size[0] > 0 && size[1] > 0 ? double(size[0]) / size[1] : 4.0 / 3.0;
    const double tan_y = std::tan(fov / 2) / 1.1;  // a 10% margin
    const double tan_x = tan_y * aspect;
    // From focal - d * forward, point q (relative to focal) is in view when
    // |q . right| <= (d + q . forward) tan_x, and the same for up.
    distance = 1.0;
    for (const Eigen::Vector3f& p : cloud_.points) {
      const Eigen::Vector3d q = p.cast<double>() - focal;
      const double z = q.dot(forward);
      distance = std::max({distance, std::abs(q.dot(right)) / tan_x - z, std::abs(q.dot(up)) / tan_y - z, 1.0 - z});
    }
    has_view_ = true;
  }
  const Eigen::Vector3d position = focal - distance * forward;
  view->SetFocalPoint(focal.data());
  view->SetPosition(position.data());
  view->SetViewUp(up.data());
  view->SetViewAngle(fov * 180.0 / kPi);
  render();
}

vtkPolyData* DepthCloudView::polyData() const { return poly_data_.Get(); }

vtkRenderer* DepthCloudView::renderer() const { return renderer_.Get(); }

void DepthCloudView::updateCaption() {
  QString text = points_note_.isEmpty() ? tr("cam0 depth") : tr("stage 1");
  if (frame_ >= 0) text += tr("   frame %1").arg(QString::fromStdString(frameFileStem(frame_)));
  if (!cloud_.empty()) text += tr("   %1 points").arg(cloud_.size());
  if (!points_note_.isEmpty()) text += "\n" + points_note_;
  const auto xyz = [](const Eigen::Vector3d& p) {
    return QString("(%1, %2, %3)").arg(p.x(), 0, 'f', 0).arg(p.y(), 0, 'f', 0).arg(p.z(), 0, 'f', 0);
  };
  if (picks_.size() == 1) text += tr("\npicked %1 mm").arg(xyz(picks_[0]));
  if (picks_.size() == 2)
    text += tr("\npicked %1 and %2 mm: %3 mm apart").arg(xyz(picks_[0]), xyz(picks_[1])).arg(pickedDistance(), 0, 'f', 1);
  caption_->SetInput(text.toStdString().c_str());
}

void DepthCloudView::render() {
  if (deferring_ > 0) {
    render_pending_ = true;
    return;
  }
  render_pending_ = false;
  renderer_->ResetCameraClippingRange();
  // Qt paints the widget when the event loop gets there (paintGL renders the scene): one
  // render however many changes a frame brings, and none for a hidden view. While frames
  // come faster than min_render_interval_ms_ (playing, scrubbing), the latest is rendered
  // once the interval is over: a render of a large cloud with software OpenGL costs tens of
  // ms, which would hold up the camera views and the timeline.
  const qint64 since = last_render_.isValid() ? last_render_.elapsed() : min_render_interval_ms_;
  if (since >= min_render_interval_ms_) {
    last_render_.start();
    embeddedOpenGLWindow()->update();
  } else if (!throttle_->isActive()) {
    throttle_->start(static_cast<int>(min_render_interval_ms_ - since));
  }
}

void DepthCloudView::renderNow() {
  render_pending_ = false;
  throttle_->stop();
  last_render_.start();
  renderer_->ResetCameraClippingRange();
  renderWindow()->Render();
}

void DepthCloudView::endChanges() {
  if (deferring_ > 0 && --deferring_ == 0 && render_pending_) render();
}

}  // namespace triact
