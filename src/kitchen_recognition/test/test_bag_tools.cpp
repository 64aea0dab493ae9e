// train_recogniser --bags and evaluate_recognition --bag on the committed
// test_bags/static_3cam.bag: the JSON has the documented keys and the
// accuracies are sane (the shipped model and one trained on the bag itself).
#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <string>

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
