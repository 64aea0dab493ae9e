// evaluate_recognition: confusion matrix (thesis Fig 14.1), per-class and
// mean per-class accuracy and time per object of a trained model on a
// held-out make_recognition_dataset directory; with --bag, on
// kitchen_perception's segments of kitchen_sim bags labelled from the
// ground truth (also counting the non-objects given an object's name, and
// timing segmentation + recognition per frame); or, with --mosd, the shape
// stage alone on the real mOSD tabletop scenes (learn0-32 boxes, 33-44
// cylinders).
#include "bag_segments.h"
#include "recognition_tally.h"
#include "tool_common.h"

#include "kitchen_recognition/dataset.h"
#include "kitchen_recognition/evaluation.h"
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <kitchen_perception/pcd_file.h>

#include <opencv2/imgcodecs.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

using namespace kitchen_recognition;
namespace kp = kitchen_perception;

namespace
{
const char* const kUsage =
    "--models MODEL_DIR --json OUT (--dataset DIR | --bag FILE... | --mosd DIR) [--png OUT.png]\n"
    "  [--min-visibility F] [--unknown-threshold T] [--temporal W] [--errors OUT.csv]\n"
    "  [--perception-params YAML] [--reference-dir DIR|none] [--min-fraction F]\n"
    "  --dataset DIR          held-out views of make_recognition_dataset\n"
    "  --bag FILE...          kitchen_sim bags: kitchen_perception's segments, labelled from the ground truth;\n"
    "                         segments in no object's box are non-objects (arm, hand), counted apart\n"
    "  --perception-params Y  kitchen_perception stage parameters (default its config/default.yaml)\n"
    "  --reference-dir DIR    <camera>.pcd ICP reference clouds (default kitchen_bringup's config/ground_truth;\n"
    "                         none = the bag's tf; true = the simulator's true camera pose, no ICP)\n"
    "  --min-fraction F       a segment is an object when this fraction of it lies in the object's box (0.5)\n"
    "  --mosd DIR             real mOSD learn scenes: evaluates the shape stage only\n"
    "  --min-visibility F     skip objects less visible than this fraction (default 0.5)\n"
    "  --unknown-threshold T  override the model's threshold\n"
    "  --temporal W           also evaluate temporal smoothing (newest-frame weight W) over the frames of\n"
    "                         each scene and camera\n"
    "  --errors OUT.csv       list the misrecognised objects (view, truth, prediction, confidences)";

/// What --errors and --temporal ask for, set up alike for the dataset and the bag evaluation:
/// the CSV of the misses (open, with its header row, only with --errors) and the smoothing.
struct OptionalOutputs
{
  OptionalOutputs(const tools::Args& args, const std::string& csv_header) : temporal(args.has("temporal"))
  {
    if (args.has("errors"))
    {
      errors.open(args.get("errors"));
      errors << csv_header << "\n";
    }
    smoothing.weight = float(args.number("temporal", 0.5));
  }
  std::ostream* errorsOrNull() { return errors.is_open() ? &errors : nullptr; }

