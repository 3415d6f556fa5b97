#pragma once
// Left/right mirror symmetry (docs/conventions.md, "Mirroring"). A car whose right corner of an
// axle is the exact mirror image (y -> -y) of its left one moves its right corner at a motion
// state exactly as the left corner moves at the mirrored state (heave, -roll, pitch, -steer);
// sweeps use that to solve only the left corner (SweepOptions::mirror).
#include "kinematics/channels.hpp"

namespace hardpoint {

// True when everything the solver and the channels read from `right` is the mirror image of
// `left`, compared exactly: the type, its points, the wheel, the rack travel (the same for both
// tie rods, so the left one at the opposite steering input is the mirror image) and every
// constraint of the linkage. A field added to CornerModel must be compared here too.
bool mirrors(const CornerModel& left, const CornerModel& right);

// The geometry of the mirror-image corner of the mirror-image car (ground-frame vectors
// mirrored, the rates along the body's z unchanged).
CornerGeometry mirrored(const CornerGeometry& g);

}  // namespace hardpoint
