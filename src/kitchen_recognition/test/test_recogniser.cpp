// Recogniser, TemporalSmoother and ConfusionMatrix on synthetic objects.
#include "synthetic_scene.h"

#include "kitchen_recognition/evaluation.h"
#include "kitchen_recognition/recogniser.h"
#include "kitchen_recognition/temporal_smoothing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <numeric>

#include <unistd.h>

using namespace kitchen_recognition;
using kitchen_recognition::test::render;
using kitchen_recognition::test::SyntheticObject;

namespace
{
struct Kind
{
  std::string label;
  Shape shape;
  Eigen::Vector3f size;
  cv::Vec3b bgr;
};

const std::vector<Kind>& kinds()
{
  static const std::vector<Kind> k = {
    { "redbox", Shape::kBox, { 0.08f, 0.08f, 0.18f }, { 30, 30, 200 } },
    { "bluebox", Shape::kBox, { 0.10f, 0.06f, 0.14f }, { 200, 60, 30 } },
    { "redcan", Shape::kCylinder, { 0.09f, 0.09f, 0.15f }, { 30, 30, 200 } },
    { "greencan", Shape::kCylinder, { 0.09f, 0.09f, 0.15f }, { 40, 180, 40 } },
    { "blackmug", Shape::kCylinder, { 0.08f, 0.08f, 0.10f }, { 22, 20, 20 } },
  };
  return k;
}

SyntheticObject object(const Kind& kind, float yaw, unsigned seed)
{
  SyntheticObject o;
  o.shape = kind.shape;
  o.size = kind.size;
  o.bgr = kind.bgr;
  o.yaw = yaw;
  o.noise = 0.0015f;
  o.seed = seed;
  return o;
}

/// Both methods trained once on 12 yaws per kind; tests use other yaws.
class TrainedRecognisers : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    std::vector<LabelledView> training;
    for (const auto& kind : kinds())
      for (int i = 0; i < 12; ++i)
      {
        const auto scene = render(object(kind, 0.37f * i, unsigned(i)));
        training.push_back({ test::view(scene), kind.label, kind.shape });
      }
    for (const auto& method : Recogniser::methods())
    {
      recognisers_[method] = std::make_unique<Recogniser>(Recogniser::forMethod(method));
      recognisers_[method]->train(training);
    }
  }
  static void TearDownTestSuite() { recognisers_.clear(); }

  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() / ("kr_recogniser_" + std::to_string(::getpid()));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static Recogniser& recogniser(const std::string& method) { return *recognisers_.at(method); }

  static Recognition recognise(const Recogniser& r, const Kind& kind, float yaw)
  {
    const auto scene = render(object(kind, yaw, 99));
    return r.recognise(scene.cloud, scene.indices, scene.up, scene.viewpoint);
  }

  std::filesystem::path dir_;
  static std::map<std::string, std::unique_ptr<Recogniser>> recognisers_;
};
std::map<std::string, std::unique_ptr<Recogniser>> TrainedRecognisers::recognisers_;
}  // namespace

TEST_F(TrainedRecognisers, ImprovedNamesEveryHeldOutObject)
{
  for (const auto& kind : kinds())
  {
    const Recognition r = recognise(recogniser("improved"), kind, 0.2f);
    EXPECT_EQ(r.label, kind.label);
    EXPECT_EQ(r.shape, kind.shape) << kind.label;
    EXPECT_GT(r.label_confidence, 0.5f) << kind.label;
  }
}

TEST_F(TrainedRecognisers, ThesisNamesTheChromaticObjects)
{
  for (const auto& kind : kinds())
  {
    if (kind.label != "blackmug")
      EXPECT_EQ(recognise(recogniser("thesis"), kind, 0.2f).label, kind.label);
  }
}

TEST_F(TrainedRecognisers, ProbabilitiesCoverEveryLabelAndSumToOne)
{
  const Recognition r = recognise(recogniser("improved"), kinds()[2], 1.3f);
  ASSERT_EQ(r.probabilities.size(), kinds().size());
  EXPECT_NEAR(std::accumulate(r.probabilities.begin(), r.probabilities.end(), 0.f), 1.f, 1e-4f);
  EXPECT_NEAR(r.shape_probabilities[0] + r.shape_probabilities[1], 1.f, 1e-4f);
}

TEST_F(TrainedRecognisers, BelowTheUnknownThresholdTheLabelIsUnknown)
{
  Recogniser& r = recogniser("improved");
  const float saved = r.unknownThreshold();
  r.setUnknownThreshold(1.01f);
  const Recognition result = recognise(r, kinds()[0], 0.2f);
  r.setUnknownThreshold(saved);
  EXPECT_EQ(result.label, kUnknownLabel);
  EXPECT_NE(result.shape, Shape::kUnknown);  // stage one still reports its shape
}