  std::ofstream errors;
  bool temporal;
  TemporalSmoothingParams smoothing;
};

/// Opens a report: the model and the method.
void beginReport(tools::Json& json, const tools::Args& args, const Recogniser& recogniser)
{
  json.beginObject().key("models").value(args.required("models")).key("method").value(recogniser.method());
}

/// Closes a report and writes it to --json; with --png, draws `matrix` with `title`.
void finishReport(tools::Json& json, const std::ostringstream& text, const tools::Args& args,
                  const ConfusionMatrix& matrix, const std::string& title)
{
  json.endObject();
  kp::tools::writeFile(args.required("json"), text.str() + "\n");
  if (args.has("png"))
    cv::imwrite(args.get("png"), matrix.image(title + cv::format("%.1f %%", 100 * matrix.meanClassAccuracy())));
}

void writeSmoothed(tools::Json& json, const tools::SmoothedTally& smoothed, bool with_non_objects)
{
  json.key("temporal").beginObject().key("weight").value(smoothed.params.weight);
  tools::writeMatrix(json, smoothed.matrix);
  if (with_non_objects)
  {
    json.key("non_objects").beginObject();
    smoothed.non_objects.write(json);
    json.endObject();
  }
  json.endObject();
}

void writeShapeStage(tools::Json& json, const ConfusionMatrix& shapes)
{
  json.key("shape_stage").beginObject();
  tools::writeMatrix(json, shapes);
  json.endObject();
}

// ------------------------------------------------------------------ --dataset

/// The raw and smoothed results of the dataset's objects.
struct DatasetEvaluation
{
  explicit DatasetEvaluation(const Recogniser& recogniser, const TemporalSmoothingParams& smoothing)
    : matrix(recogniser.objectLabels())
    , shapes({ shapeName(kShapes[0]), shapeName(kShapes[1]) })
    , smoothed(recogniser.objectLabels(), smoothing)
  {
  }
  ConfusionMatrix matrix, shapes;
  tools::SmoothedTally smoothed;
  std::vector<double> times;
  std::size_t skipped = 0;
};

/// The frames of each scene and camera in time order, so that smoothing sees a sequence.
std::map<std::pair<int, std::string>, std::vector<const DatasetView*>> sequencesOf(const std::vector<DatasetView>& views)
{
  std::map<std::pair<int, std::string>, std::vector<const DatasetView*>> sequences;
  for (const auto& v : views)
    sequences[{ v.seed, v.camera }].push_back(&v);
  for (auto& [key, frames] : sequences)
    std::sort(frames.begin(), frames.end(), [](auto* a, auto* b) { return a->time < b->time; });
  return sequences;
}

/// Recognises and counts the objects of one view visible enough; an object too small
/// to view is skipped (segmentation would not report it either).
tools::FrameResults evaluateView(const Recogniser& recogniser, const DatasetView& view, float min_visibility,
                                 DatasetEvaluation& evaluation, std::ostream* errors)
{
  const Cloud::Ptr cloud = loadCloud(view);
  tools::FrameResults frame;
  for (const auto& object : view.objects)
  {
    if (object.visibility < min_visibility)
      continue;
    const double start = tools::nowMs();
    try
    {
      const ObjectView object_view(*cloud, object.indices, view.up, Eigen::Vector3f::Zero(), recogniser.viewParams());
      const Recognition r = recogniser.recognise(object_view);
      evaluation.times.push_back(tools::nowMs() - start);
      frame.add({ r, object_view.centroid() }, object.label);
      evaluation.matrix.add(object.label, r.label);
      evaluation.shapes.add(shapeName(recogniser.shapeOf(object.label)), shapeName(likelierShape(r.shape_probabilities)));
      if (errors && r.label != object.label)
        *errors << view.json_path << "," << object.label << "," << r.label << "," << r.label_confidence << ","
                << r.shape_probabilities[0] << "," << r.shape_probabilities[1] << "," << object_view.size() << ","
                << object.visibility << "\n";
    }
    catch (const InputError&)
    {
      ++evaluation.skipped;
    }
  }
  return frame;
}

int evaluateDataset(const tools::Args& args, const Recogniser& recogniser)
{
  const float min_visibility = float(args.number("min-visibility", 0.5));
  OptionalOutputs outputs(args, "view,truth,predicted,label_confidence,p_box,p_cylinder,points,visibility");
  DatasetEvaluation evaluation(recogniser, outputs.smoothing);
  const std::vector<DatasetView> views = readDataset(args.required("dataset"));
  for (const auto& [key, frames] : sequencesOf(views))
    for (const DatasetView* view : frames)
    {
      const tools::FrameResults frame = evaluateView(recogniser, *view, min_visibility, evaluation, outputs.errorsOrNull());
      if (outputs.temporal)
        evaluation.smoothed.add(std::to_string(key.first) + "/" + key.second, frame, recogniser);
    }

  const tools::Timing timing = tools::summarise(evaluation.times);
  tools::printMatrix("method " + recogniser.method() + ", " + std::to_string(timing.count) + " objects (" +
                         std::to_string(evaluation.skipped) + " too small), rows true, columns predicted:",
                     evaluation.matrix);
  std::cout << "time per object: mean " << cv::format("%.2f", timing.mean_ms) << " ms, p95 "
            << cv::format("%.2f", timing.p95_ms) << " ms\n";
  tools::printMatrix("shape stage alone:", evaluation.shapes);
  if (outputs.temporal)
    tools::printMatrix("with temporal smoothing (weight " + cv::format("%.2f", outputs.smoothing.weight) + "):",
                       evaluation.smoothed.matrix);

  std::ostringstream text;
  tools::Json json(text);
  beginReport(json, args, recogniser);
  json.key("dataset").value(args.required("dataset")).key("objects").value(timing.count);
  json.key("min_visibility").value(min_visibility).key("unknown_threshold").value(recogniser.unknownThreshold());
  tools::writeMatrix(json, evaluation.matrix);
  tools::writeTiming(json, "time_per_object_ms", timing);
  writeShapeStage(json, evaluation.shapes);
  if (outputs.temporal)
    writeSmoothed(json, evaluation.smoothed, false);
  finishReport(json, text, args, evaluation.matrix, "kitchen_recognition " + recogniser.method() + ": mean per-class ");
  return 0;
}

// ---------------------------------------------------------------------- --bag

void printBagReport(const tools::BagEvaluation& e, std::size_t bags)
{
  const tools::SegmentTally& tally = e.tally;
  tools::printMatrix("method " + e.recogniser.method() + ", " + std::to_string(e.frames) + " camera frames of " +
                         std::to_string(bags) + " bag(s), " + std::to_string(tally.matrix.total()) +
                         " object segments, rows true, columns predicted:",
                     tally.matrix);
  std::cout << "mean per-class accuracy without cereals (the ten of thesis Table 14.1): "
            << cv::format("%.4f", tally.matrix.meanClassAccuracy("cereals")) << ", lowest class "
            << cv::format("%.4f", tally.matrix.lowestClassAccuracy()) << "\n";
  tally.non_objects.print("non-objects (segments in no object's box): ");
  std::cout << "  of the named ones, " << tally.namedAsTouchedObject()
            << " carry the name of the object they touch (arm holding it)\n";
  if (tally.other_labels)
    std::cout << tally.other_labels << " segments of objects the model does not know, not counted\n";
  tools::printMatrix("shape stage alone:", tally.shapes);
  if (e.temporal)
  {
    tools::printMatrix("with temporal smoothing (weight " + cv::format("%.2f", e.smoothed.params.weight) + "):",
                       e.smoothed.matrix);
    e.smoothed.non_objects.print("non-objects with temporal smoothing: ");
  }
  std::cout << "threshold sweep (label = best class if its probability >= t, else unknown):\n"
            << "     t  mean per-class  non-objects named\n";
  for (const tools::SweepPoint& p : tools::thresholdSweep(tally.scored, e.recogniser.objectLabels()))
    std::cout << cv::format("  %.2f  %14.4f  %17d\n", p.threshold, p.mean_class_accuracy, p.non_objects_named);
  const tools::Timing per_object = tools::summarise(e.times.object_ms), all = tools::summarise(e.times.frame_ms),
                      steady = tools::summarise(e.times.steady_frame_ms);
  std::cout << "time per object (view + recognition): mean " << cv::format("%.2f", per_object.mean_ms) << " ms, p95 "
            << cv::format("%.2f", per_object.p95_ms) << " ms\n"
            << "CPU time per camera frame (512x424, one core): segmentation "
            << cv::format("%.1f", tools::summarise(e.times.segmentation_ms).mean_ms) << " ms + recognition "
            << cv::format("%.1f", tools::summarise(e.times.recognition_ms).mean_ms) << " ms = "
            << cv::format("%.1f", all.mean_ms) << " ms (p95 " << cv::format("%.1f", all.p95_ms)
            << "); after the ICP frames " << cv::format("%.1f", steady.mean_ms) << " ms (p95 "
            << cv::format("%.1f", steady.p95_ms) << ", " << steady.count << " frames); decoding "
            << cv::format("%.1f", tools::summarise(e.times.decode_ms).mean_ms) << " ms\n";
}

void writeFrameTimes(tools::Json& json, const tools::FrameTimes& times)
{
  const tools::Timing all = tools::summarise(times.frame_ms), steady = tools::summarise(times.steady_frame_ms);
  tools::writeTiming(json, "time_per_object_ms", tools::summarise(times.object_ms));
  json.key("time_per_frame_ms").beginObject();
  json.key("segmentation").value(tools::summarise(times.segmentation_ms).mean_ms);
  json.key("recognition").value(tools::summarise(times.recognition_ms).mean_ms);
  json.key("mean").value(all.mean_ms).key("p95").value(all.p95_ms);
  json.key("after_icp_mean").value(steady.mean_ms).key("after_icp_p95").value(steady.p95_ms);
  json.key("decoding").value(tools::summarise(times.decode_ms).mean_ms);
  json.endObject();
}

void writeBagReport(tools::Json& json, const tools::BagEvaluation& e, const std::vector<std::string>& bags,
                    float min_fraction)
{
  const tools::SegmentTally& tally = e.tally;
  json.key("bags").array(bags).key("camera_frames").value(e.frames).key("segments").value(e.segments);
  json.key("objects").value(tally.matrix.total()).key("unknown_threshold").value(e.recogniser.unknownThreshold());
  json.key("min_fraction").value(min_fraction);
  tools::writeMatrix(json, tally.matrix);
  json.key("mean_class_accuracy_without_cereals").value(tally.matrix.meanClassAccuracy("cereals"));
  json.key("lowest_class_accuracy").value(tally.matrix.lowestClassAccuracy());
  json.key("non_objects").beginObject();
  tally.non_objects.write(json);
  json.key("named_as_touched_object").value(tally.namedAsTouchedObject()).endObject();
  json.key("threshold_sweep").beginArray();
  for (const tools::SweepPoint& p : tools::thresholdSweep(tally.scored, e.recogniser.objectLabels()))
    json.beginObject()
        .key("threshold").value(p.threshold)
        .key("mean_class_accuracy").value(p.mean_class_accuracy)
        .key("non_objects_named").value(p.non_objects_named)
        .endObject();
  json.endArray();
  writeFrameTimes(json, e.times);
  writeShapeStage(json, tally.shapes);
  if (e.temporal)
    writeSmoothed(json, e.smoothed, true);
}

int evaluateBags(const tools::Args& args, const Recogniser& recogniser)
{
  const std::vector<std::string> bags = args.list("bag");
  const tools::BagSegmentsOptions bag_options = tools::bagSegmentsOptions(args, SegmentLabellingParams().min_fraction);
  OptionalOutputs outputs(args, tools::kBagErrorsHeader);
  tools::BagEvaluation evaluation(recogniser, outputs.temporal ? &outputs.smoothing : nullptr);
  for (const std::string& bag : bags)
  {
    evaluation.smoothed.restart();
    tools::forEachCameraFrame(bag, bag_options,
                              [&](const tools::CameraFrame& frame) { evaluation.add(frame, outputs.errorsOrNull()); });
  }
  printBagReport(evaluation, bags.size());
  std::ostringstream text;
  tools::Json json(text);
  beginReport(json, args, recogniser);
  writeBagReport(json, evaluation, bags, bag_options.labelling.min_fraction);
  finishReport(json, text, args, evaluation.tally.matrix,
               "kitchen_recognition " + recogniser.method() + " on segments: mean per-class ");
  return 0;
}

// --------------------------------------------------------------------- --mosd

/// Table plane normal of an mOSD scene (labels 1..9), pointing to the camera.
Eigen::Vector3f tableUp(const Cloud& cloud, const std::vector<std::uint32_t>& labels, const std::string& where)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (labels[i] >= 1 && labels[i] <= 9 && std::isfinite(cloud[i].z))
    {
      const Eigen::Vector3d q(cloud[i].x, cloud[i].y, cloud[i].z);
      mean += q;
      scatter += q * q.transpose();
      ++n;
    }
  if (n < 100)
    throw std::runtime_error(where + ": too few table points for an up vector");
  mean /= double(n);
  scatter = scatter / double(n) - mean * mean.transpose();
  Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  if (normal.dot(-mean) < 0)
    normal = -normal;
  return normal.cast<float>();
}

