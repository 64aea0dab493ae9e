// Captured views: one object's pixels cut out of an organized cloud and
// written in the dataset format (dataset.h) that train_recogniser reads. A
// capture directory (capture_object's output) and a model's training/
// directory (what retraining with --base needs) are both this format.
#pragma once

#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/object_view.h"
#include "kitchen_recognition/recogniser.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace kitchen_recognition
{
/// One labelled object view, small enough to keep thousands of: the object's
/// pixel rectangle (plus a border) of the organized cloud, in the camera
/// frame, so the viewpoint is the origin as in make_recognition_dataset's views.
struct CapturedView
{
  Cloud::Ptr cloud;                                ///< organized, camera frame
  std::vector<int> indices;                        ///< the object's pixels, row * width + column of `cloud`
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();   ///< world up in the camera frame
  std::string label;                               ///< an object name, or kBackgroundLabel (the reject class)
  Shape shape = Shape::kUnknown;                   ///< kUnknown only for kBackgroundLabel
  std::string camera;
  double time = 0;
};

/// Cuts the pixels `indices` of the organized `cloud` (in the frame whose
/// pose in the camera frame is `camera_from_cloud`, +z of that frame up for
/// a world-frame cloud: pass `up_in_cloud`) out with a `border` of pixels
/// and moves them to the camera frame. Throws InputError for an unorganized
/// cloud, no indices or indices outside it.
CapturedView cropView(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Isometry3f& camera_from_cloud,
                      const Eigen::Vector3f& up_in_cloud, int border = 2);

/// The view as read back from a dataset or capture directory.
CapturedView capturedView(const DatasetView& view, const DatasetObject& object, const Cloud& cloud);

/// Throws std::runtime_error "<dir>: exists and is not empty (nothing
/// overwritten)" unless `dir` is absent or an empty directory.
void requireNewDirectory(const std::string& dir);

/// Writes every view as <stem>.pcd and <stem>.json under `dir`/views, the stem
/// being the label and a running number. `dir` must not exist or be empty:
/// nothing is overwritten. Throws std::runtime_error naming the file.
void writeCapturedViews(const std::string& dir, const std::vector<CapturedView>& views);

/// Every object view of the dataset or capture directories, in their order.
/// Throws as readDataset and loadCloud.
std::vector<CapturedView> readCapturedViews(const std::vector<std::string>& dirs);

/// The directory beside a model's files that holds the views it was trained on.
std::string trainingViewsDir(const std::string& model_dir);

/// Saves the model and, under trainingViewsDir, the views it was trained on
/// (what retraining with more objects needs). Written beside `dir` first and
/// moved in place at the end, so a failure leaves `dir` as it was. Throws
/// ModelError or std::runtime_error.
void saveModel(const Recogniser& model, const std::vector<CapturedView>& training, const std::string& dir);

/// Extent of the view's points along up, 2nd to 98th percentile (m): what
/// tells the object from the object merged with the hand that turns it.
float viewHeight(const CapturedView& view);

}  // namespace kitchen_recognition
