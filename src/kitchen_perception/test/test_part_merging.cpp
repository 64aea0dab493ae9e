// Step 5 of the object segmentation, the part merging, one rule at a time on
// hand-made parts and small grids.
#include "kitchen_perception/segmentation_steps.h"
#include "scenes.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numeric>

using namespace kitchen_perception;
namespace steps = kitchen_perception::segmentation_steps;

namespace
{
/// Points on the arc of a circle from angle `from` to `to` (rad).
std::vector<cv::Point2f> arc(cv::Point2f centre, float radius, float from, float to, int count = 40)
{
  std::vector<cv::Point2f> points;
  for (int k = 0; k < count; ++k)
  {
    const float a = from + (to - from) * static_cast<float>(k) / static_cast<float>(count - 1);
    points.emplace_back(centre.x + radius * std::cos(a), centre.y + radius * std::sin(a));
  }
  return points;
}

/// A rim piece of `points` points whose top edge and footprint are `rim`, at height `top`.
steps::Part rimPart(const std::vector<cv::Point2f>& rim, float top = 0.1f, int points = 1000)
{
  steps::Part part;
  part.points = points;
  part.surface = 0;
  part.top = top;
  part.rim = rim;
  cv::convexHull(rim, part.hull);
  part.centre = std::accumulate(rim.begin(), rim.end(), cv::Point2f()) / static_cast<float>(rim.size());
  return part;
}

/// A rim piece with a square footprint of side `side` around `centre` and no top edge.
steps::Part squarePart(cv::Point2f centre, float side, cv::Point pixel)
{
  const float h = 0.5f * side;
  steps::Part part = rimPart({ centre + cv::Point2f(-h, -h), centre + cv::Point2f(h, -h), centre + cv::Point2f(h, h),
                               centre + cv::Point2f(-h, h) });
  part.rim.clear();
  part.pixel = pixel;
  return part;
}

constexpr float kPi = static_cast<float>(M_PI);
const cv::Point2f kMugCentre(0.1f, -0.05f);

TEST(FitCircle, FindsTheRimDespiteAHandle)
{
  std::vector<cv::Point2f> points = arc(kMugCentre, 0.04f, 0.f, 2.f * kPi);
  for (int k = 0; k < 5; ++k)
    points.emplace_back(kMugCentre.x + 0.06f, kMugCentre.y + 0.005f * (k - 2));  // the handle
  const steps::Circle circle = steps::fitCircle(points);
  EXPECT_NEAR(circle.radius, 0.04f, 0.001f);
  EXPECT_LT(cv::norm(circle.center - kMugCentre), 0.001);
  EXPECT_LT(circle.rms, 0.001f);
}

TEST(FitCircle, FewerThanFivePointsFitNoCircle)
{
  EXPECT_EQ(steps::fitCircle(arc(kMugCentre, 0.04f, 0.f, kPi, 4)).rms, std::numeric_limits<float>::max());
}

TEST(RimCircle, RefusesACircleWiderThanTheLimit)
{
  const steps::Part a = rimPart(arc({ 0.f, 0.f }, 0.3f, 0.f, kPi)), b = rimPart(arc({ 0.f, 0.f }, 0.3f, kPi, 2 * kPi));
  EXPECT_EQ(steps::rimCircle(a, b, 0.25).rms, std::numeric_limits<float>::max());
  EXPECT_LT(steps::rimCircle(a, b, 0.5).rms, 0.001f);
}

// A mug's outside (the front half of its rim) and inside (the back half).
TEST(RimAround, JoinsTheTwoHalvesOfOneRim)
{
  const steps::Part outside = rimPart(arc(kMugCentre, 0.04f, kPi, 2 * kPi));
  const steps::Part inside = rimPart(arc(kMugCentre, 0.04f, 0.f, kPi));
  EXPECT_TRUE(steps::rimAround(outside, inside, ObjectSegmentationParams()));
}

TEST(RimAround, KeepsTwoCansSideBySideApart)
{
  const steps::Part left = rimPart(arc({ 0.f, 0.f }, 0.04f, 0.f, 2 * kPi));
  const steps::Part right = rimPart(arc({ 0.085f, 0.f }, 0.04f, 0.f, 2 * kPi));
  EXPECT_FALSE(steps::rimAround(left, right, ObjectSegmentationParams()));
}

/// Square footprints 10 cm on a side, 5 cm left and right of the origin on a 1 m surface.
struct TwoFootprints
{
  Surface surface = test::levelSurface(1.f);
  std::vector<cv::Point2f> left = squarePart({ -0.1f, 0.f }, 0.1f, {}).hull;
  std::vector<cv::Point2f> right = squarePart({ 0.1f, 0.f }, 0.1f, {}).hull;
};

TEST(SurfaceVisibility, SeenBetweenIsTheFractionOfTheSurfaceSeenBetweenTwoFootprints)
{
  const TwoFootprints f;
  steps::SurfaceVisibility none(f.surface, 0.01f), half(f.surface, 0.01f), all(f.surface, 0.01f);
  for (float x = -0.05f; x <= 0.05f; x += 0.002f)
    for (float y = -0.05f; y <= 0.05f; y += 0.002f)
    {
      all.add({ x, y, 0.f });
      if (y > 0.f)
        half.add({ x, y, 0.f });
    }
  for (steps::SurfaceVisibility* v : { &none, &half, &all })
    v->finish();
  EXPECT_EQ(none.seenBetween(f.left, f.right), 0.0);
  EXPECT_NEAR(half.seenBetween(f.left, f.right), 0.5, 0.15);
  EXPECT_GT(all.seenBetween(f.left, f.right), 0.95);
}

/// The visibility of a floor seen from 1 m above (200 x 100 pixels, focal
/// length 365), optionally under an object band over columns 120-179 with a
/// 20 x 20 hole (rows 40-59, columns 140-159) where the floor shows through.
steps::SurfaceVisibility seenFloor(bool object)
{
  const int width = 200, height = 100;
  const Cloud cloud = test::gridCloud(width, height, [&](int u, int v) {
    return Eigen::Vector3f((u - 99.5f) / 365.f, (v - 49.5f) / 365.f, 0.f);
  });
  steps::SurfaceOfPixel surface_of{ std::vector<int>(cloud.size(), -1), std::vector<int>(cloud.size(), 0) };
  for (int v = 0; v < height && object; ++v)
    for (int u = 120; u < 180; ++u)
      if (!(v >= 40 && v < 60 && u >= 140 && u < 160))
      {
        surface_of.stands_on[v * width + u] = 0;
        surface_of.lies_on[v * width + u] = -1;
      }
  const std::vector<steps::SurfaceVisibility> seen =
      steps::seenSurfaces(width, height, cloud, { test::levelSurface(1.f) }, surface_of, 0.01f);
  EXPECT_EQ(seen.size(), 1u);
  return seen.at(0);
}

std::vector<cv::Point2f> squareAt(float x, float side)
{
  return squarePart({ x, 0.f }, side, {}).hull;
}

TEST(SeenSurfaces, CountsTheOpenSurface)
{
  // Open floor between x = -0.15 and -0.05.
  EXPECT_GT(seenFloor(true).seenBetween(squareAt(-0.175f, 0.05f), squareAt(-0.025f, 0.05f)), 0.95);
}

TEST(SeenSurfaces, IgnoresTheSurfaceSeenThroughAHoleInAnObject)
{
  // Between x = 0.10 and 0.17, where the hole is (x = 0.11..0.16, y = -0.027..0.028).
  const auto left = squareAt(0.085f, 0.03f), right = squareAt(0.185f, 0.03f);
  EXPECT_GT(seenFloor(false).seenBetween(left, right), 0.95);
  EXPECT_EQ(seenFloor(true).seenBetween(left, right), 0.0);
}

TEST(SegmentBoundaries, CountsCreasesAndJumpsPerPairOfSegments)
{
  // Segments 0 | 1 above 0 | 2; segment 2 lies 5 cm lower than the others.
  const std::vector<int> segment_of = { 0, 0, 1, 1, 0, 0, 2, 2 };
  const Cloud cloud = test::gridCloud(4, 2, [&](int u, int v) {
    return Eigen::Vector3f(0.002f * u, 0.002f * v, segment_of[v * 4 + u] == 2 ? 0.95f : 1.f);
  });
  const steps::Candidates candidates{ steps::PixelMask(8, 1), std::vector<float>(8, 1.f), std::vector<float>(8, 1.f) };
  const steps::Boundaries b =
      steps::segmentBoundaries(4, segment_of, steps::PixelLinks(cloud, candidates, ObjectSegmentationParams().distance_tol));
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b.at({ 0, 1 }).linked, 1);
  EXPECT_EQ(b.at({ 0, 1 }).jumps, 0);
  EXPECT_EQ(b.at({ 0, 2 }).jumps, 1);
  EXPECT_EQ(b.at({ 1, 2 }).jumps, 2);
  EXPECT_EQ(b.at({ 1, 2 }).linked, 0);
}

