// The counting steps of evaluate_recognition, apart from reading the data so that
// each can be tested alone: a segment's recognition as the nodelet gives it, the
// confusion matrices of the raw and the temporally smoothed results, the
// non-objects (arm, hand) given an object's name, the threshold sweep and the
// per-frame times.
#pragma once

#include "bag_segments.h"
#include "tool_common.h"

#include "kitchen_recognition/evaluation.h"
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <limits>
#include <ostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace kitchen_recognition
{
namespace tools
{
/// A recognised object and where it was seen, for the temporal smoothing.
struct SegmentResult
{
  Recognition recognition;
  Eigen::Vector3f centroid = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
};

/// The recognition of a bag segment as the nodelet publishes it: a segment too small
/// to view (InputError) is kUnknownLabel with zero probabilities and no centroid.
SegmentResult recogniseSegment(const Recogniser& recogniser, const CameraFrame& frame, const Segment& segment);

/// Predictions for the segments that are no object (arm, hand, fragments of the room).
struct NonObjects
{
  int segments = 0;
  std::map<std::string, int> labelled;  ///< predicted label -> count (kUnknownLabel included)
  void add(const std::string& predicted) { ++segments, ++labelled[predicted]; }
  /// The non-objects given an object's name.
  int falseLabels() const;
  void print(const std::string& title) const;
  /// segments, false_labels, false_label_rate and labelled_as into the current object.
  void write(Json& json) const;
};

/// The best class of one segment before the unknown threshold, for the sweep.
struct Scored
{
  std::string truth, best;
  float confidence;
};

struct SweepPoint
{
  float threshold;
  double mean_class_accuracy;  ///< over the object segments
  int non_objects_named;
};
/// What a confidence threshold would trade, for thresholds 0, 0.05 ... 0.95: the label is
/// the best class if its probability reaches the threshold (and it is not
/// kBackgroundLabel), else unknown.
std::vector<SweepPoint> thresholdSweep(const std::vector<Scored>& scored, const std::vector<std::string>& object_labels);

/// The raw results of the bag segments.
struct SegmentTally
{
  explicit SegmentTally(const std::vector<std::string>& object_labels);
  /// Counts one segment; false (counted in other_labels only) for an object the
  /// model does not know.
  bool add(const SegmentTruth& truth, const Recognition& r, const Recogniser& recogniser);
  /// The non-objects given the name of the object they touch (the arm holding it).
  int namedAsTouchedObject() const;

  std::set<std::string> known;
  ConfusionMatrix matrix;
  ConfusionMatrix shapes;
  NonObjects non_objects;
  std::map<std::string, int> non_object_overlap;  ///< falsely named non-objects whose name is the object they touch
  std::vector<Scored> scored;
  std::size_t other_labels = 0;
};

/// The objects of one frame that the smoothing can track.
struct FrameResults
{
  std::vector<Eigen::Vector3f> centroids;
  std::vector<Recognition> results;
  std::vector<std::string> truths;
  void add(const SegmentResult& s, const std::string& truth);
};

/// Temporal smoothing over the frames of each sequence (a camera of a bag, a scene
/// and camera of a dataset), counted as the raw results.
struct SmoothedTally
{
  SmoothedTally(const std::vector<std::string>& object_labels, const TemporalSmoothingParams& params);
  void add(const std::string& sequence, const FrameResults& frame, const Recogniser& recogniser);
  /// Forgets the tracks (a new bag: its cameras' sequences start again).
  void restart() { smoothers.clear(); }

  TemporalSmoothingParams params;
  std::map<std::string, TemporalSmoother> smoothers;
  ConfusionMatrix matrix;
  NonObjects non_objects;
};

/// CPU times per camera frame and per object of a bag evaluation.
struct FrameTimes
{
  void add(const CameraFrame& frame, double recognition_ms);
  std::vector<double> object_ms, recognition_ms, segmentation_ms, frame_ms, steady_frame_ms, decode_ms;
};

/// Everything evaluate_recognition --bag counts, frame by frame.
struct BagEvaluation
{
  /// `smoothing` null: no temporal smoothing.
  BagEvaluation(const Recogniser& recogniser, const TemporalSmoothingParams* smoothing);
  /// Recognises and counts every segment of `frame`, times it and smooths it per camera;
  /// writes a CSV row per miss to `errors` unless it is null.
  void add(const CameraFrame& frame, std::ostream* errors);

  const Recogniser& recogniser;
  bool temporal;
  SegmentTally tally;
  SmoothedTally smoothed;
  FrameTimes times;
  std::size_t segments = 0, frames = 0;
};

/// The CSV header of BagEvaluation's misses.
extern const char* const kBagErrorsHeader;

}  // namespace tools
}  // namespace kitchen_recognition
