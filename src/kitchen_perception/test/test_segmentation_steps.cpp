// Steps 1-4 and 6 of the object segmentation, each alone on a small grid
// (step 5, the part merging, is in test_part_merging.cpp).
#include "kitchen_perception/segmentation_steps.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

using namespace kitchen_perception;
namespace steps = kitchen_perception::segmentation_steps;

namespace
{
const Eigen::Vector3f kEye(0.f, 0.f, 1.f);
constexpr float kFocal = 365.f;

/// A camera at kEye looking straight down at a floor (z = 0): pixel (u, v)
/// sees the height `height_at(u, v)`.
template <class HeightAt>
Cloud topView(int width, int height, HeightAt height_at)
{
  return test::gridCloud(width, height, [&](int u, int v) {
    const Eigen::Vector3f ray((u - 0.5f * (width - 1)) / kFocal, (v - 0.5f * (height - 1)) / kFocal, -1.f);
    return Eigen::Vector3f(kEye + (kEye.z() - height_at(u, v)) * ray);
  });
}

/// Candidates of a top view over a 2 m floor, outliers removed.
struct TopViewSteps
{
  explicit TopViewSteps(const Cloud& cloud)
    : surface_of(steps::assignSurfaces(cloud, { test::levelSurface(2.f) }, params))
    , candidates(steps::removeOutliers(cloud, surface_of.stands_on, kEye, params))
  {
  }
  ObjectSegmentationParams params;
  steps::SurfaceOfPixel surface_of;
  steps::Candidates candidates;
};

TEST(AssignSurfaces, EachPointStandsOnTheNearestSurfaceBelowOrLiesOnOne)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
    { 0.f, 0.f, 0.005f },    // on the floor
    { 0.f, 0.f, 0.05f },     // on the floor
    { 0.f, 0.f, 0.7f },      // higher than max_obj_height
    { 2.f, 0.f, 0.05f },     // beside the floor
    { 0.3f, 0.3f, 0.25f },   // on the shelf, above the floor too
    { nan, nan, nan },
  };
  const Cloud cloud = test::gridCloud(6, 1, [&](int u, int) { return points[u]; });
  const std::vector<Surface> surfaces = { test::levelSurface(1.f), test::levelSurface(0.2f, 0.3f, 0.3f, 0.2f) };
  const steps::SurfaceOfPixel s = steps::assignSurfaces(cloud, surfaces, ObjectSegmentationParams());
  EXPECT_EQ(s.stands_on, (std::vector<int>{ -1, 0, -1, -1, 1, -1 }));
  EXPECT_EQ(s.lies_on, (std::vector<int>{ 0, -1, -1, -1, -1, -1 }));
}

TEST(RemoveOutliers, DropsAFlyingPixelAndKeepsThePatchAroundIt)
{
  const Cloud cloud = topView(20, 20, [](int u, int v) { return u == 10 && v == 10 ? 0.3f : 0.05f; });
  const TopViewSteps s(cloud);
  for (int i = 0; i < 400; ++i)
    EXPECT_EQ(s.candidates.keep[i], i != 10 * 20 + 10) << "pixel " << i;
  const float range = (cloud[0].getVector3fMap() - kEye).norm();
  EXPECT_FLOAT_EQ(s.candidates.range[0], range);
  EXPECT_NEAR(s.candidates.inverse_range[0], 1.f / range, 0.002f);
}

TEST(RemoveOutliers, DropsACandidateWithTooFewCandidateNeighbours)
{
  // One pixel above the floor among pixels lying on it.
  const Cloud cloud = topView(9, 9, [](int u, int v) { return u == 4 && v == 4 ? 0.05f : 0.f; });
  const TopViewSteps s(cloud);
  EXPECT_EQ(s.surface_of.stands_on[40], 0);
  EXPECT_EQ(s.candidates.keep[40], 0);
}

