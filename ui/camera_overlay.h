#pragma once
// What a camera view draws over its image, in that camera's pixel coordinates: the tracks
// of a run reprojected (the ellipsoids' outlines, paper Sec. 2), the hand's track and its
// wrist estimate, the ground-truth hand points and the task's action locations. Built from
// the core's data with the view's rig camera, so CameraView itself knows no geometry.

#include <Eigen/Core>
#include <QColor>
#include <QString>
#include <array>
#include <vector>

#include "core/geometry/camera.h"
#include "core/geometry/ellipsoid.h"

namespace triact {

class Sequence;
struct RunResults;

// The kinds of overlay, each switched on and off by itself (View menu).
enum class OverlayKind { kTracks, kHand, kGroundTruth, kActions };
inline constexpr int kNumOverlayKinds = 4;

struct CameraOverlay {
  struct Track {
    ImageEllipse ellipse;  // px
    int track_id = 0;
    bool hand = false;  // the hand's track (hand.csv) in this frame
  };
  struct Marker {
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
    QString label;
    QColor colour;
  };
  std::vector<Track> tracks;
  bool has_wrist = false;  // a hand estimate in this frame
  Eigen::Vector2d wrist = Eigen::Vector2d::Zero();
  std::vector<Marker> ground_truth;  // wrist, fingertip, forearm when known
  std::vector<Marker> actions;       // the task's action locations
  // Stage 1's moving scene-flow points (when the user asks for them), a dot each.
  struct Dot {
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
    QColor colour;
  };
  std::vector<Dot> flow;

  bool empty() const { return tracks.empty() && !has_wrist && ground_truth.empty() && actions.empty() && flow.empty(); }
};

// A speed's colour: blue at rest to red at `max_mm_s` and above.
QColor speedColour(double speed_mm_s, double max_mm_s = 1000.0);

// A colour of its own for each track id, never the hand's highlight.
QColor trackColour(int track_id);
// The hand's track and wrist estimate.
inline QColor handColour() { return QColor(255, 220, 0); }

// The same things in 3D for the 3D view: the tracks' ellipsoids (reference set to cam0's
// rotation) and markers at the ground-truth hand points and the action locations, each kind
// left out where `visible` says so.
struct SceneOverlay {
  struct Glyph {
    Ellipsoid ellipsoid;
    QColor colour;
    int track_id = -1;
  };
  struct Marker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    QColor colour;
  };
  std::vector<Glyph> ellipsoids;
  std::vector<Marker> markers;
};
SceneOverlay makeSceneOverlay(const Sequence& sequence, const RunResults* results, int frame,
                              const std::array<bool, kNumOverlayKinds>& visible);

// The overlay of frame `frame` in camera `camera` of `sequence`'s rig; `results` may be
// null (no run yet). Things behind the camera are left out; things outside the image are
// kept (the view clips them).
CameraOverlay makeCameraOverlay(const Sequence& sequence, const RunResults* results, int camera, int frame);

}  // namespace triact
