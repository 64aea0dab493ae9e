// Object-level score of a segmentation against labelled points (mOSD's labels:
// object id = label / 10 for labels >= 20; the rest is table or unlabelled), by
// point-set IoU, and the error of the objects' box centres against true ones.
#pragma once

#include "kitchen_perception/object_segmentation.h"

#include <cstdint>
#include <map>
#include <vector>

namespace kitchen_perception
{
/// Counts of one scene or of several added up.
struct SegmentationCounts
{
  int ground_truth = 0, predicted = 0;
  int matched_gt = 0;    ///< ground-truth objects some prediction covers at IoU >= threshold
  int matched_pred = 0;  ///< predictions that cover some ground-truth object at IoU >= threshold
  double iou_sum = 0.0;       ///< over matched ground-truth objects
  double best_iou_sum = 0.0;  ///< over all ground-truth objects, 0 for one no prediction overlaps
  int centred = 0;                ///< matched ground-truth objects with a true centre
  double centre_error_sum = 0.0;  ///< m, over those

  void add(const SegmentationCounts& other);
  double precision() const;  ///< 1 with no prediction
  double recall() const;     ///< 1 with no ground truth
  double meanCentreError() const;  ///< m, NaN with no centred object
};

/// One ground-truth object's match: its best IoU with any prediction and,
/// when matched with a true centre, the offset of that prediction's box centre.
struct ObjectMatch
{
  int id = 0;
  double best_iou = 0.0;
  bool centred = false;
  Eigen::Vector3f centre_offset = Eigen::Vector3f::Zero();  ///< box centre minus true centre
};

/// Matches `objects` (indices into the labelled cloud) to the ground-truth
/// objects of `labels` at IoU >= `iou_threshold`. For each matched ground-truth
/// object with an entry in `true_centres` (object id -> centre, in the frame of
/// the objects' boxes) the centre error is the distance from the box centre of
/// its best-overlapping prediction, the centre a user positioning it is given.
/// `matches`, when given, receives one entry per ground-truth object, by id.
SegmentationCounts scoreSegmentation(const std::vector<uint32_t>& labels, const std::vector<Object>& objects,
                                     double iou_threshold, const std::map<int, Eigen::Vector3f>& true_centres = {},
                                     std::vector<ObjectMatch>* matches = nullptr);

}  // namespace kitchen_perception