TEST(EstimateFocalLength, RecoversThePinholeFocalLength)
{
  const Cloud cloud = topView(64, 48, [](int, int) { return 0.f; });
  EXPECT_NEAR(steps::estimateFocalLength(cloud, kEye), kFocal, 0.02f * kFocal);
}

// A 45 degree valley along v seen from above: the faces meet at a concave
// crease at u = 30, which is an edge; the same faces as a ridge (convex) are not.
float slope(int u)
{
  return 0.0026f * static_cast<float>(std::abs(u - 30));  // about one pixel's footprint per pixel
}

TEST(FindConcaveEdges, MarksTheCreaseWhereTwoFacesMeetConcavely)
{
  const Cloud cloud = topView(60, 30, [](int u, int) { return 0.05f + slope(u); });
  const TopViewSteps s(cloud);
  const steps::PixelMask edge = steps::findConcaveEdges(cloud, s.candidates, kFocal, s.params);
  const int row = 15 * 60;
  for (int u = 29; u <= 31; ++u)
    EXPECT_TRUE(edge[row + u]) << "u = " << u;
  EXPECT_FALSE(edge[row + 24]);
  EXPECT_FALSE(edge[row + 36]);
}

TEST(FindConcaveEdges, LeavesConvexEdgesAndPlanesUnmarked)
{
  const Cloud cloud = topView(60, 30, [](int u, int) { return 0.15f - slope(u); });
  const TopViewSteps s(cloud);
  const steps::PixelMask edge = steps::findConcaveEdges(cloud, s.candidates, kFocal, s.params);
  EXPECT_EQ(std::count(edge.begin(), edge.end(), 1), 0);
}

TEST(ConnectComponents, SplitsAtADepthJumpAndJoinsNeighboursAcrossAFace)
{
  // Left half 5 cm, right half 10 cm above the floor.
  const Cloud cloud = topView(20, 10, [](int u, int) { return u < 10 ? 0.05f : 0.1f; });
  const TopViewSteps s(cloud);
  const steps::PixelLinks linked(cloud, s.candidates, s.params.distance_tol);
  const steps::PixelMask no_edge(cloud.size(), 0);
  const std::vector<int> component = steps::connectComponents(20, 10, s.candidates.keep, no_edge, linked);
  EXPECT_EQ(component[0], component[9 * 20 + 9]);
  EXPECT_EQ(component[10], component[9 * 20 + 19]);
  EXPECT_NE(component[9], component[10]);
  EXPECT_EQ(std::set<int>(component.begin(), component.end()).size(), 2u);
}

TEST(AttachEdgePixels, EdgePixelsSeparateComponentsThenJoinTheNearest)
{
  const Cloud cloud = topView(20, 10, [](int, int) { return 0.05f; });
  const TopViewSteps s(cloud);
  const steps::PixelLinks linked(cloud, s.candidates, s.params.distance_tol);
  steps::PixelMask edge(cloud.size(), 0);
  for (int v = 0; v < 10; ++v)
    edge[v * 20 + 10] = edge[v * 20 + 11] = 1;  // a crease two pixels wide
  std::vector<int> component = steps::connectComponents(20, 10, s.candidates.keep, edge, linked);
  EXPECT_NE(component[9], component[12]);
  EXPECT_EQ(component[10], -1);
  steps::attachEdgePixels(20, 10, edge, linked, component);
  for (int v = 0; v < 10; ++v)
  {
    EXPECT_EQ(component[v * 20 + 10], component[v * 20 + 9]);
    EXPECT_EQ(component[v * 20 + 11], component[v * 20 + 12]);
  }
}

TEST(NumberSegments, NumbersSegmentsInTheOrderOfTheirFirstPixel)
{
  const steps::Segments s = steps::numberSegments({ -1, 5, 5, 2, -1, 2 });
  EXPECT_EQ(s.segment_of, (std::vector<int>{ -1, 0, 0, 1, -1, 1 }));
  ASSERT_EQ(s.members.size(), 2u);
  EXPECT_EQ(s.members[0], (std::vector<int>{ 1, 2 }));
  EXPECT_EQ(s.members[1], (std::vector<int>{ 3, 5 }));
}