TEST_F(TrainedRecognisers, AtThresholdZeroThereIsNoUnknown)
{
  Recogniser& r = recogniser("thesis");
  const float saved = r.unknownThreshold();
  r.setUnknownThreshold(0.f);
  const Recognition result = recognise(r, kinds()[4], 0.9f);
  r.setUnknownThreshold(saved);
  EXPECT_NE(result.label, kUnknownLabel);
}

TEST_F(TrainedRecognisers, SaveLoadRoundTripGivesTheSameResult)
{
  recogniser("improved").save(dir_.string());
  const Recogniser loaded = Recogniser::load(dir_.string());
  EXPECT_EQ(loaded.method(), "improved");
  EXPECT_EQ(loaded.labels(), recogniser("improved").labels());
  const Recognition a = recognise(recogniser("improved"), kinds()[3], 0.6f), b = recognise(loaded, kinds()[3], 0.6f);
  EXPECT_EQ(a.label, b.label);
  EXPECT_NEAR(a.label_confidence, b.label_confidence, 1e-5f);
}

TEST_F(TrainedRecognisers, MissingModelDirectoryIsAModelError)
{
  EXPECT_THROW(Recogniser::load((dir_ / "nothing").string()), ModelError);
}

TEST_F(TrainedRecognisers, ColourModelOfAnotherMethodIsAModelError)
{
  recogniser("improved").save((dir_ / "improved").string());
  recogniser("thesis").save((dir_ / "thesis").string());
  std::filesystem::copy_file(dir_ / "thesis" / "colour_cylinder.yaml", dir_ / "improved" / "colour_all.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_THROW(Recogniser::load((dir_ / "improved").string()), ModelError);
}

TEST_F(TrainedRecognisers, MissingColourModelIsAModelError)
{
  recogniser("thesis").save(dir_.string());
  std::filesystem::remove(dir_ / "colour_box.yaml");
  EXPECT_THROW(Recogniser::load(dir_.string()), ModelError);
}

TEST_F(TrainedRecognisers, BadInputIsAnInputErrorNotACrash)
{
  const auto scene = render(object(kinds()[0], 0.2f, 1));
  EXPECT_THROW(recogniser("improved").recognise(scene.cloud, {}, scene.up), InputError);
  EXPECT_THROW(recogniser("improved").recognise(scene.cloud, { int(scene.cloud.size()) + 5 }, scene.up), InputError);
}

TEST(Recogniser, UntrainedRecogniserIsAModelError)
{
  const auto scene = render(SyntheticObject());
  EXPECT_THROW(Recogniser::forMethod("thesis").recognise(test::view(scene)), ModelError);
}

TEST(Recogniser, UnknownMethodIsRejected)
{
  EXPECT_THROW(Recogniser::forMethod("deep"), std::invalid_argument);
}

TEST_F(TrainedRecognisers, SmoothingOutvotesOneContradictingFrame)
{
  const Recogniser& r = recogniser("improved");
  TemporalSmoother smoother;
  const Eigen::Vector3f here(0.1f, 0.2f, 0.9f);
  Recognition good = r.decide({ 0.9f, 0.1f, 0.f, 0.f, 0.f }, { 0.9f, 0.1f });
  Recognition flipped = r.decide({ 0.2f, 0.8f, 0.f, 0.f, 0.f }, { 0.9f, 0.1f });
  for (int i = 0; i < 3; ++i)
    smoother.update({ here }, { good }, r);
  const auto out = smoother.update({ here + Eigen::Vector3f(0.01f, 0, 0) }, { flipped }, r);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, r.labels()[0]);
  EXPECT_EQ(smoother.trackCount(), 1u);
}

TEST_F(TrainedRecognisers, SmoothingStartsANewTrackForADistantObject)
{
  const Recogniser& r = recogniser("improved");
  TemporalSmoother smoother;
  const Recognition first = r.decide({ 0.9f, 0.1f, 0.f, 0.f, 0.f }, { 0.9f, 0.1f });
  const Recognition second = r.decide({ 0.f, 0.f, 0.1f, 0.f, 0.9f }, { 0.1f, 0.9f });
  smoother.update({ Eigen::Vector3f(0, 0, 1) }, { first }, r);
  const auto out = smoother.update({ Eigen::Vector3f(0.3f, 0, 1) }, { second }, r);
  EXPECT_EQ(out[0].label, r.labels()[4]);
  EXPECT_EQ(smoother.trackCount(), 2u);
}

TEST(ConfusionMatrix, PerClassAndMeanAccuracyCountUnknownAsWrong)
{
  ConfusionMatrix m({ "a", "b" });
  m.add("a", "a");
  m.add("a", "b");
  m.add("b", "b");
  m.add("b", kUnknownLabel);
  m.add("b", "b");
  m.add("b", "b");
  EXPECT_DOUBLE_EQ(m.perClassAccuracy()[0], 0.5);
  EXPECT_DOUBLE_EQ(m.perClassAccuracy()[1], 0.75);
  EXPECT_DOUBLE_EQ(m.meanClassAccuracy(), 0.625);
  EXPECT_EQ(m.count(1, 2), 1);
  EXPECT_THROW(m.add("c", "a"), std::invalid_argument);
}

