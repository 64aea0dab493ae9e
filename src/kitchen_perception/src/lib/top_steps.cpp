// Step 5g of the object segmentation: a segment holding the tops of objects
// of different heights side by side is split, one object per top.
#include "kitchen_perception/segmentation_steps.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

namespace kitchen_perception
{
namespace segmentation_steps
{
namespace
{
/// Flatness is measured between the pixels this far (m) to either side of a
/// pixel: a few times the depth noise's correlation length, a fraction of a top.
constexpr float kFlatChord = 0.012f;
/// A top face tilts less than asin(0.4) = 24 deg from level: a side face's
/// height changes along the chord by nearly its length, a top's by the depth
/// noise (about a sixth of the chord at 2.5 m).
constexpr float kMaxTilt = 0.4f;
/// Neighbouring flat pixels closer than this in height lie on one top face.
constexpr float kSameTop = 0.01f;
/// A top face is level: the middle 80 % of its heights lie within this share
/// of top_step (twice the depth noise at 2.5 m); the slanting top of a lying or
/// leaning object, whose level pixels may fall into pieces at different
/// heights, is none.
constexpr float kTopSpread = 0.5f;
/// A level surrounded by what of the segment rises above it (a share of its
/// points inside the convex hull of the segment's points `top_step` higher,
/// grown by kFootprintGrowth) is the floor of a container, not an object: its
/// walls, even a rim too thin for a level of its own, stand around it.
constexpr double kContained = 0.5;
constexpr double kFootprintGrowth = 0.01;
/// A point lies no higher than its object's top by more than the depth noise.
constexpr float kAboveTop = 0.01f;

/// The pixels `step` to the left, right, top and bottom of pixel `i` in segment `id` (-1 where there is none).
std::array<int, 4> segmentNeighbours(int width, const std::vector<int>& segment_of, int id, int i, int step = 1)
{
  const int n = static_cast<int>(segment_of.size());
  const auto in_segment = [&](int j) { return j >= 0 && j < n && segment_of[j] == id ? j : -1; };
  return { i % width >= step ? in_segment(i - step) : -1, i % width + step < width ? in_segment(i + step) : -1,
           in_segment(i - step * width), in_segment(i + step * width) };
}

/// Each pixel's place in its segment's sorted members, over the members' span of the image.
class MemberIndex
{
public:
  explicit MemberIndex(const std::vector<int>& members)
    : first_(members.front()), place_(static_cast<std::size_t>(members.back() - members.front() + 1))
  {
    for (std::size_t k = 0; k < members.size(); ++k)
      place_[members[k] - first_] = static_cast<int>(k);
  }
  /// The place of `pixel`, which must be a member.
  int operator[](int pixel) const { return place_[pixel - first_]; }

private:
  int first_;
  std::vector<int> place_;
};

/// A segment's members on its surface: their heights and their positions in its plane, on demand.
struct SegmentGeometry
{
  const Cloud* cloud = nullptr;
  const std::vector<int>* members = nullptr;
  const Surface* surface = nullptr;
  Eigen::Matrix<float, 2, 3> in_plane;  ///< the surface's in-plane axes as rows

