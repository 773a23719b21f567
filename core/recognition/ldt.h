#pragma once
// The Levenshtein distance on trajectories (LDT), as the edit distance on real sequences
// (EDR, Chen, Özsu and Oria 2005): two 3D points match when they are closer than epsilon;
// substituting a point costs 0 for a match and 1 otherwise, inserting or deleting one costs 1.

#include <Eigen/Core>
#include <vector>

namespace triact {

using Trajectory = std::vector<Eigen::Vector3d>;

// The edit distance of `a` and `b` (an integer count, 0 for matching trajectories).
int ldtDistance(const Trajectory& a, const Trajectory& b, double epsilon_mm);
// 1 - distance / max(|a|, |b|): 1 for matching trajectories, 0 for nothing in common
// (two empty trajectories are alike: 1).
double ldtSimilarity(const Trajectory& a, const Trajectory& b, double epsilon_mm);
// The trajectory minus its mean: the shape without its place.
Trajectory centred(const Trajectory& t);

}  // namespace triact
