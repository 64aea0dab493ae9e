#include "kitchen_perception/segmentation_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kitchen_perception
{
namespace
{
constexpr uint32_t kFirstObjectLabel = 20;  ///< mOSD: 0 unlabelled, 1-9 the table, objects from id 2

int objectId(uint32_t label) { return static_cast<int>(label / 10); }
}  // namespace

void SegmentationCounts::add(const SegmentationCounts& other)
{
  ground_truth += other.ground_truth;
  predicted += other.predicted;
  matched_gt += other.matched_gt;
  matched_pred += other.matched_pred;
  iou_sum += other.iou_sum;
  best_iou_sum += other.best_iou_sum;
  centred += other.centred;
  centre_error_sum += other.centre_error_sum;
}

double SegmentationCounts::precision() const { return predicted ? static_cast<double>(matched_pred) / predicted : 1.0; }

double SegmentationCounts::recall() const { return ground_truth ? static_cast<double>(matched_gt) / ground_truth : 1.0; }

double SegmentationCounts::meanCentreError() const
{
  return centred ? centre_error_sum / centred : std::numeric_limits<double>::quiet_NaN();
}

SegmentationCounts scoreSegmentation(const std::vector<uint32_t>& labels, const std::vector<Object>& objects,
                                     double iou_threshold, const std::map<int, Eigen::Vector3f>& true_centres,
                                     std::vector<ObjectMatch>* matches)
{
  std::map<int, int> gt_size;  // object id -> points
  for (uint32_t l : labels)
    if (l >= kFirstObjectLabel)
      ++gt_size[objectId(l)];
  SegmentationCounts c;
  c.ground_truth = static_cast<int>(gt_size.size());
  c.predicted = static_cast<int>(objects.size());
  std::map<int, std::pair<double, const Object*>> best_for_gt;  // id -> (IoU, prediction)
  for (const Object& o : objects)
  {
    std::map<int, int> overlap;
    for (int i : o.indices)
      if (labels.at(i) >= kFirstObjectLabel)
        ++overlap[objectId(labels[i])];
    double best = 0.0;
    for (const auto& [id, inter] : overlap)
    {
      const double iou = static_cast<double>(inter) / (gt_size[id] + static_cast<int>(o.indices.size()) - inter);
      best = std::max(best, iou);
      std::pair<double, const Object*>& entry = best_for_gt[id];
      if (iou > entry.first)
        entry = { iou, &o };
    }
    c.matched_pred += best >= iou_threshold;
  }
  if (matches)
    matches->clear();
  for (const auto& [id, points] : gt_size)
  {
    const auto found = best_for_gt.find(id);
    ObjectMatch result;
    result.id = id;
    result.best_iou = found == best_for_gt.end() ? 0.0 : found->second.first;
    c.best_iou_sum += result.best_iou;
    if (result.best_iou >= iou_threshold)
    {
      ++c.matched_gt;
      c.iou_sum += result.best_iou;
      const auto centre = true_centres.find(id);
      if (centre != true_centres.end())
      {
        result.centred = true;
        result.centre_offset = found->second.second->box.center - centre->second;
        ++c.centred;
        c.centre_error_sum += result.centre_offset.norm();
      }
    }
    if (matches)
      matches->push_back(result);
  }
  return c;
}

}  // namespace kitchen_perception
