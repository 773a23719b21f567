#pragma once
// A small sequence with structured content, for GUI tests whose screenshots a person should
// be able to check at a glance (tiny_sequence.h has random images). Each camera's image is
// a gradient (horizontal for cam0, vertical for cam1, diagonal for cam2) with a bright disc
// moving right and a dark bar moving down with the frame, and "camC fF" printed on it.
// cam0's depth is a tilted plane (nearer at the bottom and on the right) with a box in front
// of it (a "hand", moving right with the frame) and a round hole without depth.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/rig.h"

namespace triact::test {

Rig patternRig(int width = 160, int height = 120);
// Depth (CV_16UC1, mm) that writePatternSequence writes for frame `frame`.
cv::Mat patternDepth(const Camera& cam0, int frame);
// Writes `frames` (frame time = 71 ms * frame) with depth for every frame except those in
// `frames_without_depth`; returns `dir`.
std::string writePatternSequence(const std::string& dir, const std::vector<int>& frames = {0, 1, 2, 4, 5},
                                 const std::vector<int>& frames_without_depth = {5}, unsigned seed = 7);

}  // namespace triact::test
