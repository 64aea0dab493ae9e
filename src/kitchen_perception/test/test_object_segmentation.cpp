#include "kitchen_perception/object_segmentation.h"
#include "kitchen_perception/pipeline.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace kitchen_perception;

namespace
{
/// Renders a scene, runs every stage in the world frame and keeps the labels.
class ObjectSegmentationTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    top_ = scene_.tableTop();
    params_.preprocessor.min_z = top_ - 0.1;  // the table and what stands on it
    camera_ = test::tableCamera(scene_);
  }

  std::vector<Object> segment()
  {
    const SyntheticCamera& camera = camera_;
    const Cloud::Ptr cloud = scene_.render(camera, test::kNoise, 7, &labels_);
    Pipeline pipeline(params_);
    pipeline.registrar().setInitialTransform(camera.world_from_camera);
    result_ = pipeline.run(cloud);
    return result_.objects;
  }

  /// The object holding most pixels of ground-truth object `k`.
  const Object* objectFor(int k) const
  {
    const Object* best = nullptr;
    long best_count = 0;
    for (const Object& o : result_.objects)
    {
      const long count = std::count_if(o.indices.begin(), o.indices.end(),
                                       [&](int i) { return labels_[i] == SyntheticScene::kObjectLabel + k; });
      if (count > best_count)
      {
        best_count = count;
        best = &o;
      }
    }
    return best;
  }

  SyntheticScene scene_;
  SyntheticCamera camera_;
  float top_ = 0.f;
  PipelineParams params_;
  PipelineResult result_;
  std::vector<int> labels_;
};

TEST_F(ObjectSegmentationTest, FindsSeparateObjectsWithTheirBoxes)
{
  scene_.boxes = { { { -0.2f, 0.1f, top_ + 0.1f }, { 0.16f, 0.06f, 0.2f }, 0.4f } };
  scene_.cylinders = { { { 0.15f, -0.1f, top_ }, 0.04f, 0.12f }, { { 0.2f, 0.2f, top_ }, 0.05f, 0.08f } };
  ASSERT_EQ(segment().size(), 3u);
  const Object* box = objectFor(0);
  ASSERT_NE(box, nullptr);
  EXPECT_NEAR(box->box.dimensions.x(), 0.16, 0.015);
  EXPECT_NEAR(box->box.dimensions.y(), 0.06, 0.015);
  EXPECT_NEAR(box->box.dimensions.z(), 0.2, 0.01);
  EXPECT_LT((box->box.center - scene_.boxes[0].center).norm(), 0.01);
  EXPECT_GT(std::abs(box->box.axes.col(2).z()), 0.99);  // z along the surface normal
  const Object* can = objectFor(1);
  ASSERT_NE(can, nullptr);
  EXPECT_NEAR(can->box.dimensions.z(), 0.12, 0.01);
  EXPECT_LT((can->box.center.head<2>() - scene_.cylinders[0].base.head<2>()).norm(), 0.01);
}

// Side by side, the second 4 cm nearer the camera: they meet at a concave
// corner. (Flush, coplanar faces would leave only colour to tell them apart.)
TEST_F(ObjectSegmentationTest, SeparatesTwoTouchingBoxes)
{
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.08f }, { 0.1f, 0.1f, 0.16f }, 0.f, 200, 40, 40 },
                   { { -0.04f, 0.1f, top_ + 0.06f }, { 0.1f, 0.1f, 0.12f }, 0.f, 40, 200, 40 } };
  ASSERT_EQ(segment().size(), 2u);
  ASSERT_NE(objectFor(0), objectFor(1));
  EXPECT_NEAR(objectFor(0)->box.dimensions.z(), 0.16, 0.01);
  EXPECT_NEAR(objectFor(1)->box.dimensions.z(), 0.12, 0.01);
}

/// The colour seams are off by default (their time); the kitchen's config/default.yaml turns them on.
constexpr double kKitchenColourEdge = 0.06;

