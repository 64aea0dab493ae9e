// Step 5 of the object segmentation: segments that are parts of one object
// merged (a round container's inside and outside, an object cut by an occluder).
#include "kitchen_perception/segmentation_steps.h"

#include <kitchen_diagnostics/statistics.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace kitchen_perception
{
namespace segmentation_steps
{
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

std::vector<cv::Point2f> unionHull(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b)
{
  std::vector<cv::Point2f> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::vector<cv::Point2f> hull;
  cv::convexHull(all, hull);
  return hull;
}

SurfaceVisibility::SurfaceVisibility(const Surface& surface, float border) : box_(surface.box)
{
  origin_ = -0.5f * surface.box.dimensions.head<2>() - Eigen::Vector2f::Constant(border);
  const Eigen::Vector2f size = surface.box.dimensions.head<2>() + Eigen::Vector2f::Constant(2.f * border);
  seen_ = cv::Mat::zeros(static_cast<int>(size.y() / kCell) + 1, static_cast<int>(size.x() / kCell) + 1, CV_8U);
}

void SurfaceVisibility::add(const Eigen::Vector3f& p)
{
  const cv::Point c = cell(toPlane(p));
  if (c.x >= 0 && c.y >= 0 && c.x < seen_.cols && c.y < seen_.rows)
    seen_.at<uchar>(c) = 1;
}

cv::Point2f SurfaceVisibility::toPlane(const Eigen::Vector3f& p) const
{
  const Eigen::Vector3f q = box_.axes.transpose() * (p - box_.center);
  return cv::Point2f(q.x(), q.y());
}

void SurfaceVisibility::finish()
{
  cv::dilate(seen_, seen_, cv::Mat());
}

double SurfaceVisibility::seenBetween(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) const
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

cv::Point SurfaceVisibility::cell(const cv::Point2f& p) const
{
  return cv::Point(static_cast<int>((p.x - origin_.x()) / kCell), static_cast<int>((p.y - origin_.y()) / kCell));
}

std::vector<cv::Point> SurfaceVisibility::cells(const std::vector<cv::Point2f>& polygon) const
{
  std::vector<cv::Point> out;
  for (const cv::Point2f& p : polygon)
    out.push_back(cell(p));
  return out;
}

std::vector<SurfaceVisibility> seenSurfaces(int width, int height, const Cloud& cloud,
                                            const std::vector<Surface>& surfaces, const SurfaceOfPixel& surface_of,
                                            float border)
{
  const int n = width * height;
  cv::Mat near_object(height, width, CV_8U);
  for (int i = 0; i < n; ++i)
    near_object.data[i] = surface_of.stands_on[i] >= 0;
  cv::dilate(near_object, near_object, cv::Mat());
  cv::Mat on_surface(height, width, CV_8U);
  for (int i = 0; i < n; ++i)
    on_surface.data[i] = surface_of.lies_on[i] >= 0 && !near_object.data[i];
  cv::Mat regions, stats, centroids;
  const int region_count = cv::connectedComponentsWithStats(on_surface, regions, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int r = 1; r < region_count; ++r)
    largest = std::max(largest, stats.at<int>(r, cv::CC_STAT_AREA));
  std::vector<SurfaceVisibility> visibility;
  for (const Surface& s : surfaces)
    visibility.emplace_back(s, border);
  for (int i = 0; i < n; ++i)
    if (on_surface.data[i] && stats.at<int>(regions.at<int>(i), cv::CC_STAT_AREA) * 10 >= largest)
      visibility[surface_of.lies_on[i]].add(cloud[i].getVector3fMap());
  for (SurfaceVisibility& v : visibility)
    v.finish();
  return visibility;
}

namespace
{
/// The Part of a segment large enough to be a rim piece.
Part describeRimPiece(int width, const Cloud& cloud, const std::vector<Surface>& surfaces,
                      const std::vector<SurfaceVisibility>& visibility, const std::vector<int>& stands_on,
                      const std::vector<int>& members, const ObjectSegmentationParams& params)
{
  Part part;
  part.points = static_cast<int>(members.size());
  part.surface = mostStoodOn(stands_on, members, surfaces.size());
  const Surface& surface = surfaces[part.surface];
  std::vector<float> heights;
  std::vector<cv::Point2f> flat;
  for (int i : members)
  {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    heights.push_back(surface.height(p));
    flat.push_back(visibility[part.surface].toPlane(p));
  }
  part.top = static_cast<float>(kitchen_diagnostics::percentile(heights, 0.95));
  cv::convexHull(flat, part.hull);
  part.centre = std::accumulate(flat.begin(), flat.end(), cv::Point2f()) / static_cast<float>(flat.size());
  double u = 0.0, v = 0.0;
  for (int i : members)
  {
    u += i % width;
    v += i / width;
  }
  part.pixel = cv::Point(static_cast<int>(u / members.size()), static_cast<int>(v / members.size()));
  const float rim_band = 0.5f * static_cast<float>(params.part_height_tolerance);
  const std::size_t stride = 1 + members.size() / 2000;  // enough points for a circle
  for (std::size_t j = 0; j < flat.size(); j += stride)
    if (std::abs(heights[j] - part.top) <= rim_band)
      part.rim.push_back(flat[j]);
  return part;
}
}  // namespace

std::vector<Part> describeParts(int width, const Cloud& cloud, const std::vector<Surface>& surfaces,
                                const std::vector<SurfaceVisibility>& visibility, const std::vector<int>& stands_on,
                                const Segments& segments, const ObjectSegmentationParams& params)
{
  std::vector<Part> parts(segments.members.size());
  for (std::size_t k = 0; k < parts.size(); ++k)
  {
    const std::vector<int>& members = segments.members[k];
    if (2 * static_cast<int>(members.size()) >= params.min_points)
      parts[k] = describeRimPiece(width, cloud, surfaces, visibility, stands_on, members, params);
    else
      parts[k].points = static_cast<int>(members.size());  // smaller fragments only join a neighbour
  }
  return parts;
}

Boundaries segmentBoundaries(int width, const std::vector<int>& segment_of, const PixelLinks& linked)
{
  // Boundary pixel pairs as sorted keys (segment pair, linked bit): cheaper
  // than a map insertion per pixel.
  const int n = static_cast<int>(segment_of.size());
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
  Boundaries boundaries;
  for (std::uint64_t key : keys)
  {
    Boundary& boundary = boundaries[{ static_cast<int>(key >> 33), static_cast<int>((key >> 1) & 0xffffffffu) }];
    ++((key & 1) ? boundary.linked : boundary.jumps);
  }
  return boundaries;
}

std::vector<int> attachFragments(const std::vector<Part>& parts, const Boundaries& boundaries, int min_points)
{
  const auto is_fragment = [&](int k) { return parts[k].points < min_points; };
  std::vector<int> merged_into(parts.size());
  std::iota(merged_into.begin(), merged_into.end(), 0);
  for (int k = 0; k < static_cast<int>(parts.size()); ++k)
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
  return merged_into;
}

Circle rimCircle(const Part& a, const Part& b, double max_radius)
{
  if (a.rim.empty() || b.rim.empty())
    return Circle();
  std::vector<cv::Point2f> rim(a.rim);
  rim.insert(rim.end(), b.rim.begin(), b.rim.end());
  Circle circle = fitCircle(rim);
  if (circle.radius > max_radius)
    circle.rms = std::numeric_limits<float>::max();
  return circle;
}

bool rimAround(const Part& a, const Part& b, const ObjectSegmentationParams& params)
{
  // cv::boundingRect rounds the rectangles out to whole metres, so this gate
  // rarely skips a fit; exact rectangles change results (PCL's
  // milk_cartoon_all_small_clorox.pcd gains an object), so it stays as it is.
  const cv::Rect2f ra = cv::boundingRect(a.hull), rb = cv::boundingRect(b.hull);
  const float gap = 0.01f;
  if ((cv::Rect2f(ra.x - gap, ra.y - gap, ra.width + 2 * gap, ra.height + 2 * gap) & rb).empty())
    return false;
  const Circle circle = rimCircle(a, b, params.part_max_rim_radius);
  return circle.rms <= params.part_rim_residual && cv::norm(a.centre - circle.center) < circle.radius &&
         cv::norm(b.centre - circle.center) < circle.radius;
}

bool occludedBetween(int width, int height, const Part& a, const Part& b, int a_id, int b_id,
                     const std::vector<int>& segment_of, const std::vector<int>& lies_on)
{
  int occluder = 0, surface = 0;
  cv::LineIterator line(cv::Size(width, height), a.pixel, b.pixel);
  for (int k = 0; k < line.count; ++k, ++line)
  {
    const int i = line.pos().y * width + line.pos().x;
    if (segment_of[i] >= 0 && segment_of[i] != a_id && segment_of[i] != b_id)
      ++occluder;
    else if (segment_of[i] < 0 && lies_on[i] >= 0)
      ++surface;
  }
  return occluder > 0 && surface <= occluder / 10;
}

PartMerger::PartMerger(const ObjectSegmentationParams& params, const Scene& scene, std::vector<Part> parts,
                       Boundaries boundaries)
  : params_(params), scene_(scene), parts_(std::move(parts)), boundaries_(std::move(boundaries))
{
}

bool PartMerger::sameObject(int a, int b) const
{
  const Part& pa = parts_[a];
  const Part& pb = parts_[b];
  if (pa.surface != pb.surface || std::abs(pa.top - pb.top) > params_.part_height_tolerance)
    return false;
  if (isFragment(a) || isFragment(b))
    return rimAround(pa, pb, params_);
  const auto it = boundaries_.find(std::minmax(a, b));
  // A dark container's inside and outside may not touch in the image at all:
  // missing returns (no depth) separate them. Their top edges still lie on
  // one circle around both.
  if (it == boundaries_.end())
    return rimAround(pa, pb, params_) || apartButOccluded(a, b);
  if (it->second.jumps > it->second.linked &&
      rimCircle(pa, pb, params_.part_max_rim_radius).rms <= params_.part_rim_residual)
    return true;
  // As many creases as jumps (a container split across its handle or a
  // dropout): still one object if one rim surrounds both parts.
  return rimAround(pa, pb, params_);
}

bool PartMerger::apartButOccluded(int a, int b) const
{
  // An occluder in front cuts an object sideways as seen from the camera
  // (more than 30 degrees off the viewing direction); seen from straight
  // above, any direction is sideways.
  const Part& pa = parts_[a];
  const Part& pb = parts_[b];
  const SurfaceVisibility& surface = scene_.visibility[pa.surface];
  const cv::Point2f apart = pb.centre - pa.centre;
  const cv::Point2f view = 0.5f * (pa.centre + pb.centre) - surface.toPlane(scene_.viewpoint);
  const bool sideways = std::abs(apart.cross(view)) >= 0.5 * cv::norm(apart) * cv::norm(view);
  return sideways && occludedBetween(scene_.width, scene_.height, pa, pb, a, b, scene_.segment_of, scene_.lies_on) &&
         surface.seenBetween(pa.hull, pb.hull) <= params_.part_max_seen_surface;
}

void PartMerger::absorb(int a, int b, std::vector<int>& merged_into)
{
  merged_into[b] = a;
  Part& pa = parts_[a];
  const Part& pb = parts_[b];
  pa.hull = unionHull(pa.hull, pb.hull);
  pa.centre = (pa.centre + pb.centre) * 0.5f;
  pa.pixel = (pa.pixel + pb.pixel) / 2;
  pa.top = std::max(pa.top, pb.top);
  pa.rim.insert(pa.rim.end(), pb.rim.begin(), pb.rim.end());
  // b's boundaries become a's.
  Boundaries updated;
  for (const auto& [pair, boundary] : boundaries_)
  {
    const int x = pair.first == b ? a : pair.first, y = pair.second == b ? a : pair.second;
    if (x == y)
      continue;
    Boundary& u = updated[std::minmax(x, y)];
    u.linked += boundary.linked;
    u.jumps += boundary.jumps;
  }
  boundaries_.swap(updated);
}

void PartMerger::mergeAll(std::vector<int>& merged_into)
{
  const int count = static_cast<int>(parts_.size());
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        if (merged_into[a] == a && merged_into[b] == b && isRimPiece(a) && isRimPiece(b) && sameObject(a, b))
        {
          absorb(a, b, merged_into);
          changed = true;
        }
  }
}

void applyMerges(const std::vector<int>& merged_into, Segments& segments)
{
  for (int k = 0; k < static_cast<int>(merged_into.size()); ++k)
  {
    int root = k;
    while (merged_into[root] != root)
      root = merged_into[root];
    if (root == k)
      continue;
    std::vector<int>& into = segments.members[root];
    for (int i : segments.members[k])
      segments.segment_of[i] = root;
    const auto middle = into.insert(into.end(), segments.members[k].begin(), segments.members[k].end());
    std::inplace_merge(into.begin(), middle, into.end());  // indices stay sorted
    segments.members[k].clear();
  }
}

void mergeParts(const ObjectSegmentationParams& params, const Cloud& cloud, const std::vector<Surface>& surfaces,
                const Eigen::Vector3f& viewpoint, const SurfaceOfPixel& surface_of, const PixelLinks& linked,
                Segments& segments)
{
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const std::vector<SurfaceVisibility> visibility =
      seenSurfaces(width, height, cloud, surfaces, surface_of, static_cast<float>(params.surface_border));
  std::vector<Part> parts =
      describeParts(width, cloud, surfaces, visibility, surface_of.stands_on, segments, params);
  Boundaries boundaries = segmentBoundaries(width, segments.segment_of, linked);
  std::vector<int> merged_into = attachFragments(parts, boundaries, params.min_points);
  const PartMerger::Scene scene{ width, height, segments.segment_of, surface_of.lies_on, visibility, viewpoint };
  PartMerger(params, scene, std::move(parts), std::move(boundaries)).mergeAll(merged_into);
  applyMerges(merged_into, segments);
}

}  // namespace segmentation_steps
}  // namespace kitchen_perception
