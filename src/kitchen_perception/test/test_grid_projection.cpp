// Unorganized clouds: the camera fit, the projection onto its grid and the
// segmentation of an unorganized cloud against that of the organized one.
#include "kitchen_perception/grid_projection.h"
#include "kitchen_perception/pipeline.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>

using namespace kitchen_perception;

namespace
{
/// The finite points of an organized cloud in the same order, unorganized,
/// and for each the index it had in the organized one.
struct Flattened
{
  explicit Flattened(const Cloud& organized) : cloud(new Cloud)
  {
    for (std::size_t i = 0; i < organized.size(); ++i)
      if (isFinite(organized[i]))
      {
        cloud->push_back(organized[i]);
        organized_index.push_back(static_cast<int>(i));
      }
  }
  Cloud::Ptr cloud;
  std::vector<int> organized_index;
};

/// A scene of three objects on the table, two of them touching.
SyntheticScene threeObjects()
{
  SyntheticScene scene;
  const float top = scene.tableTop();
  scene.boxes = { { { -0.2f, 0.1f, top + 0.1f }, { 0.16f, 0.06f, 0.2f }, 0.4f },
                  { { 0.f, -0.1f, top + 0.06f }, { 0.1f, 0.1f, 0.12f }, 0.f, 40, 200, 40 },
                  { { -0.04f, 0.f, top + 0.08f }, { 0.1f, 0.1f, 0.16f }, 0.f, 200, 40, 40 } };
  scene.cylinders = { { { 0.2f, 0.2f, top }, 0.05f, 0.08f } };
  return scene;
}

TEST(FitPinhole, RecoversTheCameraOfACloudWhoseNaNsWereRemoved)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera camera = test::tableCamera(scene);
  const Flattened flat(*scene.render(camera, test::kNoise));
  const PinholeCamera fitted = fitPinhole(*flat.cloud, Eigen::Isometry3f::Identity());
  EXPECT_NEAR(fitted.fx, camera.fx, 0.002f * camera.fx);
  EXPECT_NEAR(fitted.fy, camera.fy, 0.002f * camera.fy);
  // Every point on its own pixel, at its original place up to a shift.
  const GridProjection projection(*flat.cloud, fitted);
  int placed = 0;
  for (int pixel = 0; pixel < fitted.width * fitted.height; ++pixel)
    placed += projection.inputIndex(pixel) >= 0;
  EXPECT_EQ(placed, static_cast<int>(flat.cloud->size()));
  EXPECT_LE(fitted.width, camera.width);
  EXPECT_LE(fitted.height, camera.height);
}

TEST(FitPinhole, GivesAScatteredCloudAPixelForAboutTwoPoints)
{
  // 20,000 points scattered over a 0.4 x 0.3 rad patch, 1 m in front of the camera.
  std::mt19937 random(3);
  std::uniform_real_distribution<float> a(-0.2f, 0.2f), b(-0.15f, 0.15f);
  Cloud cloud;
  for (int k = 0; k < 20000; ++k)
    cloud.push_back(PointT(a(random), b(random), 1.f));
  const PinholeCamera fitted = fitPinhole(cloud, Eigen::Isometry3f::Identity());
  const float expected = std::sqrt(0.5f * 20000.f / (0.4f * 0.3f));  // pixels per radian
  EXPECT_NEAR(fitted.fx, expected, 0.05f * expected);
  EXPECT_NEAR(static_cast<float>(fitted.width * fitted.height), 10000.f, 1000.f);
}

TEST(GridProjection, AHiddenPointJoinsTheSetOfTheNearPointInFrontOfIt)
{
  // A 12 x 12 lattice 1 m away, and one more point 5 mm behind pixel (4, 4).
  Cloud cloud;
  for (int v = 0; v < 12; ++v)
    for (int u = 0; u < 12; ++u)
      cloud.push_back(PointT(0.002f * u, 0.002f * v, 1.f));
  cloud.push_back(PointT(0.008f * 1.005f, 0.008f * 1.005f, 1.005f));
  const PinholeCamera fitted = fitPinhole(cloud, Eigen::Isometry3f::Identity());
  ASSERT_EQ(fitted.width, 12);
  ASSERT_EQ(fitted.height, 12);
  const GridProjection projection(cloud, fitted);
  EXPECT_EQ(projection.inputIndex(52), 52);
  const std::vector<std::vector<int>> sets = projection.toInput({ { 52, 53 }, { 0 } }, 0.016f);
  EXPECT_EQ(sets[0], (std::vector<int>{ 52, 53, 144 }));
  EXPECT_EQ(sets[1], (std::vector<int>{ 0 }));
  // Too far behind for the tolerance: in no set.
  EXPECT_EQ(projection.toInput({ { 52 } }, 0.001f)[0], (std::vector<int>{ 52 }));
}

