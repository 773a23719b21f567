#include "ui/camera_overlay.h"

#include <algorithm>

#include "core/io/run_results.h"
#include "core/io/sequence.h"

namespace triact {
namespace {

// Points behind the camera have no image.
bool projectPoint(const Camera& cam, const Eigen::Vector3d& world, Eigen::Vector2d* pixel) {
  if (!world.allFinite() || cam.depth(world) <= 1.0) return false;
  *pixel = cam.project(world);
  return pixel->allFinite();
}

struct GroundTruthPoint {
  Eigen::Vector3d point;
  const char* label;
  QColor colour;
};

// The ground truth's hand points of `frame` (none when it has no row).
std::vector<GroundTruthPoint> groundTruthPoints(const Sequence& sequence, int frame) {
  if (!sequence.hasGroundTruth()) return {};
  auto it = sequence.groundTruth().find(frame);
  if (it == sequence.groundTruth().end()) return {};
  return {{it->second.wrist, "wrist", QColor(80, 255, 120)},
          {it->second.fingertip, "tip", QColor(80, 220, 255)},
          {it->second.forearm, "arm", QColor(255, 110, 220)}};
}

const QColor kActionColour(255, 150, 60);

}  // namespace

QColor speedColour(double speed_mm_s, double max_mm_s) {
  const double t = std::clamp(speed_mm_s / max_mm_s, 0.0, 1.0);
  return QColor::fromHsvF(0.667 * (1.0 - t), 1.0, 1.0);
}

QColor trackColour(int track_id) {
  // Golden-angle steps of hue keep neighbouring ids apart; the saturation below 255 keeps
  // every channel above 0, so no track is ever drawn in the hand's pure highlight.
  return QColor::fromHsv((track_id * 137 + 200) % 360, 200, 255);
}

CameraOverlay makeCameraOverlay(const Sequence& sequence, const RunResults* results, int camera, int frame) {
  CameraOverlay overlay;
  const Camera& cam = sequence.rig().cam(camera);
  if (results) {
    const HandRecord* hand = results->handAt(frame);
    const auto [first, last] = results->tracksAt(frame);
    for (const TrackRecord* t = first; t != last; ++t) {
      Ellipsoid e = t->ellipsoid;
      // tracks.csv holds theta and the axes in cam0's orientation (Ellipsoid::reference).
      e.reference = sequence.rig().cam(0).R;
      CameraOverlay::Track track;
      if (!projectEllipsoid(e, cam, &track.ellipse)) continue;
      track.track_id = t->track_id;
      track.hand = hand && hand->track_id == t->track_id;
      overlay.tracks.push_back(track);
    }
    if (hand) overlay.has_wrist = projectPoint(cam, hand->wrist, &overlay.wrist);
  }
  for (const GroundTruthPoint& p : groundTruthPoints(sequence, frame)) {
    CameraOverlay::Marker m;
    if (!projectPoint(cam, p.point, &m.pixel)) continue;
    m.label = QString::fromLatin1(p.label);
    m.colour = p.colour;
    overlay.ground_truth.push_back(m);
  }
  // Without task.yaml the default task is only a guess for another rig: nothing to show.
  if (sequence.hasTask()) {
    for (const TaskAction& a : sequence.task().actions) {
      CameraOverlay::Marker m;
      if (!projectPoint(cam, a.location, &m.pixel)) continue;
      m.label = QString::fromStdString(a.name);
      m.colour = kActionColour;
      overlay.actions.push_back(m);
    }
  }
  return overlay;
}

SceneOverlay makeSceneOverlay(const Sequence& sequence, const RunResults* results, int frame,
                              const std::array<bool, kNumOverlayKinds>& visible) {
  SceneOverlay scene;
  const auto shown = [&](OverlayKind kind) { return visible[static_cast<int>(kind)]; };
  if (results) {
    const HandRecord* hand = results->handAt(frame);
    const auto [first, last] = results->tracksAt(frame);
    for (const TrackRecord* t = first; t != last; ++t) {
      const bool is_hand = hand && hand->track_id == t->track_id;
      if (!(shown(OverlayKind::kTracks) || (is_hand && shown(OverlayKind::kHand)))) continue;
      SceneOverlay::Glyph g{t->ellipsoid, is_hand && shown(OverlayKind::kHand) ? handColour() : trackColour(t->track_id),
                            t->track_id};
      g.ellipsoid.reference = sequence.rig().cam(0).R;
      scene.ellipsoids.push_back(g);
    }
    if (hand && shown(OverlayKind::kHand)) scene.markers.push_back({hand->wrist, handColour()});
  }
  if (shown(OverlayKind::kGroundTruth))
    for (const GroundTruthPoint& p : groundTruthPoints(sequence, frame))
      if (p.point.allFinite()) scene.markers.push_back({p.point, p.colour});
  if (shown(OverlayKind::kActions) && sequence.hasTask())
    for (const TaskAction& a : sequence.task().actions) scene.markers.push_back({a.location, kActionColour});
  return scene;
}

}  // namespace triact
