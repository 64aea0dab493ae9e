// capture_object: teaches the recogniser an object without ground truth. The
// object stands alone on the table (a hand may come and turn it); every
// camera frame goes through the camera pipeline (kitchen_perception's
// Pipeline: ICP against the camera's reference cloud, segmentation), and a
// frame with exactly one table segment gives a labelled view of the object,
// written in the dataset format train_recogniser --captures reads.
#include "bag_segments.h"
#include "live_camera.h"
#include "tool_common.h"

#include "kitchen_recognition/captured_view.h"
#include "kitchen_recognition/recogniser.h"

#include <ros/package.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

using namespace kitchen_recognition;

namespace
{
const char* const kUsage =
    "--name NAME (--bag FILE... | --camera camN) --out DIR [--frames N] [--shape box|cylinder]\n"
    "  [--model MODEL_DIR] [--min-views N] [--perception-params YAML] [--reference-dir DIR|none]\n"
    "  --name NAME            the object's name; 'unknown' captures the reject class: only a hand over the table\n"
    "  --bag FILE...          recorded camera images (as kitchen_sim record writes them)\n"
    "  --camera camN          the running camera's /camN/sd/points\n"
    "  --out DIR              new capture directory (views/*.pcd, views/*.json); must not exist or be empty\n"
    "  --frames N             camera frames to look at (default: the whole bags; 150 from a camera)\n"
    "  --shape box|cylinder   the object's shape (default: the majority of --model's shape stage over the views)\n"
    "  --model MODEL_DIR      model whose shape stage decides the shape (default: this package's models/improved)\n"
    "  --min-views N          fewer views is an error (default 20)\n"
    "  --perception-params Y  kitchen_perception stage parameters (default its config/default.yaml)\n"
    "  --reference-dir DIR    <camera>.pcd ICP reference clouds (default kitchen_bringup's; none = tf as it is)";

// A view whose height is this far (relative) from the capture's median is the
// object merged with the hand that turns it, or the hand alone.
constexpr float kHeightTolerance = 0.2f;

struct Tally
{
  int frames = 0, no_segment = 0, several = 0, other_size = 0;
};

/// Keeps the views of the capture's typical height (objects only: a hand has none).
std::vector<CapturedView> typicalHeight(std::vector<CapturedView> views, Tally& tally)
{
  if (views.empty() || views.front().label == kBackgroundLabel)
    return views;
  std::vector<float> heights;
  for (const auto& v : views)
    heights.push_back(viewHeight(v));
  std::vector<float> sorted = heights;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  const float median = sorted[sorted.size() / 2];
  std::vector<CapturedView> kept;
  for (std::size_t i = 0; i < views.size(); ++i)
    if (std::abs(heights[i] - median) <= kHeightTolerance * median)
      kept.push_back(std::move(views[i]));
  tally.other_size = int(views.size() - kept.size());
  return kept;
}

/// The shape most of the views get from the model's shape stage.
Shape majorityShape(const std::vector<CapturedView>& views, const std::string& model_dir, std::string& reason)
{
  const Recogniser model = Recogniser::load(model_dir);
  std::array<int, 2> votes{};
  for (const auto& v : views)
    try
    {
      const Recognition r = model.recognise(*v.cloud, v.indices, v.up);
      ++votes[likelierShape(r.shape_probabilities) == kShapes[0] ? 0 : 1];
    }
    catch (const InputError&)
    {
    }
  const int winner = votes[0] >= votes[1] ? 0 : 1;
  reason = std::to_string(votes[winner]) + " of " + std::to_string(votes[0] + votes[1]) + " views by " + model_dir;
  return kShapes[std::size_t(winner)];
}

std::vector<CapturedView> collect(const tools::Args& args, int argc, char** argv, const std::string& label,
                                  int max_frames, Tally& tally)
{
  // No ground truth to label the segments with: the labelling's fraction is unused.
  const tools::BagSegmentsOptions source = tools::bagSegmentsOptions(args, SegmentLabellingParams().min_fraction);
  std::vector<CapturedView> views;
  auto visit = [&](const tools::CameraFrame& frame) {
    if (tally.frames >= max_frames)
      return;
    ++tally.frames;
    if (frame.segments.size() != 1)
    {
      ++(frame.segments.empty() ? tally.no_segment : tally.several);
      return;
    }
    try
    {
      CapturedView view = cropView(*frame.cloud, frame.segments.front().indices, frame.world_from_camera.inverse(),
                                   Eigen::Vector3f::UnitZ());
      view.label = label;
      view.camera = frame.camera;
      view.time = frame.time;
      views.push_back(std::move(view));
    }
    catch (const InputError&)
    {
      ++tally.no_segment;
    }
  };
  if (args.has("camera"))
    tools::forEachLiveFrame(argc, argv, args.required("camera"), source, max_frames, visit);
  else
    for (const std::string& bag : args.list("bag"))
      tools::forEachCameraFrame(bag, source, visit);
  return views;
}
}  // namespace

int main(int argc, char** argv)
{
  const tools::Args args(argc, argv, kUsage,
                         { "name", "camera", "out", "frames", "shape", "model", "min-views", "perception-params",
                           "reference-dir" },
                         {}, { "bag" });
  const std::string name = args.required("name"), out = args.required("out");
  if (args.has("bag") == args.has("camera"))
    args.fail("give exactly one of --bag and --camera");
  if (name.empty() || name.find_first_of("/ ") != std::string::npos || name == kBackgroundLabel)
    args.fail("--name must be one word (no '/', no space; not '" + std::string(kBackgroundLabel) + "')");
  const Shape given_shape = shapeFromName(args.get("shape", "none"));
  if (args.has("shape") && given_shape == Shape::kUnknown)
    args.fail("--shape must be box or cylinder");
  const int min_views = int(args.number("min-views", 20));
  const int max_frames = int(args.number("frames", args.has("camera") ? 150 : 1e9));
  // The reject class: what the recogniser says `unknown` for.
  const std::string label = name == kUnknownLabel ? kBackgroundLabel : name;
  try
  {
    requireNewDirectory(out);
    Tally tally;
    std::vector<CapturedView> views = typicalHeight(collect(args, argc, argv, label, max_frames, tally), tally);
    const std::string summary = std::to_string(tally.frames) + " camera frames: " + std::to_string(views.size()) +
                                " views, skipped " + std::to_string(tally.no_segment) + " without a segment, " +
                                std::to_string(tally.several) + " with several, " + std::to_string(tally.other_size) +
                                " of another height";
    if (int(views.size()) < min_views)
      throw std::runtime_error("too few views of " + name + " (need " + std::to_string(min_views) + "): " + summary);
    std::string reason = "--shape";
    Shape shape = given_shape;
    if (label != kBackgroundLabel && shape == Shape::kUnknown)
      shape = majorityShape(views, args.get("model", ros::package::getPath("kitchen_recognition") + "/models/improved"),
                            reason);
    for (auto& v : views)
      v.shape = label == kBackgroundLabel ? Shape::kUnknown : shape;
    writeCapturedViews(out, views);
    std::cout << "capture_object: " << name << ": " << summary << "\n";
    if (label != kBackgroundLabel)
      std::cout << "capture_object: shape " << shapeName(shape) << " (" << reason << ")\n";
    std::cout << "capture_object: -> " << out << "/views\n";
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("capture_object", e);
  }
  return 0;
}
