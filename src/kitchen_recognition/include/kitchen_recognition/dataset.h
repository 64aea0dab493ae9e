// Reading the labelled views written by make_recognition_dataset: one
// organized PCD per camera view plus a JSON file with the up vector and each
// object's label, shape category, visibility and pixel indices.
#pragma once

#include "kitchen_recognition/object_view.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kitchen_recognition
{
struct DatasetObject
{
  std::string label;
  Shape shape = Shape::kUnknown;
  float visibility = 1.f;    ///< unoccluded fraction of the object's pixels
  std::vector<int> indices;  ///< row * width + column, pixels with depth
};

struct DatasetView
{
  std::string json_path;
  std::string cloud_path;
  int seed = 0;
  double time = 0;  ///< scene time: orders the frames of one scene and camera
  std::string camera;
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();  ///< world up in the cloud's frame
  std::vector<DatasetObject> objects;
};

/// Every view under dir/views, sorted by file name (seed, frame, camera).
/// Throws std::runtime_error naming the file for a missing directory, an
/// unreadable JSON file or a missing key.
std::vector<DatasetView> readDataset(const std::string& dir);

/// The view's organized cloud, read with kitchen_perception::loadPcd: throws
/// kitchen_perception::InputError (a std::invalid_argument) "<path>: <problem>" for a
/// missing, empty, truncated or malformed file.
Cloud::Ptr loadCloud(const DatasetView& view);

}  // namespace kitchen_recognition
