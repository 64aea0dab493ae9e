// scoreSegmentation on hand-made labels and predictions: what counts as found,
// as a false positive, and the centre error.
#include "kitchen_perception/segmentation_score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace kitchen_perception;

namespace
{
/// Ten points of object 2 (label 20), ten of object 3 (label 31: a part), five of the table, five unlabelled.
std::vector<uint32_t> twoObjects()
{
  std::vector<uint32_t> labels(30, 0);
  std::fill(labels.begin(), labels.begin() + 10, 20);
  std::fill(labels.begin() + 10, labels.begin() + 20, 31);
  std::fill(labels.begin() + 20, labels.begin() + 25, 1);
  return labels;
}

void expectCounts(const SegmentationCounts& c, int predicted, int matched_pred, int matched_gt)
{
  EXPECT_EQ(c.ground_truth, 2);
  EXPECT_EQ(c.predicted, predicted);
  EXPECT_EQ(c.matched_pred, matched_pred);
  EXPECT_EQ(c.matched_gt, matched_gt);
}

Object objectOf(int first, int last, const Eigen::Vector3f& centre = Eigen::Vector3f::Zero())
{
  Object o;
  o.indices.resize(last - first);
  std::iota(o.indices.begin(), o.indices.end(), first);
  o.box.center = centre;
  return o;
}
}  // namespace

TEST(scoreSegmentation, Exact_Objects_Are_All_Found)
{
  const SegmentationCounts c = scoreSegmentation(twoObjects(), { objectOf(0, 10), objectOf(10, 20) }, 0.5);
  expectCounts(c, 2, 2, 2);
  EXPECT_DOUBLE_EQ(c.precision(), 1.0);
  EXPECT_DOUBLE_EQ(c.recall(), 1.0);
  EXPECT_DOUBLE_EQ(c.best_iou_sum, 2.0);
  EXPECT_EQ(c.centred, 0);
  EXPECT_TRUE(std::isnan(c.meanCentreError()));
}

TEST(scoreSegmentation, Merged_Neighbours_Find_Neither)
{
  // One segment over both objects: IoU 10/20 = 0.5 with each, just enough at 0.5, not at 0.6.
  expectCounts(scoreSegmentation(twoObjects(), { objectOf(0, 20) }, 0.5), 1, 1, 2);
  const SegmentationCounts stricter = scoreSegmentation(twoObjects(), { objectOf(0, 20) }, 0.6);
  expectCounts(stricter, 1, 0, 0);
  EXPECT_DOUBLE_EQ(stricter.recall(), 0.0);
  EXPECT_DOUBLE_EQ(stricter.precision(), 0.0);
}

TEST(scoreSegmentation, Split_Object_And_Table_Segment_Are_False_Positives)
{
  // Object 2 in halves (IoU 0.5 and 0.5 at threshold 0.6: missed), object 3 whole, a table segment.
  const SegmentationCounts c =
      scoreSegmentation(twoObjects(), { objectOf(0, 5), objectOf(5, 10), objectOf(10, 20), objectOf(20, 25) }, 0.6);
  expectCounts(c, 4, 1, 1);
  EXPECT_DOUBLE_EQ(c.precision(), 0.25);
  EXPECT_DOUBLE_EQ(c.recall(), 0.5);
  EXPECT_DOUBLE_EQ(c.best_iou_sum, 1.5);
}

TEST(scoreSegmentation, Centre_Error_Is_That_Of_The_Best_Match_Of_Each_Found_Object)
{
  const std::map<int, Eigen::Vector3f> centres = { { 2, Eigen::Vector3f(0.f, 0.f, 1.f) },
                                                   { 3, Eigen::Vector3f(0.1f, 0.f, 1.f) } };
  // Object 2 found 3 cm off; a worse-overlapping fragment of it far away does not count; object 3 found 1 cm off.
  const SegmentationCounts c = scoreSegmentation(
      twoObjects(),
      { objectOf(0, 9, Eigen::Vector3f(0.03f, 0.f, 1.f)), objectOf(9, 10, Eigen::Vector3f(5.f, 0.f, 0.f)),
        objectOf(10, 20, Eigen::Vector3f(0.1f, 0.f, 1.01f)) },
      0.5, centres);
  EXPECT_EQ(c.centred, 2);
  EXPECT_NEAR(c.meanCentreError(), 0.02, 1e-6);
  SegmentationCounts total = c;
  total.add(scoreSegmentation(twoObjects(), { objectOf(0, 10, Eigen::Vector3f(0.f, 0.f, 1.05f)) }, 0.5, centres));
  EXPECT_EQ(total.centred, 3);
  EXPECT_NEAR(total.meanCentreError(), 0.03, 1e-6);
  EXPECT_EQ(total.ground_truth, 4);
}

TEST(scoreSegmentation, Matches_Give_Each_Labelled_Object_Its_Best_IoU_And_Centre_Offset)
{
  const std::map<int, Eigen::Vector3f> centres = { { 2, Eigen::Vector3f(0.f, 0.f, 1.f) } };
  std::vector<ObjectMatch> matches;
  scoreSegmentation(twoObjects(), { objectOf(0, 10, Eigen::Vector3f(0.01f, 0.f, 1.f)), objectOf(10, 14) }, 0.5, centres,
                    &matches);
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_EQ(matches[0].id, 2);
  EXPECT_DOUBLE_EQ(matches[0].best_iou, 1.0);
  EXPECT_TRUE(matches[0].centred);
  EXPECT_NEAR(matches[0].centre_offset.x(), 0.01f, 1e-6f);
  EXPECT_EQ(matches[1].id, 3);
  EXPECT_DOUBLE_EQ(matches[1].best_iou, 0.4);  // below the threshold: no centre
  EXPECT_FALSE(matches[1].centred);
}
