// The steps of the bag tools on synthetic messages and results, then
// train_recogniser --bags and evaluate_recognition --bag on the committed
// test_bags/static_3cam.bag: the JSON has the documented keys and the
// accuracies are sane (the shipped model and one trained on the bag itself).
#include "../src/tools/bag_segments.h"
#include "../src/tools/recognition_tally.h"
#include "../src/tools/tool_common.h"

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <sstream>
#include <string>

using namespace kitchen_recognition;

namespace
{
const std::string kBag = std::string(KITCHEN_WORKSPACE_DIR) + "/test_bags/static_3cam.bag";

std::filesystem::path scratch()
{
  const auto dir = std::filesystem::temp_directory_path() / ("kitchen_recognition_bag_tools_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

int run(const std::string& command)
{
  return std::system((command + " > /dev/null").c_str());
}

void expectReport(const std::string& json, double min_mean)
{
  cv::FileStorage fs(json, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  ASSERT_TRUE(fs.isOpened()) << json;
  ASSERT_FALSE(fs["confusion"].empty());
  ASSERT_FALSE(fs["per_class_accuracy"].empty());
  ASSERT_TRUE(fs["mean_class_accuracy"].isReal());
  EXPECT_GE(double(fs["mean_class_accuracy"]), min_mean);
  // the static scene: all eleven objects, rows of classes + unknown columns
  EXPECT_EQ(fs["per_class_accuracy"].size(), 11u);
  EXPECT_EQ(fs["confusion"].size(), 11u);
  EXPECT_EQ(fs["confusion"][0].size(), 12u);
  EXPECT_GT(int(fs["objects"]), 150);  // 6 frames x 3 cameras x ~11 objects, segmented
  EXPECT_GE(int(fs["non_objects"]["segments"]), 0);
  EXPECT_GT(double(fs["time_per_object_ms"]["mean"]), 0.0);
  EXPECT_GT(double(fs["time_per_frame_ms"]["after_icp_mean"]), 0.0);
}
}  // namespace

// ------------------------------------------------------------ reading a bag

TEST(BagSteps, CameraOfATopicIsItsFirstNameBeforeSd)
{
  EXPECT_EQ(tools::cameraOf("/cam1/sd/image_depth/compressed"), "cam1");
  EXPECT_EQ(tools::cameraOf("cam12/sd/camera_info"), "cam12");
  EXPECT_EQ(tools::cameraOf("/kitchen_sim/ground_truth/objects"), "");
  EXPECT_EQ(tools::cameraOf("/"), "");
}

TEST(BagSteps, IntrinsicsComeFromK)
{
  sensor_msgs::CameraInfo info;
  info.K = { 365.0, 0, 256.5, 0, 366.0, 212.5, 0, 0, 1 };
  const Intrinsics k = tools::intrinsicsOf(info);
  EXPECT_EQ(k.fx, 365.0);
  EXPECT_EQ(k.fy, 366.0);
  EXPECT_EQ(k.cx, 256.5);
  EXPECT_EQ(k.cy, 212.5);
}

TEST(BagSteps, GroundTruthBoxesKeepPoseAndSizeAndRefuseAnotherFrame)
{
  kitchen_msgs::ObjectArray objects;
  objects.header.frame_id = "world";
  kitchen_msgs::Object mug;
  mug.label = "mug";
  mug.shape = kitchen_msgs::Object::SHAPE_CYLINDER;
  mug.pose.position.x = 1.0;
  mug.pose.position.z = 0.8;
  mug.pose.orientation.z = std::sqrt(0.5);  // 90 deg about z
  mug.pose.orientation.w = std::sqrt(0.5);
  mug.dimensions.x = 0.08;
  mug.dimensions.y = 0.08;
  mug.dimensions.z = 0.1;
  objects.objects.push_back(mug);
  const std::vector<GroundTruthBox> boxes = tools::groundTruthBoxes(objects, "world", "test.bag");
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].label, "mug");
  EXPECT_EQ(boxes[0].shape, Shape::kCylinder);
  EXPECT_TRUE((boxes[0].world_from_box * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f(1, 1, 0.8f), 1e-5f));
  EXPECT_TRUE(boxes[0].dimensions.isApprox(Eigen::Vector3f(0.08f, 0.08f, 0.1f)));
  objects.header.frame_id = "cam1_link";
  EXPECT_THROW(tools::groundTruthBoxes(objects, "world", "test.bag"), std::runtime_error);
}

geometry_msgs::TransformStamped staticTransformMsg(const std::string& parent, const std::string& child, double x,
                                                   double yaw)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.rotation.z = std::sin(yaw / 2);
  t.transform.rotation.w = std::cos(yaw / 2);
  return t;
}

