// Checks of the camera pipelines' objects before fusion: one bad frame or object is left
// out (and reported by the node) instead of spreading NaN through the fused boxes, the
// markers and the occupancy grid, or stalling the fusion with a huge frame.
#pragma once

#include "kitchen_dispatcher/object_fusion.h"

#include <cstddef>
#include <string>

namespace kitchen_dispatcher
{
/** Why a camera frame of `object_count` objects is not fused at all, "" when it is. */
std::string frameProblem(std::size_t object_count, std::size_t max_objects);

/** Why one observation as received (before the world transform) is left out, "" when it is
 *  fused: a non-finite centre, orientation or size, a zero orientation quaternion, a negative
 *  size. Any other quaternion is a rotation once normalised. */
std::string observationProblem(const ObjectObservation& observation);
}  // namespace kitchen_dispatcher
