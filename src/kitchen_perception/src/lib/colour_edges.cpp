// Steps 3b and 4c of the object segmentation: colour edges between touching
// objects, and the colour bands of one object joined again.
#include "kitchen_perception/segmentation_steps.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace kitchen_perception
{
namespace segmentation_steps
{
namespace
{
/// Neighbours this much apart in range (per metre of range: 1 cm at 2.5 m,
/// four times the depth noise there) lie on two surfaces, one in front.
constexpr float kSeamStep = 0.004f;
/// r + g + b (mean over 3x3) below which a pixel's chromaticity is mostly noise:
/// such pixels make no colour edge. 10 a channel, several times the colour
/// noise left after the mean: dark brown and black objects still have a colour.
constexpr float kMinBrightness = 30.f;
/// Colour regions of one object (its bands, its lid) stand on one footprint:
/// most points of one lie over the other's footprint (its convex hull on the
/// surface grown by this margin, m: twice the depth noise at 2.5 m). Touching
/// objects stand side by side, their footprints only share the seam.
constexpr double kFootprintMargin = 0.005;
constexpr double kSameFootprint = 0.5;
constexpr double kOutlierShare = 0.05;
/// The boundary between the colour regions of one object climbs: most steps
/// between its neighbouring pixels rise along the surface normal by more than
/// this fraction of their length (30 deg from level), from band to band down
/// its side. Seams of touching objects run level over their tops and across
/// their sides.
constexpr float kClimb = 0.5f;

/// rg chromaticity of every kept candidate, its colour averaged over the kept
/// candidates of its 3x3 neighbourhood (a third of the pixel noise), NaN where
/// too dark: colour without the shading (faces of one object lit differently).
std::vector<Eigen::Vector2f> smoothedChromaticity(int width, int height, const Cloud& cloud, const Candidates& candidates)
{
  std::vector<Eigen::Vector2f> chroma(cloud.size(), Eigen::Vector2f::Constant(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (!candidates.keep[i])
        continue;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int count = 0;
      for (int dv = std::max(v - 1, 0); dv <= std::min(v + 1, height - 1); ++dv)
        for (int du = std::max(u - 1, 0); du <= std::min(u + 1, width - 1); ++du)
        {
          const int j = dv * width + du;
          if (candidates.keep[j])
          {
            sum += Eigen::Vector3f(cloud[j].r, cloud[j].g, cloud[j].b);
            ++count;
          }
        }
      if (sum.sum() >= kMinBrightness * count)
        chroma[i] = Eigen::Vector2f(sum.x(), sum.y()) / sum.sum();
    }
  return chroma;
}
}  // namespace

PixelMask findColourEdges(int width, int height, const Cloud& cloud, const Candidates& candidates,
                          const PixelLinks& linked, float threshold, const PixelMask& creases)
{
  const std::vector<Eigen::Vector2f> chroma = smoothedChromaticity(width, height, cloud, candidates);
  PixelMask edge(cloud.size(), 0);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (!candidates.keep[i] || std::isnan(chroma[i].x()))
        continue;
      // One pixel of every differing pair is enough to close the cut; across
      // a step in range (one object in front of the other) it is a seam itself.
      for (int j : { u + 1 < width ? i + 1 : -1, v + 1 < height ? i + width : -1 })
        if (j >= 0 && linked(i, j) && !std::isnan(chroma[j].x()) && (chroma[i] - chroma[j]).norm() > threshold)
          edge[i] = std::abs(candidates.range[i] - candidates.range[j]) > kSeamStep * candidates.range[i] ? 2 : 1;
    }
  // Elsewhere only near a crease: printed texture on one flat face is no seam.
  PixelMask seam(cloud.size(), 0);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      seam[i] = edge[i] == 2;
      for (int dv = std::max(v - 1, 0); edge[i] && !seam[i] && dv <= std::min(v + 1, height - 1); ++dv)
        for (int du = std::max(u - 1, 0); du <= std::min(u + 1, width - 1); ++du)
          seam[i] |= creases[dv * width + du];
    }
  return seam;
}

namespace
{
/// The piece `k` was merged into, following `merged_into` to its root.
int rootOf(const std::vector<int>& merged_into, int k)
{
  while (merged_into[k] != k)
    k = merged_into[k];
  return k;
}

/// A segment's points on the plane of the surface it stands on.
std::vector<cv::Point2f> footprint(const Cloud& cloud, const std::vector<int>& members, const Surface& surface)
{
  const Eigen::Vector3f n = surface.normal();
  const Eigen::Vector3f e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<cv::Point2f> points;
  points.reserve(members.size());
  for (int i : members)
  {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    points.emplace_back(p.dot(e1), p.dot(e2));
  }
  return points;
}

/// The points without the farthest kOutlierShare from their median: flying
/// pixels at a segment's border would spread its convex hull far.
std::vector<cv::Point2f> trimmed(const std::vector<cv::Point2f>& points)
{
  std::vector<float> xs, ys;
  for (const cv::Point2f& p : points)
  {
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
  std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
  const cv::Point2f median(xs[xs.size() / 2], ys[ys.size() / 2]);
  std::vector<float> distances;
  for (const cv::Point2f& p : points)
    distances.push_back(static_cast<float>(cv::norm(p - median)));
  std::vector<float> sorted = distances;
  const std::size_t keep = static_cast<std::size_t>((1.0 - kOutlierShare) * (sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + keep, sorted.end());
  std::vector<cv::Point2f> kept;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (distances[k] <= sorted[keep])
      kept.push_back(points[k]);
  return kept;
}

/// Fraction of `points` inside `hull` grown by kFootprintMargin.
double fractionInside(const std::vector<cv::Point2f>& points, const std::vector<cv::Point2f>& hull)
{
  int inside = 0;
  for (const cv::Point2f& p : points)
    inside += cv::pointPolygonTest(hull, p, true) >= -kFootprintMargin;
  return points.empty() ? 0.0 : static_cast<double>(inside) / points.size();
}

/// A colour piece too small to be an object goes back to the neighbour of its
/// geometric component it shares most links with (`boundary`: pairs of pieces
/// -> linked pixel pairs), smallest first: as a fragment, step 5 would give it
/// to any neighbour. `merged_into` holds the merges so far and gains these.
void keepFragmentsInTheirComponent(const Segments& segments,
                                   const std::map<std::pair<int, int>, std::pair<int, int>>& boundary, int min_points,
                                   std::vector<int>& merged_into)
{
  const auto root = [&](int k) { return rootOf(merged_into, k); };
  std::vector<int> size(segments.members.size(), 0);
  for (int k = 0; k < static_cast<int>(size.size()); ++k)
    size[root(k)] += static_cast<int>(segments.members[k].size());
  std::vector<int> order(size.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return size[a] < size[b]; });
  for (int k : order)
  {
    if (root(k) != k || size[k] == 0 || size[k] >= min_points)
      continue;
    std::map<int, int> links;  // neighbouring piece -> linked pairs
    for (const auto& [pair, steps] : boundary)
    {
      const int a = root(pair.first), b = root(pair.second);
      if (a != b && (a == k || b == k))
        links[a == k ? b : a] += steps.first + steps.second;
    }
    if (links.empty())
      continue;
    const int into = std::max_element(links.begin(), links.end(), [](const auto& x, const auto& y) {
                       return x.second < y.second;
                     })->first;
    merged_into[k] = into;
    size[into] += size[k];
  }
}
}  // namespace

void joinColourBands(int width, int height, const Cloud& cloud, const std::vector<Surface>& surfaces,
                     const std::vector<int>& stands_on, const PixelLinks& linked,
                     const std::vector<int>& geometric_component, int min_points, Segments& segments)
{
  // Neighbouring segments of one geometric component -> their linked pixel pairs (climbing, level).
  std::map<std::pair<int, int>, std::pair<int, int>> boundary;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      const int a = segments.segment_of[i];
      if (a < 0)
        continue;
      for (int j : { u + 1 < width ? i + 1 : -1, v + 1 < height ? i + width : -1 })
      {
        if (j < 0 || segments.segment_of[j] < 0 || segments.segment_of[j] == a ||
            geometric_component[i] != geometric_component[j] || !linked(i, j))
          continue;
        const Eigen::Vector3f step = cloud[j].getVector3fMap() - cloud[i].getVector3fMap();
        const bool climbs = std::abs(step.dot(surfaces[stands_on[i]].normal())) > kClimb * step.norm();
        auto& count = boundary[std::minmax(a, segments.segment_of[j])];
        ++(climbs ? count.first : count.second);
      }
    }
  std::map<int, std::vector<cv::Point2f>> points, hulls;
  std::map<int, float> level;  // median height along the surface normal
  const auto describe = [&](int k) {
    if (!hulls.count(k))
    {
      const std::vector<int>& members = segments.members[k];
      const Surface& surface = surfaces[stands_on[members.front()]];
      points[k] = footprint(cloud, members, surface);
      cv::convexHull(trimmed(points[k]), hulls[k]);
      std::vector<float> heights;
      for (int i : members)
        heights.push_back(surface.height(cloud[i].getVector3fMap()));
      std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
      level[k] = heights[heights.size() / 2];
    }
  };
  std::vector<int> merged_into(segments.members.size());
  std::iota(merged_into.begin(), merged_into.end(), 0);
  const auto root = [&](int k) { return rootOf(merged_into, k); };
  for (const auto& [pair, steps] : boundary)
  {
    if (steps.first <= steps.second)
      continue;
    describe(pair.first);
    describe(pair.second);
    // The lower piece over the upper one's footprint: the side below a band or
    // a lid. An object stacked on another is the upper piece, over the lower.
    const auto [a, b] = level[pair.first] < level[pair.second] ? pair : std::make_pair(pair.second, pair.first);
    if (fractionInside(points[a], hulls[b]) < kSameFootprint)
      continue;
    const int ra = root(a), rb = root(b);
    if (ra != rb)
      merged_into[std::max(ra, rb)] = std::min(ra, rb);
  }
  keepFragmentsInTheirComponent(segments, boundary, min_points, merged_into);
  applyMerges(merged_into, segments);
}

Segments splitAtColourSeams(const ObjectSegmentationParams& params, const Cloud& cloud,
                            const std::vector<Surface>& surfaces, const SurfaceOfPixel& surface_of,
                            const Candidates& candidates, const PixelLinks& linked, const PixelMask& concave_edge,
                            const PixelMask& slight_creases, const std::vector<int>& geometric_component)
{
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  PixelMask edge = findColourEdges(width, height, cloud, candidates, linked, static_cast<float>(params.colour_edge),
                                   slight_creases);
  for (std::size_t i = 0; i < edge.size(); ++i)
    edge[i] |= concave_edge[i];
  std::vector<int> component = connectComponents(width, height, candidates.keep, edge, linked);
  attachEdgePixels(width, height, edge, linked, component);
  Segments segments = numberSegments(component);
  joinColourBands(width, height, cloud, surfaces, surface_of.stands_on, linked, geometric_component, params.min_points,
                  segments);
  return segments;
}

}  // namespace segmentation_steps
}  // namespace kitchen_perception