TEST(BagSteps, StaticTransformsChainThroughTheTree)
{
  tf2_msgs::TFMessage first, second;
  first.transforms.push_back(staticTransformMsg("world", "cam1_link", 2.0, M_PI / 2));
  second.transforms.push_back(staticTransformMsg("cam1_link", "cam1_optical", 0.5, 0.0));
  const auto transforms = tools::staticTransforms({ first, second });
  const Eigen::Isometry3d world_from_optical = tools::staticTransform(*transforms, "world", "cam1_optical");
  // the optical origin is 0.5 m along cam1_link's x, which is world's y
  EXPECT_TRUE(world_from_optical.translation().isApprox(Eigen::Vector3d(2.0, 0.5, 0.0), 1e-9));
  EXPECT_TRUE((world_from_optical.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_THROW(tools::staticTransform(*transforms, "world", "cam2_optical"), std::runtime_error);
}

TEST(BagSteps, OptionsTakeTheToolsDefaultMinFraction)
{
  const char* argv[] = { "tool", "--reference-dir", "none" };
  const tools::Args args(3, const_cast<char**>(argv), "", { "reference-dir", "min-fraction", "perception-params" });
  const tools::BagSegmentsOptions options = tools::bagSegmentsOptions(args, 0.8f);
  EXPECT_EQ(options.reference_dir, "none");
  EXPECT_EQ(options.perception_params, "");
  EXPECT_FLOAT_EQ(options.labelling.min_fraction, 0.8f);
}

// --------------------------------------------------------- counting results

Recogniser shippedImproved()
{
  return Recogniser::load(std::string(KITCHEN_MODELS_DIR) + "/improved");
}

Recognition named(const Recogniser& r, const std::string& label, float confidence)
{
  Recognition result;
  result.label = label;
  result.probabilities.assign(r.labels().size(), (1.f - confidence) / float(r.labels().size() - 1));
  const auto it = std::find(r.labels().begin(), r.labels().end(), label);
  if (it != r.labels().end())
    result.probabilities[std::size_t(it - r.labels().begin())] = confidence;
  result.shape_probabilities = { 0.9f, 0.1f };
  return result;
}

SegmentTruth truthOf(const std::string& label, const std::string& overlap = "")
{
  SegmentTruth t;
  t.label = label;
  t.overlap = overlap.empty() ? label : overlap;
  return t;
}

TEST(RecognitionTally, ObjectsNonObjectsAndUnknownObjectsAreCountedApart)
{
  const Recogniser r = shippedImproved();
  tools::SegmentTally tally(r.objectLabels());
  EXPECT_TRUE(tally.add(truthOf("mug"), named(r, "mug", 0.9f), r));
  EXPECT_TRUE(tally.add(truthOf("cereals"), named(r, "mug", 0.6f), r));
  EXPECT_TRUE(tally.add(truthOf(kBackgroundLabel, "sugar"), named(r, "sugar", 0.7f), r));
  EXPECT_TRUE(tally.add(truthOf(kBackgroundLabel), named(r, kUnknownLabel, 0.2f), r));
  EXPECT_FALSE(tally.add(truthOf("teapot"), named(r, "mug", 0.9f), r));
  EXPECT_EQ(tally.other_labels, 1u);
  EXPECT_EQ(tally.matrix.total(), 2);
  EXPECT_DOUBLE_EQ(tally.matrix.meanClassAccuracy(), 0.5);
  EXPECT_EQ(tally.non_objects.segments, 2);
  EXPECT_EQ(tally.non_objects.falseLabels(), 1);
  EXPECT_EQ(tally.namedAsTouchedObject(), 1);
  EXPECT_EQ(tally.scored.size(), 4u);
  EXPECT_EQ(tally.shapes.total(), 2);
}

TEST(RecognitionTally, TheSweepTradesObjectsKeptAgainstNonObjectsNamed)
{
  const std::vector<tools::Scored> scored = { { "mug", "mug", 0.9f },
                                              { "sugar", "sugar", 0.4f },
                                              { kBackgroundLabel, "cereals", 0.5f },
                                              { kBackgroundLabel, kBackgroundLabel, 0.99f } };
  const std::vector<tools::SweepPoint> sweep = tools::thresholdSweep(scored, { "mug", "sugar", "cereals" });
  ASSERT_EQ(sweep.size(), 20u);
  EXPECT_FLOAT_EQ(sweep[0].threshold, 0.f);
  EXPECT_DOUBLE_EQ(sweep[0].mean_class_accuracy, 1.0);
  EXPECT_EQ(sweep[0].non_objects_named, 1);  // the reject class never names one
  EXPECT_DOUBLE_EQ(sweep[9].mean_class_accuracy, 0.5);  // t = 0.45: sugar is unknown
  EXPECT_EQ(sweep[11].non_objects_named, 0);              // t = 0.55
  EXPECT_DOUBLE_EQ(sweep[19].mean_class_accuracy, 0.0);  // t = 0.95
}

TEST(RecognitionTally, ASegmentTooSmallToViewIsUnknownAndNotTracked)
{
  const Recogniser r = shippedImproved();
  tools::CameraFrame frame;
  auto cloud = pcl::make_shared<Cloud>(8, 8);
  for (auto& p : cloud->points)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  frame.cloud = cloud;
  const tools::SegmentResult s = tools::recogniseSegment(r, frame, { { 1, 2, 3 }, truthOf("mug") });
  EXPECT_EQ(s.recognition.label, kUnknownLabel);
  EXPECT_EQ(s.recognition.probabilities.size(), r.labels().size());
  tools::FrameResults results;
  results.add(s, "mug");
  EXPECT_TRUE(results.results.empty());
  results.add({ named(r, "mug", 0.9f), Eigen::Vector3f(0, 0, 1) }, "mug");
  EXPECT_EQ(results.results.size(), 1u);
}

TEST(RecognitionTally, SmoothingKeepsOneTrackerPerSequenceUntilRestarted)
{
  const Recogniser r = shippedImproved();
  tools::SmoothedTally smoothed(r.objectLabels(), TemporalSmoothingParams());
  tools::FrameResults frame;
  frame.add({ named(r, "mug", 0.9f), Eigen::Vector3f(0, 0, 1) }, "mug");
  frame.add({ named(r, "sugar", 0.9f), Eigen::Vector3f(0.5f, 0, 1) }, kBackgroundLabel);
  smoothed.add("cam1", frame, r);
  smoothed.add("cam2", frame, r);
  EXPECT_EQ(smoothed.smoothers.size(), 2u);
  EXPECT_EQ(smoothed.matrix.total(), 2);
  EXPECT_EQ(smoothed.non_objects.falseLabels(), 2);
  smoothed.restart();
  EXPECT_TRUE(smoothed.smoothers.empty());
}

TEST(RecognitionTally, FrameTimesLeaveTheIcpFramesOutOfTheSteadyState)
{
  tools::FrameTimes times;
  tools::CameraFrame frame;
  frame.segmentation_cpu_ms = 10;
  frame.decode_cpu_ms = 3;
  frame.icp_frame = true;
  times.add(frame, 2);
  frame.icp_frame = false;
  times.add(frame, 1);
  EXPECT_EQ(times.frame_ms, (std::vector<double>{ 12, 11 }));
  EXPECT_EQ(times.steady_frame_ms, (std::vector<double>{ 11 }));
  EXPECT_EQ(times.decode_ms.size(), 2u);
}

TEST(ToolCommon, TimingIsTheMeanAndTheInterpolated95thPercentile)
{
  std::vector<double> ms;
  for (int i = 1; i <= 100; ++i)
    ms.push_back(i);
  const tools::Timing t = tools::summarise(ms);
  EXPECT_EQ(t.count, 100u);
  EXPECT_DOUBLE_EQ(t.mean_ms, 50.5);
  EXPECT_NEAR(t.p95_ms, 95.05, 1e-9);  // numpy.percentile(range(1, 101), 95)
  EXPECT_EQ(tools::summarise({}).count, 0u);
}

TEST(ToolCommon, TheMatrixIsWrittenAsJsonWithRealAccuracies)
{
  ConfusionMatrix m({ "a", "b" });
  m.add("a", "a");
  std::ostringstream text;
  tools::Json json(text);
  json.beginObject();
  tools::writeMatrix(json, m);
  json.endObject();
  EXPECT_EQ(text.str(), "{\"classes\": [\"a\", \"b\"], \"columns\": [\"a\", \"b\", \"unknown\"], "
                        "\"confusion\": [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]], \"counts\": [[1, 0, 0], [0, 0, 0]], "
                        "\"per_class_accuracy\": {\"a\": 1.0}, \"mean_class_accuracy\": 1.0}");
}

// ------------------------------------------------- the option parser, strict

struct Argv
{
  explicit Argv(std::vector<std::string> words) : strings(std::move(words))
  {
    for (auto& w : strings)
      pointers.push_back(w.data());
  }
  int argc() const { return int(pointers.size()); }
  char** argv() { return pointers.data(); }
  std::vector<std::string> strings;
  std::vector<char*> pointers;
};

TEST(ToolArgs, AListOptionTakesEveryValueUpToTheNextOption)
{
  Argv a({ "tool", "--bag", "a.bag", "b.bag", "--json", "out.json", "--temporal", "0.25" });
  const tools::Args args(a.argc(), a.argv(), "usage", { "json", "temporal" }, {}, { "bag" });
  EXPECT_EQ(args.list("bag"), (std::vector<std::string>{ "a.bag", "b.bag" }));
  EXPECT_TRUE(args.has("bag"));
  EXPECT_EQ(args.required("json"), "out.json");
  EXPECT_DOUBLE_EQ(args.number("temporal", 0.5), 0.25);
  EXPECT_DOUBLE_EQ(args.number("min-visibility", 0.5), 0.5);
  EXPECT_TRUE(args.list("bags").empty());
}

TEST(ToolArgsDeathTest, UsageErrorsExitWithStatusTwo)
{
  auto parse = [](std::vector<std::string> words) {
    Argv a(std::move(words));
    const tools::Args args(a.argc(), a.argv(), "--json OUT", { "json", "views" }, {}, { "bag" });
    args.required("json");
    args.number("views", 1);
  };
  EXPECT_EXIT(parse({ "tool", "--jsn", "x" }), ::testing::ExitedWithCode(2), "unknown option --jsn");
  EXPECT_EXIT(parse({ "tool", "--json" }), ::testing::ExitedWithCode(2), "option --json needs a value");
  EXPECT_EXIT(parse({ "tool", "--bag", "--json", "x" }), ::testing::ExitedWithCode(2), "option --bag needs a value");
  EXPECT_EXIT(parse({ "tool", "stray" }), ::testing::ExitedWithCode(2), "unexpected argument 'stray'");
  EXPECT_EXIT(parse({ "tool" }), ::testing::ExitedWithCode(2), "option --json is required");
  EXPECT_EXIT(parse({ "tool", "--json", "x", "--views", "many" }), ::testing::ExitedWithCode(2),
              "option --views expects a number, got 'many'");
}

// ------------------------------------------------------ the tools on a bag

TEST(evaluate_recognition, ShippedModelOnBagSegments)
{
  ASSERT_TRUE(std::filesystem::exists(kBag)) << kBag;
  const auto dir = scratch();
  const std::string json = (dir / "improved.json").string(), png = (dir / "improved.png").string();
  ASSERT_EQ(run(std::string(EVALUATE_RECOGNITION) + " --bag " + kBag + " --models " + KITCHEN_MODELS_DIR +
                "/improved --json " + json + " --png " + png),
            0);
  expectReport(json, 0.95);
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(train_recogniser, TrainsFromBagSegments)
{
  const auto dir = scratch();
  const std::string models = (dir / "thesis").string(), json = (dir / "thesis.json").string();
  ASSERT_EQ(run(std::string(TRAIN_RECOGNISER) + " --bags " + kBag + " --method thesis --views 10 --out " + models), 0);
  EXPECT_TRUE(std::filesystem::exists(models + "/recogniser.yaml"));
  ASSERT_EQ(run(std::string(EVALUATE_RECOGNITION) + " --bag " + kBag + " --models " + models + " --json " + json), 0);
  expectReport(json, 0.8);  // evaluated on its own training bag: it must at least learn it
  std::filesystem::remove_all(dir);
}

TEST(evaluate_recognition, RejectsAMissingBag)
{
  EXPECT_NE(run(std::string(EVALUATE_RECOGNITION) + " --bag /nonexistent.bag --models " + KITCHEN_MODELS_DIR +
                "/improved --json /tmp/kitchen_recognition_never.json 2>/dev/null"),
            0);
}
