#pragma once
// A small valid sequence written into a folder for io tests (64x48 images, seeded content).

#include <string>
#include <vector>

#include "core/geometry/rig.h"

namespace triact::test {

// Pinhole cameras of one size, cam1 150 mm right of cam0 and cam2 150 mm below it.
Rig tinyRig(int width = 64, int height = 48, double focal = 80.0);
// Writes frames `frames` with rig.yaml, task.yaml, labels.csv, groundtruth.csv, frames.csv
// and depth maps; returns the folder.
std::string writeTinySequence(const std::string& dir, const std::vector<int>& frames = {0, 1, 2, 3, 4},
                              unsigned seed = 1);

}  // namespace triact::test