TEST(AttachFragments, AFragmentJoinsTheSegmentItSharesMostCreasesWith)
{
  std::vector<steps::Part> parts(4);
  parts[0].points = parts[1].points = 500;
  parts[2].points = parts[3].points = 50;
  steps::Boundaries boundaries;
  boundaries[{ 0, 2 }].linked = 3;
  boundaries[{ 1, 2 }].linked = 7;
  boundaries[{ 1, 2 }].jumps = 20;
  boundaries[{ 0, 3 }].jumps = 20;  // only across a depth jump: stays alone
  EXPECT_EQ(steps::attachFragments(parts, boundaries, 300), (std::vector<int>{ 0, 1, 1, 3 }));
}

TEST(OccludedBetween, AnotherSegmentBetweenTwoPartsInTheImageOccludesThem)
{
  // Columns 0-5 segment 0, 10-19 segment 2 (or the surface), 24-29 segment 1.
  const int width = 30, height = 5;
  std::vector<int> segment_of(width * height, -1), lies_on(width * height, -1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      segment_of[v * width + u] = u <= 5 ? 0 : u >= 24 ? 1 : u >= 10 && u < 20 ? 2 : -1;
  const steps::Part a = squarePart({ -0.1f, 0.f }, 0.1f, { 2, 2 }), b = squarePart({ 0.1f, 0.f }, 0.1f, { 27, 2 });
  EXPECT_TRUE(steps::occludedBetween(width, height, a, b, 0, 1, segment_of, lies_on));
  for (int i = 0; i < width * height; ++i)
    if (segment_of[i] == 2)
    {
      segment_of[i] = -1;
      lies_on[i] = 0;
    }
  EXPECT_FALSE(steps::occludedBetween(width, height, a, b, 0, 1, segment_of, lies_on));
}

/// Two parts and their boundary, as the merger sees them.
struct MergerScene
{
  MergerScene() : segment_of(30 * 5, -1), lies_on(30 * 5, -1)
  {
    visibility.emplace_back(test::levelSurface(1.f), 0.01f);
    visibility[0].finish();
  }
  bool sameObject(const steps::Part& a, const steps::Part& b) const
  {
    return merger({ a, b }).sameObject(0, 1);
  }
  steps::PartMerger merger(const std::vector<steps::Part>& parts) const
  {
    const steps::PartMerger::Scene scene{ 30, 5, segment_of, lies_on, visibility, viewpoint };
    return steps::PartMerger(params, scene, parts, boundaries);
  }
  ObjectSegmentationParams params;
  std::vector<int> segment_of, lies_on;
  std::vector<steps::SurfaceVisibility> visibility;
  Eigen::Vector3f viewpoint{ 0.f, -1.f, 0.5f };  // looking along +y
  steps::Boundaries boundaries;
};

TEST(PartMerger, JoinsAContainersInsideAndOutsideTouchingAcrossItsRim)
{
  MergerScene s;
  s.boundaries[{ 0, 1 }].jumps = 30;
  s.boundaries[{ 0, 1 }].linked = 2;
  EXPECT_TRUE(s.sameObject(rimPart(arc(kMugCentre, 0.04f, kPi, 2 * kPi)), rimPart(arc(kMugCentre, 0.04f, 0.f, kPi))));
}

TEST(PartMerger, KeepsPartsOfDifferentHeightsApart)
{
  MergerScene s;
  s.boundaries[{ 0, 1 }].jumps = 30;
  EXPECT_FALSE(s.sameObject(rimPart(arc(kMugCentre, 0.04f, kPi, 2 * kPi), 0.1f),
                            rimPart(arc(kMugCentre, 0.04f, 0.f, kPi), 0.13f)));
}

TEST(PartMerger, KeepsTwoCansTouchingAlongACreaseApart)
{
  MergerScene s;
  s.boundaries[{ 0, 1 }].linked = 40;
  s.boundaries[{ 0, 1 }].jumps = 5;
  EXPECT_FALSE(s.sameObject(rimPart(arc({ 0.f, 0.f }, 0.04f, 0.f, 2 * kPi)),
                            rimPart(arc({ 0.08f, 0.f }, 0.04f, 0.f, 2 * kPi))));
}

// Parts left and right of an occluder (segment 2 between them in the image),
// the surface between them unseen: one object cut in two.
TEST(PartMerger, JoinsThePiecesOfAnObjectCutByAnOccluder)
{
  MergerScene s;
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 30; ++u)
      s.segment_of[v * 30 + u] = u <= 5 ? 0 : u >= 24 ? 1 : u >= 10 && u < 20 ? 2 : -1;
  const steps::Part a = squarePart({ -0.1f, 0.f }, 0.1f, { 2, 2 }), b = squarePart({ 0.1f, 0.f }, 0.1f, { 27, 2 });
  steps::Part occluder = squarePart({ 0.f, -0.3f }, 0.1f, { 15, 2 });
  occluder.top = 0.05f;
  std::vector<int> merged_into = { 0, 1, 2 };
  s.merger({ a, b, occluder }).mergeAll(merged_into);
  EXPECT_EQ(merged_into, (std::vector<int>{ 0, 0, 2 }));

  // The same, but the surface between them is seen: two objects.
  s.visibility[0] = steps::SurfaceVisibility(test::levelSurface(1.f), 0.01f);
  for (float x = -0.05f; x <= 0.05f; x += 0.002f)
    for (float y = -0.05f; y <= 0.05f; y += 0.002f)
      s.visibility[0].add({ x, y, 0.f });
  s.visibility[0].finish();
  EXPECT_FALSE(s.sameObject(a, b));
}

TEST(ApplyMerges, MovesMergedPixelsToTheRootKeepingThemSorted)
{
  steps::Segments segments{ { 0, 1, 2, 0, 1 }, { { 0, 3 }, { 1, 4 }, { 2 } } };
  steps::applyMerges({ 0, 0, 1 }, segments);  // 2 into 1 into 0
  EXPECT_EQ(segments.members[0], (std::vector<int>{ 0, 1, 2, 3, 4 }));
  EXPECT_TRUE(segments.members[1].empty());
  EXPECT_TRUE(segments.members[2].empty());
  EXPECT_EQ(segments.segment_of, (std::vector<int>(5, 0)));
}
}  // namespace
