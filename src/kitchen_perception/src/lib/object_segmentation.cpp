#include "kitchen_perception/object_segmentation.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <numeric>

namespace kitchen_perception
{
namespace
{
constexpr float kBottomBand = 0.03f;  ///< m, an object's lower edge: points this far above its lowest one
/// An occluder is this much closer (per metre of range: about twice the
/// depth noise of two neighbouring points at 2.5 m).
constexpr float kOccluderJump = 0.004f;
/// m, an object's top: the median height of its points this far below its highest one
constexpr float kTopBand = 0.015f;

struct UnionFind
{
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> parent;
};

/// Pixels per radian of the camera that produced an organized cloud, from the
/// angle between the rays of pixels a few columns apart (works in any frame).
float estimateFocalLength(const Cloud& cloud, const Eigen::Vector3f& viewpoint)
{
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const int step = std::max(1, width / 16);
  std::vector<float> samples;
  for (int v = height / 8; v < height; v += std::max(1, height / 16))
    for (int u = 0; u + step < width; u += step)
    {
      const PointT& a = cloud.at(u, v);
      const PointT& b = cloud.at(u + step, v);
      if (!isFinite(a) || !isFinite(b))
        continue;
      const Eigen::Vector3f ra = (a.getVector3fMap() - viewpoint).normalized();
      const Eigen::Vector3f rb = (b.getVector3fMap() - viewpoint).normalized();
      const float angle = std::acos(std::clamp(ra.dot(rb), -1.f, 1.f));
      if (angle > 1e-6f)
        samples.push_back(static_cast<float>(step) / angle);
    }
  if (samples.empty())
    return 0.5f * static_cast<float>(width);  // about a 90 degree field of view
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

/// Circle through 2D points and the RMS distance of the points from it.
struct Circle
{
  cv::Point2f center;
  float radius = 0.f;
  float rms = std::numeric_limits<float>::max();
};

/// Algebraic least-squares circle (x^2 + y^2 + D x + E y + F = 0 is linear in
/// D, E, F), refitted once to the 80 % closest points so that handles and
/// spouts on a rim do not spoil it.
Circle fitCircle(std::vector<cv::Point2f> points)
{
  Circle circle;
  for (int round = 0; round < 2; ++round)
  {
    if (points.size() < 5)
      return Circle();
    Eigen::MatrixXd a(points.size(), 3);
    Eigen::VectorXd b(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      a.row(k) << points[k].x, points[k].y, 1.0;
      b[k] = -(points[k].x * points[k].x + points[k].y * points[k].y);
    }
    const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
    const double cx = -x[0] / 2, cy = -x[1] / 2, r_sq = cx * cx + cy * cy - x[2];
    if (r_sq <= 0.0)
      return Circle();
    circle.center = cv::Point2f(static_cast<float>(cx), static_cast<float>(cy));
    circle.radius = static_cast<float>(std::sqrt(r_sq));
    const auto residual = [&](const cv::Point2f& p) { return std::abs(cv::norm(p - circle.center) - circle.radius); };
    std::sort(points.begin(), points.end(),
              [&](const cv::Point2f& p, const cv::Point2f& q) { return residual(p) < residual(q); });
    if (round == 0)
      points.resize(points.size() * 4 / 5);
    double sum = 0.0;
    for (const cv::Point2f& p : points)
      sum += std::pow(residual(p), 2);
    circle.rms = static_cast<float>(std::sqrt(sum / points.size()));
  }
  return circle;
}

/// A segment summarised for the part-merging rules: its surface, its height
/// (95th percentile above the surface), its footprint on the surface (convex
/// hull in the surface box frame) and its top edge (points near its height,
/// in the same frame; a container's rim).
struct Part
{
  int surface = -1;
  float top = 0.f;
  cv::Point2f centre;  ///< mean of the footprint points
  cv::Point pixel;     ///< mean image position
  std::vector<cv::Point2f> hull;
  std::vector<cv::Point2f> rim;
};

std::vector<cv::Point2f> unionHull(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b)
{
  std::vector<cv::Point2f> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::vector<cv::Point2f> hull;
  cv::convexHull(all, hull);
  return hull;
}

/// Where a surface is seen uncovered: cells of its box frame holding surface points.
class TableVisibility
{
public:
  static constexpr float kCell = 0.005f;  // m

  TableVisibility(const Surface& surface, float border) : surface_(surface)
  {
    origin_ = -0.5f * surface.box.dimensions.head<2>() - Eigen::Vector2f::Constant(border);
    const Eigen::Vector2f size = surface.box.dimensions.head<2>() + Eigen::Vector2f::Constant(2.f * border);
    seen_ = cv::Mat::zeros(static_cast<int>(size.y() / kCell) + 1, static_cast<int>(size.x() / kCell) + 1, CV_8U);
  }
  void add(const Eigen::Vector3f& p)
  {
    const cv::Point c = cell(toPlane(p));
    if (c.x >= 0 && c.y >= 0 && c.x < seen_.cols && c.y < seen_.rows)
      seen_.at<uchar>(c) = 1;
  }
  cv::Point2f toPlane(const Eigen::Vector3f& p) const
  {
    const Eigen::Vector3f q = surface_.box.axes.transpose() * (p - surface_.box.center);
    return cv::Point2f(q.x(), q.y());
  }
  /// Call once all points are added: far from the camera the points are
  /// sparser than the cells, so the gaps between seen cells are closed.
  void finish() { cv::dilate(seen_, seen_, cv::Mat()); }

  /// Fraction of the cells between two footprints (inside the hull of their
  /// union, outside both, shrunk by 1 cm) where the surface is seen; 0 if
  /// there is no such cell.
  double seenBetween(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) const
  {
    const std::vector<cv::Point> hull = cells(unionHull(a, b));
    const cv::Rect roi = cv::boundingRect(hull) & cv::Rect(0, 0, seen_.cols, seen_.rows);
    if (roi.empty())
      return 0.0;
    const cv::Point offset = -roi.tl();
    cv::Mat between = cv::Mat::zeros(roi.size(), CV_8U);
    cv::fillPoly(between, std::vector<std::vector<cv::Point>>{ hull }, cv::Scalar(1), cv::LINE_8, 0, offset);
    for (const std::vector<cv::Point2f>* part : { &a, &b })
      if (part->size() >= 3)
        cv::fillPoly(between, std::vector<std::vector<cv::Point>>{ cells(*part) }, cv::Scalar(0), cv::LINE_8, 0, offset);
    cv::erode(between, between, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    const double inside = cv::countNonZero(between);
    return inside > 0 ? cv::countNonZero(between & seen_(roi)) / inside : 0.0;
  }

private:
  cv::Point cell(const cv::Point2f& p) const
  {
    return cv::Point(static_cast<int>((p.x - origin_.x()) / kCell), static_cast<int>((p.y - origin_.y()) / kCell));
  }
  std::vector<cv::Point> cells(const std::vector<cv::Point2f>& polygon) const
  {
    std::vector<cv::Point> out;
    for (const cv::Point2f& p : polygon)
      out.push_back(cell(p));
    return out;
  }
  const Surface& surface_;
  Eigen::Vector2f origin_;
  cv::Mat seen_;
};

/// Pixel pairs along the image boundary of two segments: connected in 3D
/// (a crease: touching objects) or across a depth jump (an occlusion).
struct Boundary
{
  int linked = 0, jumps = 0;
};

/// Merges segments that are parts of one object; `linked(i, j)` tells
/// whether neighbouring pixels are connected in 3D. Segments too small to be
/// objects first join the segment they are most connected to.
template <class Linked>
void mergeParts(const ObjectSegmentationParams& params, const Cloud& cloud, const std::vector<Surface>& surfaces,
                const Eigen::Vector3f& viewpoint, const std::vector<int>& surface_of,
                const std::vector<int>& on_surface_of, const Linked& linked, std::vector<int>& segment_of,
                std::vector<std::vector<int>>& members)
{
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const int n = width * height;
  const int count = static_cast<int>(members.size());
  const float border = static_cast<float>(params.surface_border);

  // The surface counts as seen only away from objects (their lowest band is
  // within `border` of it too) and in large regions (not the inside bottom of
  // a bowl, which is as low as the surface).
  cv::Mat near_object(height, width, CV_8U);
  for (int i = 0; i < n; ++i)
    near_object.data[i] = surface_of[i] >= 0;
  cv::dilate(near_object, near_object, cv::Mat());
  cv::Mat on_surface(height, width, CV_8U);
  for (int i = 0; i < n; ++i)
    on_surface.data[i] = on_surface_of[i] >= 0 && !near_object.data[i];
  cv::Mat regions, stats, centroids;
  const int region_count = cv::connectedComponentsWithStats(on_surface, regions, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int r = 1; r < region_count; ++r)
    largest = std::max(largest, stats.at<int>(r, cv::CC_STAT_AREA));
  std::vector<TableVisibility> tables;
  for (const Surface& s : surfaces)
    tables.emplace_back(s, border);
  for (int i = 0; i < n; ++i)
    if (on_surface.data[i] && stats.at<int>(regions.at<int>(i), cv::CC_STAT_AREA) * 10 >= largest)
      tables[on_surface_of[i]].add(cloud[i].getVector3fMap());
  for (TableVisibility& table : tables)
    table.finish();

  const auto is_fragment = [&](int k) { return static_cast<int>(members[k].size()) < params.min_points; };
  // A dark container (few returns) may fall apart into pieces smaller than an
  // object; pieces of half that size may still join one by the rim rules.
  const auto is_rim_piece = [&](int k) { return 2 * static_cast<int>(members[k].size()) >= params.min_points; };
  std::vector<Part> parts(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
  {
    if (!is_rim_piece(k))
      continue;  // smaller fragments only join a neighbour, below
    Part& part = parts[k];
    std::vector<int> votes(surfaces.size(), 0);
    for (int i : members[k])
      ++votes[surface_of[i]];
    part.surface = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    const Surface& surface = surfaces[part.surface];
    std::vector<float> heights;
    std::vector<cv::Point2f> flat;
    for (int i : members[k])
    {
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      heights.push_back(surface.height(p));
      flat.push_back(tables[part.surface].toPlane(p));
    }
    std::vector<float> sorted(heights);
    const auto top = sorted.begin() + static_cast<std::ptrdiff_t>(0.95 * (sorted.size() - 1));
    std::nth_element(sorted.begin(), top, sorted.end());
    part.top = *top;
    cv::convexHull(flat, part.hull);
    part.centre = std::accumulate(flat.begin(), flat.end(), cv::Point2f()) / static_cast<float>(flat.size());
    double u = 0.0, v = 0.0;
    for (int i : members[k])
    {
      u += i % width;
      v += i / width;
    }
    part.pixel = cv::Point(static_cast<int>(u / members[k].size()), static_cast<int>(v / members[k].size()));
    const float rim_band = 0.5f * static_cast<float>(params.part_height_tolerance);
    const std::size_t stride = 1 + members[k].size() / 2000;  // enough points for a circle
    for (std::size_t j = 0; j < flat.size(); j += stride)
      if (std::abs(heights[j] - part.top) <= rim_band)
        part.rim.push_back(flat[j]);
  }

  // Boundary pixel pairs as sorted keys (segment pair, linked bit): cheaper
  // than a map insertion per pixel.
  std::vector<std::uint64_t> keys;
  for (int i = 0; i < n; ++i)
  {
    const int a = segment_of[i];
    if (a < 0)
      continue;
    for (int j : { (i + 1) % width != 0 ? i + 1 : -1, i + width < n ? i + width : -1 })
    {
      const int b = j >= 0 ? segment_of[j] : -1;
      if (b >= 0 && b != a)
        keys.push_back(static_cast<std::uint64_t>(std::min(a, b)) << 33 |
                       static_cast<std::uint64_t>(std::max(a, b)) << 1 | linked(i, j));
    }
  }
  std::sort(keys.begin(), keys.end());
  std::map<std::pair<int, int>, Boundary> boundaries;
  for (std::uint64_t key : keys)
  {
    Boundary& boundary = boundaries[{ static_cast<int>(key >> 33), static_cast<int>((key >> 1) & 0xffffffffu) }];
    ++((key & 1) ? boundary.linked : boundary.jumps);
  }

  // Fragments (fewer than min_points) join the part they are most connected to.
  std::vector<int> merged_into(static_cast<std::size_t>(count));
  std::iota(merged_into.begin(), merged_into.end(), 0);
  for (int k = 0; k < count; ++k)
  {
    if (!is_fragment(k))
      continue;
    int best = -1, best_links = 0;
    for (const auto& [pair, boundary] : boundaries)
    {
      const int other = pair.first == k ? pair.second : pair.second == k ? pair.first : -1;
      if (other >= 0 && !is_fragment(other) && boundary.linked > best_links)
      {
        best = other;
        best_links = boundary.linked;
      }
    }
    if (best >= 0)
      merged_into[k] = best;
  }

  // Parts of one object reach the same height on the same surface, and
  // either touch across an occlusion with their top edges on one circle (a
  // round container whose rim hides its inside), or have their top edges on
  // one circle around both (a dark container, whose inside and outside missing
  // returns may separate or join at a few pixels), or lie apart, sideways as seen
  // from the camera, with another segment between them in the image and the
  // surface between their footprints nowhere seen (an occluder cuts one object
  // in two). Neither holds for objects touching side by side (a crease between
  // them), one behind another (their tops are not one rim) or standing apart
  // (the surface is seen between them).
  // In the image, the pixels between two parts of one occluded object show
  // the occluder (another segment), not the surface.
  const auto occludedBetween = [&](int a, int b) {
    int occluder = 0, surface = 0;
    cv::LineIterator line(cv::Size(width, height), parts[a].pixel, parts[b].pixel);
    for (int k = 0; k < line.count; ++k, ++line)
    {
      const int i = line.pos().y * width + line.pos().x;
      if (segment_of[i] >= 0 && segment_of[i] != a && segment_of[i] != b)
        ++occluder;
      else if (segment_of[i] < 0 && on_surface_of[i] >= 0)
        ++surface;
    }
    return occluder > 0 && surface <= occluder / 10;
  };
  // The circle through the top edges of two parts (rms = max if none fits).
  const auto rimCircle = [&](int a, int b) {
    if (parts[a].rim.empty() || parts[b].rim.empty())
      return Circle();
    std::vector<cv::Point2f> rim(parts[a].rim);
    rim.insert(rim.end(), parts[b].rim.begin(), parts[b].rim.end());
    Circle circle = fitCircle(rim);
    if (circle.radius > params.part_max_rim_radius)
      circle.rms = std::numeric_limits<float>::max();
    return circle;
  };
  // Both parts' footprints centred inside one circle through their top edges
  // (only tried for footprints within 1 cm of each other: fits cost).
  const auto rimAround = [&](int a, int b) {
    const cv::Rect2f ra = cv::boundingRect(parts[a].hull), rb = cv::boundingRect(parts[b].hull);
    const float gap = 0.01f;
    if ((cv::Rect2f(ra.x - gap, ra.y - gap, ra.width + 2 * gap, ra.height + 2 * gap) & rb).empty())
      return false;
    const Circle circle = rimCircle(a, b);
    return circle.rms <= params.part_rim_residual && cv::norm(parts[a].centre - circle.center) < circle.radius &&
           cv::norm(parts[b].centre - circle.center) < circle.radius;
  };
  const auto same_object = [&](int a, int b) {
    const Part& pa = parts[a];
    const Part& pb = parts[b];
    if (is_fragment(a) || is_fragment(b))
      return pa.surface == pb.surface && std::abs(pa.top - pb.top) <= params.part_height_tolerance && rimAround(a, b);
    const auto it = boundaries.find(std::minmax(a, b));
    if (pa.surface != pb.surface || std::abs(pa.top - pb.top) > params.part_height_tolerance)
      return false;
    if (it == boundaries.end())
    {
      // A dark container's inside and outside may not touch in the image at
      // all: missing returns (no depth) separate them. Their top edges still
      // lie on one circle around both.
      if (rimAround(a, b))
        return true;
      // An occluder in front cuts an object sideways as seen from the camera
      // (more than 30 degrees off the viewing direction); seen from straight
      // above, any direction is sideways.
      const cv::Point2f apart = pb.centre - pa.centre;
      const cv::Point2f view = 0.5f * (pa.centre + pb.centre) - tables[pa.surface].toPlane(viewpoint);
      const bool sideways = std::abs(apart.cross(view)) >= 0.5 * cv::norm(apart) * cv::norm(view);
      return sideways && occludedBetween(a, b) &&
             tables[pa.surface].seenBetween(pa.hull, pb.hull) <= params.part_max_seen_surface;
    }
    if (it->second.jumps > it->second.linked && rimCircle(a, b).rms <= params.part_rim_residual)
      return true;
    // As many creases as jumps (a container split across its handle or a
    // dropout): still one object if one rim surrounds both parts.
    return rimAround(a, b);
  };
  const auto absorb = [&](int a, int b) {
    merged_into[b] = a;
    Part& pa = parts[a];
    const Part& pb = parts[b];
    pa.hull = unionHull(pa.hull, pb.hull);
    pa.centre = (pa.centre + pb.centre) * 0.5f;
    pa.pixel = (pa.pixel + pb.pixel) / 2;
    pa.top = std::max(pa.top, pb.top);
    pa.rim.insert(pa.rim.end(), pb.rim.begin(), pb.rim.end());
    // b's boundaries become a's.
    std::map<std::pair<int, int>, Boundary> updated;
    for (const auto& [pair, boundary] : boundaries)
    {
      const int x = pair.first == b ? a : pair.first, y = pair.second == b ? a : pair.second;
      if (x == y)
        continue;
      Boundary& u = updated[std::minmax(x, y)];
      u.linked += boundary.linked;
      u.jumps += boundary.jumps;
    }
    boundaries.swap(updated);
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        if (merged_into[a] == a && merged_into[b] == b && is_rim_piece(a) && is_rim_piece(b) && same_object(a, b))
        {
          absorb(a, b);
          changed = true;
        }
  }

  for (int k = 0; k < count; ++k)
  {
    int root = k;
    while (merged_into[root] != root)
      root = merged_into[root];
    if (root == k)
      continue;
    for (int i : members[k])
      segment_of[i] = root;
    const auto middle = members[root].insert(members[root].end(), members[k].begin(), members[k].end());
    std::inplace_merge(members[root].begin(), middle, members[root].end());  // indices stay sorted
    members[k].clear();
  }
}

}  // namespace

std::vector<Object> ObjectSegmentation::segment(const Cloud& cloud, const std::vector<Surface>& surfaces,
                                                const Eigen::Vector3f& viewpoint) const
{
  requireOrganized(cloud, "ObjectSegmentation", 1);
  const int width = static_cast<int>(cloud.width);
  const int height = static_cast<int>(cloud.height);
  const int n = width * height;
  const float border = static_cast<float>(params_.surface_border);
  const float max_height = static_cast<float>(params_.max_obj_height);
  const auto point = [&](int i) { return cloud[i].getVector3fMap(); };

  // 1. Candidates: the surface each point stands on (the nearest below it),
  // or -1; and the surface each point lies on (within the border), or -1.
  std::vector<int> surface_of(static_cast<std::size_t>(n), -1), on_surface_of(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
  {
    if (!isFinite(cloud[i]))
      continue;
    float best = max_height;
    for (std::size_t s = 0; s < surfaces.size(); ++s)
    {
      const float h = surfaces[s].height(point(i));
      if (std::abs(h) <= border && surfaces[s].above(point(i), 0.f))
        on_surface_of[i] = static_cast<int>(s);
      else if (h > border && h < best && surfaces[s].above(point(i), border))
      {
        best = h;
        surface_of[i] = static_cast<int>(s);
      }
    }
  }

  // 2. Grid radius outlier removal over the 5x5 neighbourhood; the same
  // neighbours smooth the inverse range used for the concavity test below.
  // Neighbourhoods and tolerances grow with the range, like the pixels' footprint.
  std::vector<uint8_t> keep(static_cast<std::size_t>(n), 0);
  std::vector<float> range(static_cast<std::size_t>(n), 0.f), inverse_range(static_cast<std::size_t>(n), 0.f);
  for (int i = 0; i < n; ++i)
    if (surface_of[i] >= 0)
      range[i] = (point(i) - viewpoint).norm();
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (surface_of[i] < 0)
        continue;
      const float radius = static_cast<float>(params_.radius_search) * range[i];
      const float radius_sq = radius * radius;
      int neighbours = 0;
      float sum = 1.f / range[i];
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du)
        {
          const int uu = u + du, vv = v + dv;
          if ((du || dv) && uu >= 0 && uu < width && vv >= 0 && vv < height)
          {
            const int j = vv * width + uu;
            if (surface_of[j] >= 0 && (point(j) - point(i)).squaredNorm() < radius_sq)
            {
              ++neighbours;
              sum += 1.f / range[j];
            }
          }
        }
      keep[i] = neighbours >= params_.min_neighbors;
      inverse_range[i] = sum / static_cast<float>(neighbours + 1);
    }

  // 3. Concave edges. For a plane, inverse range is (nearly) affine in the
  // pixel coordinates, so the second difference of 1/r over a chord measures
  // how far the middle point lies behind (concave) or in front of (convex)
  // the chord. Chord ends must be candidates on the same surface patch.
  const float focal = estimateFocalLength(cloud, viewpoint);
  std::vector<uint8_t> edge(static_cast<std::size_t>(n), 0);
  if (params_.split_concave)
  {
    const int du[4] = { 1, 0, 1, 1 }, dv[4] = { 0, 1, 1, -1 };
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
      {
        const int i = v * width + u;
        if (!keep[i])
          continue;
        const float r = range[i];
        const int k = std::max(2, static_cast<int>(std::lround(params_.concavity_scale * focal / r)));
        // Depth noise grows with the range: beyond 1 m the threshold grows with it.
        const float threshold = static_cast<float>(params_.concavity_threshold) * std::max(1.f, r);
        // Chord ends farther than this lie across a depth jump, not on the surface.
        const float max_gap_sq = std::pow(6.f * k * r / focal, 2.f);
        for (int d = 0; d < 4 && !edge[i]; ++d)
        {
          const int u0 = u - k * du[d], v0 = v - k * dv[d], u1 = u + k * du[d], v1 = v + k * dv[d];
          if (u0 < 0 || u1 < 0 || u0 >= width || u1 >= width || v0 < 0 || v1 < 0 || v0 >= height || v1 >= height)
            continue;
          const int a = v0 * width + u0, b = v1 * width + u1;
          if (!keep[a] || !keep[b] || (point(a) - point(i)).squaredNorm() > max_gap_sq ||
              (point(b) - point(i)).squaredNorm() > max_gap_sq)
            continue;
          const float behind = (0.5f * (inverse_range[a] + inverse_range[b]) - inverse_range[i]) * r * r;
          edge[i] = behind > threshold;
        }
      }
  }

  // 4. Connected components of the non-edge candidates, range-dependent tolerance.
  const auto linked = [&](int i, int j) {
    if (!keep[j])
      return false;
    const float tol = static_cast<float>(params_.distance_tol) * range[i];
    return (point(j) - point(i)).squaredNorm() < tol * tol;
  };
  UnionFind components(n);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const int i = v * width + u;
      if (!keep[i] || edge[i])
        continue;
      if (u + 1 < width && !edge[i + 1] && linked(i, i + 1))
        components.unite(i, i + 1);
      if (v + 1 < height && !edge[i + width] && linked(i, i + width))
        components.unite(i, i + width);
    }
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  std::deque<int> frontier;
  for (int i = 0; i < n; ++i)
    if (keep[i] && !edge[i])
    {
      label[i] = components.find(i);
      frontier.push_back(i);
    }

  // 5. Edge pixels join the component that reaches them first (breadth-first
  // from every component at once: the nearest one along the surface).
  while (!frontier.empty())
  {
    const int i = frontier.front();
    frontier.pop_front();
    const int u = i % width, v = i / width;
    const int neighbours[4] = { u > 0 ? i - 1 : -1, u + 1 < width ? i + 1 : -1, v > 0 ? i - width : -1,
                                v + 1 < height ? i + width : -1 };
    for (int j : neighbours)
      if (j >= 0 && edge[j] && label[j] < 0 && linked(i, j))
      {
        label[j] = label[i];
        frontier.push_back(j);
      }
  }

  // 6. Segments from the components.
  std::vector<int> segment_of(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<int>> members;
  {
    std::vector<int> id_of_root(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
    {
      if (label[i] < 0)
        continue;
      int& id = id_of_root[label[i]];
      if (id < 0)
      {
        id = static_cast<int>(members.size());
        members.emplace_back();
      }
      segment_of[i] = id;
      members[id].push_back(i);
    }
  }
  if (params_.merge_parts)
    mergeParts(params_, cloud, surfaces, viewpoint, surface_of, on_surface_of, linked, segment_of, members);

  // Whether an object's bottom is hidden behind a nearer occluder: the pixels
  // below its lowest points (in the image; within kBottomBand of the lowest,
  // as an occluder's top edge is rarely level) show something closer to the
  // camera, not what lies behind the object or a support it stands on.
  const auto bottom_hidden = [&](int id, const std::vector<int>& indices, const Surface& surface, float bottom) {
    int hidden = 0, seen = 0;
    for (int i : indices)
    {
      const float height_i = surface.height(point(i));
      if (height_i > bottom + kBottomBand)
        continue;
      const int u = i % width, v = i / width;
      const float r = (point(i) - viewpoint).norm();
      const float jump = kOccluderJump * r;
      for (int j : { u > 0 ? i - 1 : -1, u + 1 < width ? i + 1 : -1, v > 0 ? i - width : -1, v + 1 < height ? i + width : -1 })
      {
        if (j < 0 || segment_of[j] == id || !isFinite(cloud[j]))
          continue;
        // Only the neighbours below it (their ray at the same range passes
        // lower), not those beside the object.
        const float rj = (point(j) - viewpoint).norm();
        const Eigen::Vector3f beyond = viewpoint + (point(j) - viewpoint) * (r / rj);
        if (surface.height(beyond) > height_i - 0.3f * r / focal)
          continue;
        // Nearer: an occluder. Farther: what lies behind the object's bottom
        // edge is seen. As far: another object it stands on, or its own
        // flying and outlier pixels (no evidence either way).
        if (rj < r - jump)
          ++hidden;
        else if (rj > r + jump || segment_of[j] >= 0)
          ++seen;
      }
    }
    return hidden > seen;
  };

  std::vector<Object> objects;
  for (int id = 0; id < static_cast<int>(members.size()); ++id)
  {
    std::vector<int>& indices = members[id];
    const int count = static_cast<int>(indices.size());
    if (count < params_.min_points || count > params_.max_points)
      continue;
    Object object;
    std::vector<int> votes(surfaces.size(), 0);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : indices)
    {
      ++votes[surface_of[i]];
      sum += point(i).cast<double>();
    }
    object.surface_index = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    object.centroid = (sum / count).cast<float>();
    const Surface& surface = surfaces[object.surface_index];
    object.box = fitBox(cloud, indices, surface.normal());
    {
      // The highest point overshoots the top by the depth noise; the top face
      // is where the points near the highest one are, on average.
      std::vector<float> heights;
      heights.reserve(indices.size());
      for (int i : indices)
        heights.push_back(surface.height(point(i)));
      const float highest = *std::max_element(heights.begin(), heights.end());
      const auto end = std::partition(heights.begin(), heights.end(), [&](float h) { return h >= highest - kTopBand; });
      const auto middle = heights.begin() + (end - heights.begin()) / 2;
      std::nth_element(heights.begin(), middle, end);
      const float overshoot = highest - *middle;
      object.box.center -= 0.5f * overshoot * surface.normal();
      object.box.dimensions.z() -= overshoot;
    }
    // The lowest band is cut off as surface: an object reaching down to it
    // stands on the surface, so its box does too. So does an object whose
    // lower part an occluder in front hides: the box of its visible part alone
    // would float above the surface.
    const float bottom = surface.height(object.box.center) - 0.5f * object.box.dimensions.z();
    if (bottom < 2.f * border || bottom_hidden(id, indices, surface, bottom))
    {
      object.box.center -= 0.5f * bottom * surface.normal();
      object.box.dimensions.z() += bottom;
    }
    object.indices = std::move(indices);
    objects.push_back(std::move(object));
  }
  return objects;
}

}  // namespace kitchen_perception