int evaluateMosd(const tools::Args& args, const Recogniser& recogniser)
{
  const std::string dir = args.required("mosd");
  ConfusionMatrix matrix({ shapeName(Shape::kBox), shapeName(Shape::kCylinder) });
  std::vector<double> times;
  for (int scene = 0; scene <= 44; ++scene)
  {
    const std::string path = dir + "/learn" + std::to_string(scene) + ".pcd";
    std::vector<std::uint32_t> labels;
    const Cloud::Ptr cloud = kp::loadPcd(path, &labels);
    if (labels.size() != cloud->size())
      throw InputError(path + ": no 'label' field (the mOSD scenes label every pixel)");
    const Eigen::Vector3f up = tableUp(*cloud, labels, path);
    std::map<std::uint32_t, std::vector<int>> objects;  // object id (label / 10) -> pixels
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] >= 20)
        objects[labels[i] / 10].push_back(int(i));
    const std::string truth = shapeName(scene <= 32 ? Shape::kBox : Shape::kCylinder);
    for (const auto& [id, indices] : objects)
    {
      const double start = tools::nowMs();
      try
      {
        const Recognition r = recogniser.recognise(*cloud, indices, up);
        times.push_back(tools::nowMs() - start);
        matrix.add(truth, shapeName(likelierShape(r.shape_probabilities)));
      }
      catch (const InputError& e)
      {
        std::cerr << path << " object " << id << ": " << e.what() << "\n";
      }
    }
  }
  tools::printMatrix("shape stage of method " + recogniser.method() + " on mOSD learn0-44 (" +
                         std::to_string(times.size()) + " objects):",
                     matrix);
  std::ostringstream text;
  tools::Json json(text);
  beginReport(json, args, recogniser);
  json.key("mosd").value(dir).key("objects").value(times.size());
  tools::writeMatrix(json, matrix);
  tools::writeTiming(json, "time_per_object_ms", tools::summarise(times));
  finishReport(json, text, args, matrix, "shape stage on mOSD: ");
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const tools::Args args(argc, argv, kUsage,
                         { "models", "json", "dataset", "mosd", "png", "min-visibility", "unknown-threshold", "temporal",
                           "errors", "perception-params", "reference-dir", "min-fraction" },
                         {}, { "bag" });
  if (int(args.has("dataset")) + int(args.has("mosd")) + int(args.has("bag")) != 1)
    args.fail("give exactly one of --dataset, --bag and --mosd");
  args.required("json");
  cv::setNumThreads(1);  // times per object are one-core figures
  try
  {
    Recogniser recogniser = Recogniser::load(args.required("models"));
    if (args.has("unknown-threshold"))
      recogniser.setUnknownThreshold(float(args.number("unknown-threshold", 0)));
    if (args.has("bag"))
      return evaluateBags(args, recogniser);
    return args.has("mosd") ? evaluateMosd(args, recogniser) : evaluateDataset(args, recogniser);
  }
  catch (const std::exception& e)
  {
    return tools::reportFailure("evaluate_recognition", e);
  }
}