  float height(int k) const { return surface->height((*cloud)[(*members)[k]].getVector3fMap()); }
  cv::Point2f flat(int k) const
  {
    const Eigen::Vector2f q = in_plane * (*cloud)[(*members)[k]].getVector3fMap();
    return { q.x(), q.y() };
  }
};

SegmentGeometry describeSegment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                const std::vector<int>& stands_on, const std::vector<int>& members)
{
  SegmentGeometry geometry;
  geometry.cloud = &cloud;
  geometry.members = &members;
  geometry.surface = &surfaces[mostStoodOn(stands_on, members, surfaces.size())];
  geometry.in_plane = frameWithUp(geometry.surface->normal()).leftCols<2>().transpose();
  return geometry;
}

/// Where a segment is level, tested on the pixels of a lattice of `stride`
/// (half the chord: finer samples see the same chords).
struct LevelSamples
{
  std::vector<std::uint8_t> level;  ///< per member: a sample where the segment is level
  int stride = 1;
};

/// The members on the lattice where the points a chord to either side, along
/// the row and the column, are in the segment and differ in height by less
/// than kMaxTilt of their distance.
LevelSamples levelPixels(int width, int height, const Cloud& cloud, const std::vector<int>& segment_of, int id,
                         const std::vector<int>& members, const SegmentGeometry& geometry,
                         const Eigen::Vector3f& viewpoint, float focal)
{
  LevelSamples samples;
  samples.level.assign(members.size(), 0);
  const auto member = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < width && v < height && segment_of[v * width + u] == id;
  };
  const auto levelAlong = [&](int a, int b) {
    const Eigen::Vector3f pa = cloud[a].getVector3fMap(), pb = cloud[b].getVector3fMap();
    const float rise = geometry.surface->height(pa) - geometry.surface->height(pb);
    return rise * rise < kMaxTilt * kMaxTilt * (pa - pb).squaredNorm();
  };
  // The chord in pixels at the segment's range (its middle member's): one object spans a few per cent of it.
  const int middle = members[members.size() / 2];
  const float range = (cloud[middle].getVector3fMap() - viewpoint).norm();
  const int d = std::max(1, static_cast<int>(std::lround(focal * kFlatChord / range)));
  samples.stride = std::max(1, d / 2);
  for (std::size_t k = 0; k < members.size(); ++k)
  {
    const int i = members[k], u = i % width, v = i / width;
    if (u % samples.stride || v % samples.stride)
      continue;
    samples.level[k] = member(u - d, v) && member(u + d, v) && levelAlong(i - d, i + d) && member(u, v - d) &&
                       member(u, v + d) && levelAlong(i - d * width, i + d * width);
  }
  return samples;
}

/// One height level of a segment: the members on its top faces and its footprint.
struct Level
{
  float height = 0.f;
  std::vector<int> tops;  ///< positions in the segment's members
  std::vector<cv::Point2f> hull;
};

/// The top faces of a segment: components of level samples (lattice
/// neighbours within kSameTop in height) covering at least `min_top` pixels
/// and level within kTopSpread, grouped into levels whose heights lie
/// `top_step` or more apart, lowest first.
std::vector<Level> topLevels(int width, const std::vector<int>& members, const MemberIndex& position,
                             const std::vector<int>& segment_of, int id, const LevelSamples& samples,
                             const SegmentGeometry& geometry, int min_top, float top_step)
{
  const std::vector<std::uint8_t>& level = samples.level;
  std::vector<int> face_of(members.size(), -1);
  std::vector<std::vector<int>> faces;
  for (std::size_t start = 0; start < members.size(); ++start)
  {
    if (!level[start] || face_of[start] >= 0)
      continue;
    faces.emplace_back();
    std::vector<int> stack{ static_cast<int>(start) };
    face_of[start] = static_cast<int>(faces.size()) - 1;
    while (!stack.empty())
    {
      const int a = stack.back();
      stack.pop_back();
      faces.back().push_back(a);
      for (const int j : segmentNeighbours(width, segment_of, id, members[a], samples.stride))
      {
        if (j < 0)
          continue;
        const int b = position[j];
        if (!level[b] || face_of[b] >= 0 || std::abs(geometry.height(b) - geometry.height(a)) >= kSameTop)
          continue;
        face_of[b] = face_of[a];
        stack.push_back(b);
      }
    }
  }
  std::vector<std::pair<float, int>> by_height;  // (median height, face)
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (static_cast<int>(faces[f].size()) * samples.stride * samples.stride >= min_top)
    {
      std::vector<float> heights;
      for (int k : faces[f])
        heights.push_back(geometry.height(k));
      std::sort(heights.begin(), heights.end());
      const float spread = heights[heights.size() * 9 / 10] - heights[heights.size() / 10];
      if (spread <= kTopSpread * top_step)
        by_height.emplace_back(heights[heights.size() / 2], static_cast<int>(f));
    }
  std::sort(by_height.begin(), by_height.end());
  std::vector<Level> levels;
  for (std::size_t n = 0; n < by_height.size(); ++n)
  {
    if (n == 0 || by_height[n].first - by_height[n - 1].first >= top_step)
      levels.emplace_back();
    Level& current = levels.back();
    current.tops.insert(current.tops.end(), faces[by_height[n].second].begin(), faces[by_height[n].second].end());
    current.height = by_height[n].first;  // the highest face's
  }
  for (Level& l : levels)
  {
    std::vector<cv::Point2f> points;
    for (int k : l.tops)
      points.push_back(geometry.flat(k));
    cv::convexHull(points, l.hull);
  }
  return levels;
}

/// Whether `floor` lies inside what of the segment rises `top_step` above it (see kContained).
bool isFloor(const Level& floor, const std::vector<int>& members, const LevelSamples& samples,
             const SegmentGeometry& geometry, float top_step)
{
  std::vector<cv::Point2f> higher, walls;
  for (std::size_t k = 0; k < members.size(); ++k)
  {
    const int u = members[k] % geometry.cloud->width, v = members[k] / geometry.cloud->width;
    const bool sample = u % samples.stride == 0 && v % samples.stride == 0;
    if (sample && geometry.height(static_cast<int>(k)) > floor.height + top_step)
      higher.push_back(geometry.flat(static_cast<int>(k)));
  }
  if (higher.size() < 3)
    return false;
  cv::convexHull(higher, walls);
  int inside = 0;
  for (int k : floor.tops)
    inside += cv::pointPolygonTest(walls, geometry.flat(k), true) >= -kFootprintGrowth;
  return inside > kContained * floor.tops.size();
}

/// The level each member reaches first when the tops grow breadth-first
/// through the segment's 4-neighbours, all at once, each only into pixels that
/// do not rise above it (the sides above a lower top go to the higher one);
/// -1 for pixels no top reaches.
std::vector<int> growLevels(int width, const std::vector<int>& members, const MemberIndex& position,
                            const std::vector<int>& segment_of, int id, const std::vector<Level>& levels,
                            const std::vector<float>& heights)
{
  std::vector<int> owner(members.size(), -1);
  std::deque<int> queue;
  for (std::size_t l = 0; l < levels.size(); ++l)
    for (int k : levels[l].tops)
    {
      owner[k] = static_cast<int>(l);
      queue.push_back(k);
    }
  while (!queue.empty())
  {
    const int k = queue.front();
    queue.pop_front();
    for (const int j : segmentNeighbours(width, segment_of, id, members[k]))
    {
      if (j < 0)
        continue;
      const int n = position[j];
      if (owner[n] >= 0 || heights[n] > levels[owner[k]].height + kAboveTop)
        continue;
      owner[n] = owner[k];
      queue.push_back(n);
    }
  }
  return owner;
}

/// The level each member belongs to: of the levels it does not rise above,
/// the one whose footprint it lies nearest (an object's sides stand on the
/// edge of its top's footprint); where two footprints are about as near (within
/// kFootprintGrowth: inside both, as under a stacked object, or at the seam
/// of two), the one that reaches it first along the surface (growLevels).
/// Pixels above every level go to the highest.
std::vector<int> assignToLevels(int width, const std::vector<int>& members, const MemberIndex& position,
                                const std::vector<int>& segment_of, int id, const std::vector<Level>& levels,
                                const SegmentGeometry& geometry)
{
  std::vector<float> heights(members.size());
  for (std::size_t k = 0; k < members.size(); ++k)
    heights[k] = geometry.height(static_cast<int>(k));
  const std::vector<int> grown = growLevels(width, members, position, segment_of, id, levels, heights);
  std::vector<int> owner(members.size(), static_cast<int>(levels.size()) - 1);
  std::vector<double> outside(levels.size());
  for (std::size_t k = 0; k < members.size(); ++k)
  {
    const cv::Point2f flat = geometry.flat(static_cast<int>(k));
    double nearest = std::numeric_limits<double>::max();
    for (std::size_t l = 0; l < levels.size(); ++l)
    {
      if (heights[k] > levels[l].height + kAboveTop)
        outside[l] = std::numeric_limits<double>::max();
      else if (cv::pointPolygonTest(levels[l].hull, flat, false) >= 0)
        outside[l] = 0.0;
      else
        outside[l] = -cv::pointPolygonTest(levels[l].hull, flat, true);
      if (outside[l] < nearest)
      {
        nearest = outside[l];
        owner[k] = static_cast<int>(l);
      }
    }
    if (grown[k] >= 0 && outside[grown[k]] <= nearest + kFootprintGrowth)
      owner[k] = grown[k];
  }
  return owner;
}
}  // namespace