TEST(TopOvershoot, IsTheHighestMinusTheMedianOfThePointsNearTheTop)
{
  EXPECT_NEAR(steps::topOvershoot({ 0.f, 0.05f, 0.1f, 0.1f, 0.1f, 0.104f, 0.112f }), 0.012f, 1e-6f);
  EXPECT_NEAR(steps::topOvershoot({ 0.1f }), 0.f, 1e-9f);
}

/// A camera at (0, 0, eye_z) looking along +x over a level floor: pixels
/// in rows above `last_row` see a wall at x = 1 m (segment 0); the rows below
/// see a point at x = `below_x` (segment `below_segment`).
struct SideView
{
  SideView(float eye_z, int last_row, float below_x, int below_segment) : eye(0.f, 0.f, eye_z)
  {
    cloud = test::gridCloud(10, 20, [&](int u, int v) {
      const Eigen::Vector3f ray(1.f, -(u - 4.5f) / kFocal, -(v - 9.5f) / kFocal);
      return Eigen::Vector3f(eye + (v <= last_row ? 1.f : below_x) * ray);
    });
    std::vector<int> component(cloud.size());
    for (int i = 0; i < 200; ++i)
      component[i] = i / 10 <= last_row ? 0 : below_segment < 0 ? -1 : 100;
    segments = steps::numberSegments(component);
  }
  bool bottomHidden() const
  {
    float bottom = std::numeric_limits<float>::max();
    for (int i : segments.members[0])
      bottom = std::min(bottom, floor.height(cloud[i].getVector3fMap()));
    return steps::bottomHidden(10, 20, cloud, segments, 0, floor, bottom, eye, kFocal);
  }
  Eigen::Vector3f eye;
  Surface floor = test::levelSurface(4.f);
  Cloud cloud;
  steps::Segments segments;
};

TEST(BottomHidden, ANearerOccluderBelowTheObjectHidesItsBottom)
{
  EXPECT_TRUE(SideView(0.3f, 11, 0.8f, -1).bottomHidden());
}

TEST(BottomHidden, TheBackgroundSeenBelowTheObjectShowsItsBottom)
{
  EXPECT_FALSE(SideView(0.3f, 11, 1.5f, -1).bottomHidden());
}

TEST(BottomHidden, ASupportAtTheSameRangeShowsItsBottom)
{
  EXPECT_FALSE(SideView(0.3f, 11, 1.f, 1).bottomHidden());
}

TEST(DescribeObject, ABoxReachingDownToTheSurfaceStandsOnItBelowItsTopFace)
{
  // The wall from 1.9 cm (under twice the surface border) to 7.1 cm above the floor.
  const SideView view(0.045f, 19, 1.f, -1);
  const ObjectSegmentationParams params;
  const std::vector<Surface> surfaces = { view.floor };
  const std::vector<int> stands_on(view.cloud.size(), 0);
  const Object object =
      steps::describeObject(10, 20, view.cloud, surfaces, stands_on, view.segments, 0, view.eye, kFocal, params);
  EXPECT_EQ(object.surface_index, 0);
  EXPECT_NEAR(object.centroid.x(), 1.f, 1e-4f);
  EXPECT_NEAR(object.centroid.z(), 0.045f, 1e-3f);
  std::vector<float> heights;
  for (const PointT& p : view.cloud.points)
    heights.push_back(p.z);
  const float top = *std::max_element(heights.begin(), heights.end()) - steps::topOvershoot(heights);
  EXPECT_NEAR(object.box.center.z() - 0.5f * object.box.dimensions.z(), 0.f, 1e-4f);
  EXPECT_NEAR(object.box.center.z() + 0.5f * object.box.dimensions.z(), top, 1e-4f);
  EXPECT_LT(top, 0.071f);
}
}  // namespace
