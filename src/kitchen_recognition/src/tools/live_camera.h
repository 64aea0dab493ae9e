// Camera frames of a running camera (/camN/sd/points, a kinect2_bridge or
// kitchen_sim) through kitchen_perception's Pipeline, as forEachCameraFrame
// gives a bag's: ICP against the camera's reference cloud on the first
// frames, starting from tf's world -> camera transform.
#pragma once

#include "bag_segments.h"

namespace kitchen_recognition
{
namespace tools
{
/// Starts a ROS node (argc, argv: its remappings) and calls `visit` for each
/// cloud of /<camera>/sd/points until `max_frames` frames or Ctrl-C. Throws
/// std::runtime_error when no cloud comes for 10 s or the transform is missing.
void forEachLiveFrame(int argc, char** argv, const std::string& camera, const BagSegmentsOptions& options,
                      int max_frames, const std::function<void(const CameraFrame&)>& visit);

}  // namespace tools
}  // namespace kitchen_recognition