TEST(GridProjection, HiddenPointsJoinTheSetInFrontOfThemThroughTheirNeighbours)
{
  // A 12 x 12 lattice 1 m away; behind pixel (4, 4) a chain of points 5 mm
  // apart reaching 30 mm back (a side behind a top), one point behind (5, 4),
  // one behind (6, 4) and one behind (8, 4).
  Cloud cloud;
  for (int v = 0; v < 12; ++v)
    for (int u = 0; u < 12; ++u)
      cloud.push_back(PointT(0.002f * u, 0.002f * v, 1.f));
  const auto behind = [&](int u, int v, float z) { cloud.push_back(PointT(0.002f * u * z, 0.002f * v * z, z)); };
  for (int k = 1; k <= 6; ++k)
    behind(4, 4, 1.f + 0.005f * k);  // input indices 144..149
  behind(5, 4, 1.003f);              // 150
  behind(6, 4, 1.003f);              // 151
  behind(8, 4, 1.003f);              // 152
  const GridProjection projection(cloud, fitPinhole(cloud, Eigen::Isometry3f::Identity()));
  const std::vector<std::vector<int>> sets = projection.toInput({ { 52 }, { 53 } }, 0.016f);
  // The whole chain, beyond the tolerance from the pixel's own point; the
  // point behind (5, 4) joins the set of its own pixel, not the nearer chain;
  // the one behind (6, 4), on that set's rim, joins it too; the one behind
  // (8, 4), three pixels from any set, none.
  EXPECT_EQ(sets[0], (std::vector<int>{ 52, 144, 145, 146, 147, 148, 149 }));
  EXPECT_EQ(sets[1], (std::vector<int>{ 53, 150, 151 }));
  // Between two sets a pixel of no set is on neither's rim: (5, 4) between (4, 4) and (6, 4).
  const std::vector<std::vector<int>> apart = projection.toInput({ { 52 }, { 54 } }, 0.016f);
  EXPECT_EQ(apart[0], (std::vector<int>{ 52, 144, 145, 146, 147, 148, 149 }));
  EXPECT_EQ(apart[1], (std::vector<int>{ 54, 151 }));
  // Only the points may_join accepts; the chain goes on past a refused one
  // within the tolerance (10 mm), not past three (20 mm). Alone, the set's rim
  // reaches (6, 4).
  const auto refusing = [&](int first, int last) {
    return projection.toInput({ { 52 } }, 0.016f, [=](int i) { return i < first || i > last; })[0];
  };
  EXPECT_EQ(refusing(146, 146), (std::vector<int>{ 52, 144, 145, 147, 148, 149, 150, 151 }));
  EXPECT_EQ(refusing(146, 148), (std::vector<int>{ 52, 144, 145, 150, 151 }));
}

TEST(ViewpointOf, IsTheOriginForASensorFrameAndAboveAWorldFramesTable)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera camera = test::tableCamera(scene);
  const Cloud::Ptr in_camera = scene.render(camera, test::kNoise);
  EXPECT_TRUE(viewpointOf(*in_camera).isZero());
  const Eigen::Vector3f eye = viewpointOf(*test::toWorld(*in_camera, camera));
  EXPECT_GT(eye.z(), scene.tableTop() + 0.3f);
}

