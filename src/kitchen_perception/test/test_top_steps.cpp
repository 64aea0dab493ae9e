// Step 5g of the object segmentation: segments split at the steps between tops.
#include "kitchen_perception/segmentation_steps.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace kitchen_perception;
namespace steps = kitchen_perception::segmentation_steps;

namespace
{
/// A scene's objects rendered and put in one segment, as a missed crease leaves them.
class OneSegment
{
public:
  explicit OneSegment(const SyntheticScene& scene)
    : camera_(test::tableCamera(scene))
    , cloud_(test::toWorld(*scene.render(camera_, test::kNoise, 3, &labels_), camera_))
  {
    params_.min_points = 60;
    surfaces_ = { test::levelSurface(2.f, 0.f, 0.f, scene.tableTop()) };
    stands_on_ = steps::assignSurfaces(*cloud_, surfaces_, params_).stands_on;
    std::vector<int> component(cloud_->size(), -1);
    for (std::size_t i = 0; i < cloud_->size(); ++i)
      if (labels_[i] >= SyntheticScene::kObjectLabel && stands_on_[i] >= 0)
        component[i] = 0;
    segments_ = steps::numberSegments(component);
  }

  /// The segments after the split, each as {label: pixels}.
  std::vector<std::map<int, int>> split(double top_step)
  {
    params_.top_step = top_step;
    const Eigen::Vector3f viewpoint = camera_.world_from_camera.translation();
    steps::splitAtTopSteps(camera_.width, camera_.height, *cloud_, surfaces_, stands_on_, viewpoint,
                           steps::estimateFocalLength(*cloud_, viewpoint), params_, segments_);
    std::vector<std::map<int, int>> labels;
    for (const std::vector<int>& members : segments_.members)
    {
      labels.emplace_back();
      for (int i : members)
        ++labels.back()[labels_[i]];
    }
    return labels;
  }

private:
  SyntheticCamera camera_;
  std::vector<int> labels_;
  Cloud::Ptr cloud_;
  ObjectSegmentationParams params_;
  std::vector<Surface> surfaces_;
  std::vector<int> stands_on_;
  steps::Segments segments_;
};

/// A segment's most frequent label.
int majority(const std::map<int, int>& labels)
{
  return std::max_element(labels.begin(), labels.end(), [](const auto& a, const auto& b) {
           return a.second < b.second;
         })->first;
}

/// The share of a segment's pixels that belong to its most frequent label.
double purity(const std::map<int, int>& labels)
{
  int total = 0;
  for (const auto& entry : labels)
    total += entry.second;
  return static_cast<double>(labels.at(majority(labels))) / total;
}

SyntheticBox box(float x, float y, float z0, Eigen::Vector3f size)
{
  SyntheticBox b;
  b.center = Eigen::Vector3f(x, y, z0 + 0.5f * size.z());
  b.size = size;
  return b;
}
}  // namespace

/// `boxes` on the table, in one segment, split into two pieces, one box each.
void expectOnePiecePerBox(const std::vector<SyntheticBox>& boxes)
{
  SyntheticScene scene;
  scene.boxes = boxes;
  const std::vector<std::map<int, int>> pieces = OneSegment(scene).split(0.02);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& piece : pieces)
    EXPECT_GT(purity(piece), 0.9);
  EXPECT_NE(majority(pieces[0]), majority(pieces[1]));
}

TEST(SplitAtTopSteps, SplitsTouchingBoxesOfDifferentHeights)
{
  const float top = SyntheticScene().tableTop();
  expectOnePiecePerBox(
      { box(-0.04f, 0.f, top, { 0.08f, 0.08f, 0.10f }), box(0.04f, 0.f, top, { 0.08f, 0.08f, 0.18f }) });
}

TEST(SplitAtTopSteps, SplitsABoxStandingOnAnother)
{
  const float top = SyntheticScene().tableTop();
  expectOnePiecePerBox(
      { box(0.f, 0.f, top, { 0.20f, 0.16f, 0.05f }), box(0.03f, 0.02f, top + 0.05f, { 0.08f, 0.08f, 0.10f }) });
}

TEST(SplitAtTopSteps, KeepsAnOpenContainerWhole)
{
  // A square tray: 4 cm walls 7 cm high around a floor 2 cm high, most of it in view.
  SyntheticScene scene;
  const float top = scene.tableTop();
  scene.boxes = { box(0.f, 0.f, top, { 0.32f, 0.32f, 0.02f }), box(0.f, -0.14f, top, { 0.32f, 0.04f, 0.07f }),
                  box(0.f, 0.14f, top, { 0.32f, 0.04f, 0.07f }), box(-0.14f, 0.f, top, { 0.04f, 0.32f, 0.07f }),
                  box(0.14f, 0.f, top, { 0.04f, 0.32f, 0.07f }) };
  OneSegment segment(scene);
  EXPECT_EQ(segment.split(0.02).size(), 1u);
}

TEST(SplitAtTopSteps, KeepsBoxesOfOneHeight)
{
  SyntheticScene scene;
  const float top = scene.tableTop();
  scene.boxes = { box(-0.04f, 0.f, top, { 0.08f, 0.08f, 0.12f }), box(0.04f, 0.f, top, { 0.08f, 0.08f, 0.13f }) };
  EXPECT_EQ(OneSegment(scene).split(0.02).size(), 1u);  // 1 cm apart: within the step
}

TEST(ObjectSegmentation, SplitsAtTopStepsUnlessTopStepIsZero)
{
  SyntheticScene scene;
  const float top = scene.tableTop();
  scene.boxes = { box(-0.04f, 0.f, top, { 0.08f, 0.08f, 0.10f }), box(0.04f, 0.f, top, { 0.08f, 0.08f, 0.18f }) };
  const SyntheticCamera camera = test::tableCamera(scene);
  const Cloud::Ptr cloud = test::toWorld(*scene.render(camera, test::kNoise, 3), camera);
  const std::vector<Surface> surfaces = { test::levelSurface(2.f, 0.f, 0.f, top) };
  ObjectSegmentationParams params;
  params.split_concave = false;  // the crease between them found by no other step
  params.min_points = 60;
  const Eigen::Vector3f viewpoint = camera.world_from_camera.translation();
  EXPECT_EQ(ObjectSegmentation(params).segment(*cloud, surfaces, viewpoint).size(), 2u);
  params.top_step = 0.0;
  EXPECT_EQ(ObjectSegmentation(params).segment(*cloud, surfaces, viewpoint).size(), 1u);
}
