#include "recognition_tally.h"

#include <algorithm>
#include <iostream>

namespace kitchen_recognition
{
namespace tools
{
SegmentResult recogniseSegment(const Recogniser& recogniser, const CameraFrame& frame, const Segment& segment)
{
  SegmentResult s;
  try
  {
    const ObjectView view(*frame.cloud, segment.indices, frame.up, frame.viewpoint, recogniser.viewParams());
    s.recognition = recogniser.recognise(view);
    s.centroid = view.centroid();
  }
  catch (const InputError&)
  {
    s.recognition.label = kUnknownLabel;  // as the nodelet: published as unknown
    s.recognition.probabilities.assign(recogniser.labels().size(), 0.f);
  }
  return s;
}

int NonObjects::falseLabels() const
{
  int n = 0;
  for (const auto& [label, count] : labelled)
    if (label != kUnknownLabel)
      n += count;
  return n;
}

void NonObjects::print(const std::string& title) const
{
  std::cout << title << segments << " segments, " << falseLabels() << " given an object's name:";
  for (const auto& [label, count] : labelled)
    std::cout << " " << label << " " << count;
  std::cout << "\n";
}

void NonObjects::write(Json& json) const
{
  json.key("segments").value(segments).key("false_labels").value(falseLabels());
  json.key("false_label_rate").value(segments ? double(falseLabels()) / segments : 0.0);
  json.key("labelled_as").beginObject();
  for (const auto& [label, count] : labelled)
    json.key(label).value(count);
  json.endObject();
}

std::vector<SweepPoint> thresholdSweep(const std::vector<Scored>& scored, const std::vector<std::string>& object_labels)
{
  std::vector<SweepPoint> sweep;
  for (float t = 0.f; t < 0.96f; t += 0.05f)
  {
    ConfusionMatrix m(object_labels);
    int named = 0;
    for (const Scored& s : scored)
    {
      const std::string label = s.confidence >= t && s.best != kBackgroundLabel ? s.best : kUnknownLabel;
      if (s.truth == kBackgroundLabel)
        named += label != kUnknownLabel;
      else
        m.add(s.truth, label);
    }
    sweep.push_back({ t, m.meanClassAccuracy(), named });
  }
  return sweep;
}

SegmentTally::SegmentTally(const std::vector<std::string>& object_labels)
  : known(object_labels.begin(), object_labels.end())
  , matrix(object_labels)
  , shapes({ shapeName(kShapes[0]), shapeName(kShapes[1]) })
{
}

bool SegmentTally::add(const SegmentTruth& truth, const Recognition& r, const Recogniser& recogniser)
{
  if (truth.label != kBackgroundLabel && !known.count(truth.label))
  {
    ++other_labels;
    return false;
  }
  const auto best = std::max_element(r.probabilities.begin(), r.probabilities.end());
  scored.push_back({ truth.label, recogniser.labels()[std::size_t(best - r.probabilities.begin())], *best });
  if (truth.label == kBackgroundLabel)
  {
    non_objects.add(r.label);
    if (r.label != kUnknownLabel && r.label == truth.overlap)
      ++non_object_overlap[r.label];
    return true;
  }
  matrix.add(truth.label, r.label);
  if (r.shape_probabilities[0] + r.shape_probabilities[1] > 0)
    shapes.add(shapeName(recogniser.shapeOf(truth.label)), shapeName(likelierShape(r.shape_probabilities)));
  return true;
}

int SegmentTally::namedAsTouchedObject() const
{
  int n = 0;
  for (const auto& [label, count] : non_object_overlap)
    n += count;
  return n;
}

void FrameResults::add(const SegmentResult& s, const std::string& truth)
{
  const Recognition& r = s.recognition;
  // Only what the nodelet's smoother would track: a view with a centroid and a shape.
  if (!s.centroid.allFinite() || r.probabilities.empty() || r.shape_probabilities[0] + r.shape_probabilities[1] <= 0)
    return;
  centroids.push_back(s.centroid);
  results.push_back(r);
  truths.push_back(truth);
}

SmoothedTally::SmoothedTally(const std::vector<std::string>& object_labels, const TemporalSmoothingParams& p)
  : params(p), matrix(object_labels)
{
}

void SmoothedTally::add(const std::string& sequence, const FrameResults& frame, const Recogniser& recogniser)
{
  auto it = smoothers.find(sequence);
  if (it == smoothers.end())
    it = smoothers.emplace(sequence, TemporalSmoother(params)).first;
  const std::vector<Recognition> smoothed = it->second.update(frame.centroids, frame.results, recogniser);
  for (std::size_t i = 0; i < smoothed.size(); ++i)
  {
    if (frame.truths[i] == kBackgroundLabel)
      non_objects.add(smoothed[i].label);
    else
      matrix.add(frame.truths[i], smoothed[i].label);
  }
}

void FrameTimes::add(const CameraFrame& frame, double recognition)
{
  recognition_ms.push_back(recognition);
  segmentation_ms.push_back(frame.segmentation_cpu_ms);
  decode_ms.push_back(frame.decode_cpu_ms);
  frame_ms.push_back(frame.segmentation_cpu_ms + recognition);
  if (!frame.icp_frame)
    steady_frame_ms.push_back(frame.segmentation_cpu_ms + recognition);
}

const char* const kBagErrorsHeader =
    "bag,camera,time,truth,overlap,fraction,points,predicted,label_confidence,p_box,p_cylinder";

BagEvaluation::BagEvaluation(const Recogniser& r, const TemporalSmoothingParams* smoothing)
  : recogniser(r)
  , temporal(smoothing != nullptr)
  , tally(r.objectLabels())
  , smoothed(r.objectLabels(), smoothing ? *smoothing : TemporalSmoothingParams())
{
}

void BagEvaluation::add(const CameraFrame& frame, std::ostream* errors)
{
  ++frames;
  const double frame_start = cpuMs();
  FrameResults results;
  for (const Segment& segment : frame.segments)
  {
    ++segments;
    const double start = cpuMs();
    const SegmentResult s = recogniseSegment(recogniser, frame, segment);
    times.object_ms.push_back(cpuMs() - start);
    if (!tally.add(segment.truth, s.recognition, recogniser))
      continue;
    const Recognition& r = s.recognition;
    const SegmentTruth& truth = segment.truth;
    if (errors && r.label != truth.label)
      *errors << frame.bag << "," << frame.camera << "," << frame.time << "," << truth.label << "," << truth.overlap
              << "," << truth.fraction << "," << truth.points << "," << r.label << "," << r.label_confidence << ","
              << r.shape_probabilities[0] << "," << r.shape_probabilities[1] << "\n";
    results.add(s, truth.label);
  }
  times.add(frame, cpuMs() - frame_start);
  if (temporal)
    smoothed.add(frame.camera, results, recogniser);
}

}  // namespace tools
}  // namespace kitchen_recognition