TEST(InImage, HoldsForTheCameraACloudWasTakenByNotForAWiderOne)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera taken_by = test::tableCamera(scene);
  const Flattened flat(*scene.render(taken_by, test::kNoise));
  const PinholeCamera camera = fitPinhole(*flat.cloud, Eigen::Isometry3f::Identity());
  EXPECT_TRUE(inImage(*flat.cloud, camera));
  // The same cloud beside the points of a second camera turned 90 degrees: a merged cloud.
  Cloud merged = *flat.cloud;
  const Eigen::Isometry3f turned(Eigen::AngleAxisf(static_cast<float>(M_PI) / 2.f, Eigen::Vector3f::UnitY()));
  for (const PointT& p : flat.cloud->points)
  {
    PointT q = p;
    q.getVector3fMap() = turned * p.getVector3fMap();
    merged.push_back(q);
  }
  EXPECT_FALSE(inImage(merged, camera));
  // A camera moved sideways by half its field of view sees too few of them.
  PinholeCamera shifted = camera;
  shifted.cx -= 0.5f * static_cast<float>(camera.width);
  EXPECT_FALSE(inImage(*flat.cloud, shifted));
  EXPECT_FALSE(inImage(Cloud(), camera));
}

/// The best fraction of `object` (organized pixel indices) covered by one of
/// `objects` (indices into `flat`), by IoU.
double bestIoU(const std::vector<int>& object, const std::vector<Object>& objects, const Flattened& flat)
{
  double best = 0.0;
  for (const Object& o : objects)
  {
    std::vector<int> mapped;
    for (int i : o.indices)
      mapped.push_back(flat.organized_index[i]);
    std::vector<int> common;
    std::set_intersection(object.begin(), object.end(), mapped.begin(), mapped.end(), std::back_inserter(common));
    best = std::max(best, static_cast<double>(common.size()) / (object.size() + mapped.size() - common.size()));
  }
  return best;
}

// With the camera pose known (as the calibration gives it), the unorganized
// cloud lands on the camera's own grid: the same objects as the organized one.
TEST(UnorganizedSegmentation, FindsTheSameObjectsAsTheOrganizedCloud)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera camera = test::tableCamera(scene);
  const Cloud::Ptr organized = scene.render(camera, test::kNoise, 7);
  const Flattened flat(*organized);
  PipelineParams params;
  params.preprocessor.min_z = scene.tableTop() - 0.1;
  const auto run = [&](const Cloud::Ptr& cloud) {
    Pipeline pipeline(params);
    pipeline.registrar().setInitialTransform(camera.world_from_camera);
    return pipeline.run(cloud).objects;
  };
  const std::vector<Object> expected = run(organized);
  const std::vector<Object> objects = run(flat.cloud);
  ASSERT_EQ(expected.size(), 4u);
  ASSERT_EQ(objects.size(), expected.size());
  for (const Object& o : expected)
    EXPECT_GT(bestIoU(o.indices, objects, flat), 0.98);
  for (const Object& o : objects)
    EXPECT_TRUE(std::is_sorted(o.indices.begin(), o.indices.end()));
}

/// Four objects, each mostly (90 %) the points of one of the scene's objects, all different.
void expectTheFourObjects(const std::vector<Object>& objects, const std::vector<int>& labels)
{
  ASSERT_EQ(objects.size(), 4u);
  std::set<int> found;
  for (const Object& o : objects)
  {
    std::map<int, int> votes;
    for (int i : o.indices)
      ++votes[labels[i]];
    const auto best = std::max_element(votes.begin(), votes.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_GE(best->first, SyntheticScene::kObjectLabel);
    EXPECT_GT(best->second, 0.9 * o.indices.size());  // a coarser grid than the camera's: rougher borders
    found.insert(best->first);
  }
  EXPECT_EQ(found.size(), 4u);
}

// A world-frame cloud (z up) in shuffled order, no pose, the site's crop: seen
// from above the table, the same four objects, their indices into the input.
TEST(UnorganizedSegmentation, SegmentsAShuffledWorldFrameCloudWithoutAPose)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera camera = test::tableCamera(scene);
  std::vector<int> labels;
  const Cloud::Ptr world = test::toWorld(*scene.render(camera, test::kNoise, 7, &labels), camera);
  std::vector<int> order;
  for (std::size_t i = 0; i < world->size(); ++i)
    if (isFinite((*world)[i]))
      order.push_back(static_cast<int>(i));
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  Cloud::Ptr shuffled(new Cloud);
  std::vector<int> shuffled_labels;
  for (int i : order)
  {
    shuffled->push_back((*world)[i]);
    shuffled_labels.push_back(labels[i]);
  }
  PipelineParams params;
  params.preprocessor.min_z = scene.tableTop() - 0.1;
  expectTheFourObjects(Pipeline(params).run(shuffled).objects, shuffled_labels);
}

