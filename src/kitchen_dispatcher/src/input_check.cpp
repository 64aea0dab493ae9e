#include "kitchen_dispatcher/input_check.h"

namespace kitchen_dispatcher
{
std::string frameProblem(std::size_t object_count, std::size_t max_objects)
{
  if (object_count > max_objects)
    return std::to_string(object_count) + " objects, more than the limit of " + std::to_string(max_objects) + " (~max_objects)";
  return "";
}

std::string observationProblem(const ObjectObservation& observation)
{
  if (!observation.centre.allFinite())
    return "its position is not finite";
  if (!observation.orientation.coeffs().allFinite())
    return "its orientation is not finite";
  if (observation.orientation.norm() < 1e-6)
    return "its orientation quaternion is zero";
  if (!observation.dimensions.allFinite())
    return "its dimensions are not finite";
  if ((observation.dimensions.array() < 0.0).any())
    return "its dimensions are negative";
  return "";
}
}  // namespace kitchen_dispatcher
