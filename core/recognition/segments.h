#pragma once
// Recognised segments (segments.csv) from the per-frame recognition.

#include <vector>

#include "core/io/labels.h"
#include "core/recognition/recogniser.h"

namespace triact {

// Runs of one action over consecutive frames; a run shorter than min_frames joins the run
// before it (the recogniser's flicker is no segment of its own).
std::vector<Segment> segmentsFromFrames(const std::vector<RecognitionFrame>& frames, int min_frames = 3);

}  // namespace triact