// A voxelized world-frame cloud, no pose (1 cm voxels: under a third of the camera's points,
// as in a merged or filtered cloud): the objects have about 200 points, fewer than
// min_points counts for a Kinect v2, which shrinks with the points per steradian; all four
// are found.
TEST(UnorganizedSegmentation, FindsTheObjectsOfASparseVoxelizedCloud)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera camera = test::tableCamera(scene);
  std::vector<int> labels;
  const Cloud::Ptr world = test::toWorld(*scene.render(camera, test::kNoise, 7, &labels), camera);
  // Each voxel's centroid, labelled by the most of its points.
  const float kVoxel = 0.01f;
  struct Voxel
  {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int count = 0;
    std::map<int, int> votes;
  };
  std::map<std::array<int, 3>, Voxel> voxels;
  std::size_t on_table = 0;  // in the volume of interest (the default crop box, from below the table top)
  for (std::size_t i = 0; i < world->size(); ++i)
  {
    const Eigen::Vector3f p = (*world)[i].getVector3fMap();
    if (isFinite((*world)[i]) && p.z() > scene.tableTop() - 0.1f && p.head<2>().cwiseAbs().maxCoeff() < 1.f)
    {
      ++on_table;
      const std::array<int, 3> key = { static_cast<int>(std::floor(p.x() / kVoxel)),
                                       static_cast<int>(std::floor(p.y() / kVoxel)),
                                       static_cast<int>(std::floor(p.z() / kVoxel)) };
      Voxel& voxel = voxels[key];
      voxel.sum += p;
      ++voxel.count;
      ++voxel.votes[labels[i]];
    }
  }
  Cloud::Ptr sparse(new Cloud);
  std::vector<int> sparse_labels;
  for (const auto& [key, voxel] : voxels)
  {
    PointT p;
    p.getVector3fMap() = voxel.sum / static_cast<float>(voxel.count);
    sparse->push_back(p);
    sparse_labels.push_back(std::max_element(voxel.votes.begin(), voxel.votes.end(), [](const auto& a, const auto& b) {
                              return a.second < b.second;
                            })->first);
  }
  ASSERT_LT(sparse->size(), on_table / 3);
  PipelineParams params;
  params.preprocessor.min_z = scene.tableTop() - 0.1;
  expectTheFourObjects(Pipeline(params).run(sparse).objects, sparse_labels);
}

// Two cameras on opposite sides of the table, their world-frame points merged
// into one unorganized cloud with no pose: seen from straight above, the sides
// behind each top join it, and the boxes span the objects' whole footprints.
TEST(UnorganizedSegmentation, BoxesOfAMergedCloudSpanTheWholeObjects)
{
  const SyntheticScene scene = threeObjects();
  const SyntheticCamera front = test::tableCamera(scene);
  const SyntheticCamera back = SyntheticCamera::lookingAt(Eigen::Vector3f(0.9f, 0.5f, scene.tableTop() + 0.8f),
                                                          Eigen::Vector3f(0.f, 0.f, scene.tableTop()));
  Cloud::Ptr merged(new Cloud);
  std::vector<int> merged_labels;
  for (const SyntheticCamera& camera : { front, back })
  {
    std::vector<int> labels;
    const Cloud::Ptr world = test::toWorld(*scene.render(camera, test::kNoise, 7, &labels), camera);
    for (std::size_t i = 0; i < world->size(); ++i)
      if (isFinite((*world)[i]))
      {
        merged->push_back((*world)[i]);
        merged_labels.push_back(labels[i]);
      }
  }
  PipelineParams params;
  params.preprocessor.min_z = scene.tableTop() - 0.1;
  const std::vector<Object> objects = Pipeline(params).run(merged).objects;
  expectTheFourObjects(objects, merged_labels);
  std::vector<Eigen::Vector3f> centres;
  for (const SyntheticBox& box : scene.boxes)
    centres.push_back(box.center);
  for (const SyntheticCylinder& cylinder : scene.cylinders)
    centres.push_back(cylinder.base + Eigen::Vector3f(0.f, 0.f, 0.5f * cylinder.height));
  for (const Eigen::Vector3f& centre : centres)
  {
    float nearest = std::numeric_limits<float>::max();
    for (const Object& o : objects)
      nearest = std::min(nearest, (o.box.center - centre).norm());
    EXPECT_LT(nearest, 0.01f) << "object at " << centre.transpose();
  }
}
}  // namespace