void splitAtTopSteps(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                     const std::vector<int>& stands_on, const Eigen::Vector3f& viewpoint, float focal,
                     const ObjectSegmentationParams& params, Segments& segments)
{
  const float top_step = static_cast<float>(params.top_step);
  const int min_top = std::max(1, params.min_points / 4);
  const std::size_t count = segments.members.size();
  for (std::size_t id = 0; id < count; ++id)
  {
    const std::vector<int> members = segments.members[id];  // a copy: new segments are appended
    if (static_cast<int>(members.size()) < 2 * params.min_points)
      continue;
    const MemberIndex position(members);
    const SegmentGeometry geometry = describeSegment(cloud, surfaces, stands_on, members);
    const LevelSamples level = levelPixels(width, height, cloud, segments.segment_of, static_cast<int>(id), members,
                                           geometry, viewpoint, focal);
    std::vector<Level> levels = topLevels(width, members, position, segments.segment_of, static_cast<int>(id), level,
                                          geometry, min_top, top_step);
    if (levels.size() > 1)
      levels.erase(std::remove_if(levels.begin(), levels.end(),
                                  [&](const Level& l) { return isFloor(l, members, level, geometry, top_step); }),
                   levels.end());
    std::vector<int> owner;
    while (levels.size() > 1)
    {
      owner = assignToLevels(width, members, position, segments.segment_of, static_cast<int>(id), levels, geometry);
      std::vector<int> sizes(levels.size(), 0);
      for (int l : owner)
        ++sizes[l];
      const auto smallest = std::min_element(sizes.begin(), sizes.end());
      if (*smallest >= params.min_points)
        break;
      levels.erase(levels.begin() + (smallest - sizes.begin()));
    }
    if (levels.size() < 2)
      continue;
    // Level 0 keeps the segment's number; the others become new segments.
    std::vector<std::vector<int>> pieces(levels.size());
    for (std::size_t k = 0; k < members.size(); ++k)
      pieces[owner[k]].push_back(members[k]);
    for (std::size_t l = 1; l < pieces.size(); ++l)
    {
      const int new_id = static_cast<int>(segments.members.size());
      for (int i : pieces[l])
        segments.segment_of[i] = new_id;
      segments.members.push_back(std::move(pieces[l]));
    }
    segments.members[id] = std::move(pieces[0]);
  }
}

}  // namespace segmentation_steps
}  // namespace kitchen_perception