TEST(ConfusionMatrix, MeanWithoutAClassAndLowestClassSkipClassesWithoutSamples)
{
  ConfusionMatrix m({ "a", "b", "cereals", "absent" });
  m.add("a", "a");
  m.add("b", "b");
  m.add("b", "a");
  m.add("cereals", kUnknownLabel);
  EXPECT_DOUBLE_EQ(m.meanClassAccuracy("cereals"), 0.75);
  EXPECT_DOUBLE_EQ(m.meanClassAccuracy(), 0.5);
  EXPECT_DOUBLE_EQ(m.lowestClassAccuracy(), 0.0);
  EXPECT_EQ(m.total(), 4);
  EXPECT_DOUBLE_EQ(ConfusionMatrix({ "a" }).lowestClassAccuracy(), 1.0);
}

TEST(EnumNames, EveryNameReadsBackAndUnknownNamesAreRefused)
{
  for (Shape shape : { Shape::kUnknown, Shape::kBox, Shape::kCylinder })
    EXPECT_EQ(shapeFromName(shapeName(shape)), shape);
  EXPECT_EQ(shapeFromName("cube"), Shape::kBox);
  EXPECT_EQ(shapeFromName("sphere"), Shape::kUnknown);
  for (auto metric : { HistogramMetric::kCorrelation, HistogramMetric::kChiSquare, HistogramMetric::kIntersection,
                       HistogramMetric::kBhattacharyya })
    EXPECT_EQ(metricFromName(metricName(metric)), metric);
  try
  {
    metricFromName("euclid");
    ADD_FAILURE() << "an unknown metric was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("(known: correlation, chi_square, intersection, bhattacharyya)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ConfusionMatrix, ImageHasOneCellPerEntry)
{
  ConfusionMatrix m({ "a", "b", "c" });
  m.add("a", "a");
  const cv::Mat image = m.image("test");
  EXPECT_EQ(image.type(), CV_8UC3);
  EXPECT_GT(image.cols, 4 * 56);
  EXPECT_GT(image.rows, 3 * 56);
}

namespace
{
/// The five kinds plus a large skin-coloured "arm" trained as kBackgroundLabel.
std::vector<LabelledView> trainingWithReject()
{
  std::vector<LabelledView> training;
  for (const auto& kind : kinds())
    for (int i = 0; i < 12; ++i)
      training.push_back({ test::view(render(object(kind, 0.37f * i, unsigned(i)))), kind.label, kind.shape });
  const Kind arm{ kBackgroundLabel, Shape::kBox, { 0.25f, 0.09f, 0.07f }, { 120, 160, 220 } };
  for (int i = 0; i < 12; ++i)
    training.push_back({ test::view(render(object(arm, 0.37f * i, unsigned(i)))), kBackgroundLabel, Shape::kUnknown });
  return training;
}
}  // namespace

TEST(RecogniserReject, ARejectedSegmentIsUnknownAndObjectsKeepTheirNames)
{
  Recogniser r = Recogniser::forMethod("improved");
  r.train(trainingWithReject());
  EXPECT_TRUE(r.hasRejectClass());
  EXPECT_EQ(r.objectLabels().size(), kinds().size());
  const Kind arm{ kBackgroundLabel, Shape::kBox, { 0.25f, 0.09f, 0.07f }, { 120, 160, 220 } };
  const auto scene = render(object(arm, 0.2f, 99));
  const Recognition rejected = r.recognise(scene.cloud, scene.indices, scene.up, scene.viewpoint);
  EXPECT_EQ(rejected.label, kUnknownLabel);
  for (const auto& kind : kinds())
  {
    const auto s = render(object(kind, 0.2f, 99));
    EXPECT_EQ(r.recognise(s.cloud, s.indices, s.up, s.viewpoint).label, kind.label);
  }
  // and it survives saving and loading
  const auto dir = std::filesystem::temp_directory_path() / ("kr_reject_" + std::to_string(::getpid()));
  r.save(dir.string());
  const Recogniser loaded = Recogniser::load(dir.string());
  EXPECT_TRUE(loaded.hasRejectClass());
  EXPECT_EQ(loaded.recognise(scene.cloud, scene.indices, scene.up, scene.viewpoint).label, kUnknownLabel);
  std::filesystem::remove_all(dir);
}

TEST(RecogniserReject, HardGatingHasNoRejectClass)
{
  Recogniser r = Recogniser::forMethod("thesis");
  EXPECT_THROW(r.train(trainingWithReject()), std::invalid_argument);
}