// Flush, the lower one nearer the camera: from the kitchen's 2.4 m the crease
// where its top meets the other's side is too shallow for a concave edge, but
// their colours differ at it. (Seen from the other side, behind coplanar side
// faces, only colour would tell them apart: no seam there.)
TEST_F(ObjectSegmentationTest, SeparatesTouchingBoxesOfTwoColoursFarAway)
{
  camera_ = SyntheticCamera::lookingAt(Eigen::Vector3f(-1.2f, -1.2f, top_ + 1.8f), Eigen::Vector3f(0.f, 0.f, top_));
  params_.object.min_points = 60;
  params_.object.colour_edge = kKitchenColourEdge;
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.08f }, { 0.1f, 0.1f, 0.16f }, 0.f, 200, 40, 40 },
                   { { 0.f, -0.1f, top_ + 0.06f }, { 0.1f, 0.1f, 0.12f }, 0.f, 40, 160, 200 } };
  ASSERT_EQ(segment().size(), 2u);
  ASSERT_NE(objectFor(0), objectFor(1));
  params_.object.colour_edge = 0.0;
  EXPECT_EQ(segment().size(), 1u);  // what the colour seam adds
}

// A label band: the lower part of a box in another colour, flush with the rest.
TEST_F(ObjectSegmentationTest, KeepsABoxWithALabelBandWhole)
{
  camera_ = SyntheticCamera::lookingAt(Eigen::Vector3f(-1.2f, -1.2f, top_ + 1.8f), Eigen::Vector3f(0.f, 0.f, top_));
  params_.object.min_points = 60;
  params_.object.colour_edge = kKitchenColourEdge;  // the seam's cut must not split the bands
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.04f }, { 0.1f, 0.1f, 0.08f }, 0.3f, 40, 160, 200 },
                   { { 0.f, 0.f, top_ + 0.12f }, { 0.1f, 0.1f, 0.08f }, 0.3f, 200, 40, 40 } };
  ASSERT_EQ(segment().size(), 1u);
  EXPECT_NEAR(segment().front().box.dimensions.z(), 0.16, 0.015);
}

TEST_F(ObjectSegmentationTest, SeparatesABoxStackedOnABox)
{
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.04f }, { 0.25f, 0.2f, 0.08f } },
                   { { 0.f, 0.f, top_ + 0.13f }, { 0.1f, 0.08f, 0.1f }, 0.3f } };
  ASSERT_EQ(segment().size(), 2u);
  ASSERT_NE(objectFor(0), objectFor(1));
  EXPECT_NEAR(objectFor(1)->box.dimensions.z(), 0.1, 0.01);
}

// Behind a lower box, the tall box's lower part is hidden: its box still
// stands on the table (and has its full height), not on its lowest visible point.
TEST_F(ObjectSegmentationTest, CompletesABoxHiddenBehindAnOccluderDownToTheTable)
{
  scene_.boxes = { { { 0.1f, 0.05f, top_ + 0.125f }, { 0.08f, 0.08f, 0.25f }, 0.5f, 200, 40, 40 },
                   { { -0.005f, -0.008f, top_ + 0.05f }, { 0.06f, 0.2f, 0.1f }, 0.5f, 40, 200, 40 } };
  ASSERT_EQ(segment().size(), 2u);
  const Object* tall = objectFor(0);
  ASSERT_NE(tall, nullptr);
  EXPECT_NEAR(tall->box.dimensions.z(), 0.25, 0.01);
  EXPECT_NEAR(tall->box.center.z(), top_ + 0.125f, 0.005);
}

// The highest of many noisy points lies several sigma above the top face; the
// box top is where the top face is.
TEST_F(ObjectSegmentationTest, BoxTopIsNotRaisedByTheDepthNoise)
{
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.1f }, { 0.12f, 0.1f, 0.2f }, 0.3f } };
  ASSERT_EQ(segment().size(), 1u);
  EXPECT_NEAR(result_.objects[0].box.dimensions.z(), 0.2, 0.003);
  EXPECT_NEAR(result_.objects[0].box.center.z(), top_ + 0.1f, 0.002);
}

TEST_F(ObjectSegmentationTest, KeepsACylinderWhole)
{
  scene_.cylinders = { { { 0.f, 0.f, top_ }, 0.06f, 0.15f } };
  ASSERT_EQ(segment().size(), 1u);
}

TEST_F(ObjectSegmentationTest, IndicesAddressTheOrganizedCloud)
{
  scene_.boxes = { { { 0.f, 0.f, top_ + 0.05f }, { 0.1f, 0.1f, 0.1f } } };
  ASSERT_EQ(segment().size(), 1u);
  const Object& o = result_.objects[0];
  EXPECT_EQ(result_.clouds.cut->height, 424u);
  const long on_box = std::count_if(o.indices.begin(), o.indices.end(),
                                    [&](int i) { return labels_[i] == SyntheticScene::kObjectLabel; });
  EXPECT_GT(on_box, 0.99 * o.indices.size());
  EXPECT_TRUE(std::is_sorted(o.indices.begin(), o.indices.end()));
}

TEST_F(ObjectSegmentationTest, EmptyTableHasNoObjects)
{
  EXPECT_TRUE(segment().empty());
}

// Unorganized clouds are projected onto a pixel grid (test_grid_projection.cpp).
TEST_F(ObjectSegmentationTest, DescribesGivenPointSetsAsItsOwnSegments)
{
  scene_.boxes = { { { -0.2f, 0.1f, top_ + 0.1f }, { 0.16f, 0.06f, 0.2f }, 0.4f } };
  scene_.cylinders = { { { 0.15f, -0.1f, top_ }, 0.04f, 0.12f } };
  ASSERT_EQ(segment().size(), 2u);
  std::vector<std::vector<int>> labelled(3);  // the box, the cylinder and a set of table pixels only
  for (std::size_t i = 0; i < labels_.size(); ++i)
    if (labels_[i] >= SyntheticScene::kObjectLabel)
      labelled[labels_[i] - SyntheticScene::kObjectLabel].push_back(static_cast<int>(i));
    else if (labels_[i] == SyntheticScene::kTable)
      labelled[2].push_back(static_cast<int>(i));
  const std::vector<Object> described = ObjectSegmentation(params_.object)
                                            .describe(*result_.clouds.cut, result_.surfaces,
                                                      camera_.world_from_camera.translation(), labelled);
  ASSERT_EQ(described.size(), 2u);  // the table's pixels stand on no surface
  for (int k = 0; k < 2; ++k)
  {
    const Object* segmented = objectFor(k);
    ASSERT_NE(segmented, nullptr);
    EXPECT_LT((described[k].box.center - segmented->box.center).norm(), 0.002);
    EXPECT_LT((described[k].box.dimensions - segmented->box.dimensions).norm(), 0.004);
  }
  Cloud row = *result_.clouds.cut;
  row.width = static_cast<std::uint32_t>(row.size());
  row.height = 1;
  EXPECT_THROW(ObjectSegmentation().describe(row, result_.surfaces, Eigen::Vector3f::Zero(), labelled), InputError);
}

TEST(ObjectSegmentationInput, AcceptsAnUnorganizedCloud)
{
  Cloud cloud;
  cloud.push_back(PointT(0.f, 0.f, 1.f));
  cloud.push_back(PointT(0.f, 1.f, 1.f));
  std::vector<Object> objects;
  EXPECT_NO_THROW(objects = ObjectSegmentation().segment(cloud, {}, Eigen::Vector3f::Zero()));
  EXPECT_TRUE(objects.empty());
}

TEST(ObjectSegmentationInput, RejectsAnAllNaNUnorganizedCloud)
{
  Cloud cloud;
  cloud.push_back(PointT(std::numeric_limits<float>::quiet_NaN(), 0.f, 1.f));
  EXPECT_THROW(ObjectSegmentation().segment(cloud, {}, Eigen::Vector3f::Zero()), InputError);
}

TEST(ObjectSegmentationInput, RejectsAnAllNaNCloud)
{
  Cloud cloud(4, 4);
  for (PointT& p : cloud.points)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(ObjectSegmentation().segment(cloud, {}, Eigen::Vector3f::Zero()), InputError);
}

TEST(ObjectSegmentationInput, NoSurfacesGiveNoObjects)
{
  Cloud cloud(4, 4);
  for (PointT& p : cloud.points)
    p = PointT(0.f, 0.f, 1.f);
  EXPECT_TRUE(ObjectSegmentation().segment(cloud, {}, Eigen::Vector3f::Zero()).empty());
}
}  // namespace
