#include "kitchen_recognition/object_view.h"

#include <Eigen/Eigenvalues>

#include <climits>
#include <cmath>
#include <string>

namespace kitchen_recognition
{
Shape shapeFromName(const std::string& name)
{
  if (name == "cube")  // the thesis's word
    return Shape::kBox;
  return valueNamed(name, kShapeNames).value_or(Shape::kUnknown);
}

namespace
{
/// A point kept by gridNeighbourhoods and its normal.
struct Surfel
{
  int pixel;
  Eigen::Vector3f normal;
};

/// One pass over the object's pixels on the organized grid (no kd-tree): a
/// pixel with fewer than `min_grid_neighbours` object pixels of its 5 x 5
/// window closer than `neighbour_radius` x range is a flying pixel and
/// dropped; the others get the normal of the plane through that
/// neighbourhood (smallest principal axis), turned towards the viewpoint.
std::vector<Surfel> gridNeighbourhoods(const Cloud& cloud, const std::vector<int>& pixels,
                                       const Eigen::Vector3f& viewpoint, const ObjectViewParams& params)
{
  std::vector<Surfel> surfels;
  if (pixels.empty())
    return surfels;
  const int width = int(cloud.width);
  int row0 = INT_MAX, row1 = 0, col0 = INT_MAX, col1 = 0;
  for (int p : pixels)
  {
    row0 = std::min(row0, p / width);
    row1 = std::max(row1, p / width);
    col0 = std::min(col0, p % width);
    col1 = std::max(col1, p % width);
  }
  // Object membership over the object's bounding rectangle, with a margin for the window.
  const int w = col1 - col0 + 5, h = row1 - row0 + 5;
  std::vector<char> inside(std::size_t(w) * h, 0);
  for (int p : pixels)
    inside[std::size_t(p / width - row0 + 2) * w + (p % width - col0 + 2)] = 1;
  surfels.reserve(pixels.size());
  for (int pixel : pixels)
  {
    const int row = pixel / width, col = pixel % width;
    const Eigen::Vector3f p = cloud[pixel].getVector3fMap();
    const float radius = float(params.neighbour_radius) * (p - viewpoint).norm();
    // Offsets from p: float sums of squared absolute coordinates (~4 m^2)
    // would lose the millimetre detail.
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    Eigen::Matrix3f sum_sq = Eigen::Matrix3f::Zero();
    int neighbours = 0;
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc)
      {
        if ((!dr && !dc) || !inside[std::size_t(row + dr - row0 + 2) * w + (col + dc - col0 + 2)])
          continue;
        const Eigen::Vector3f d = cloud(col + dc, row + dr).getVector3fMap() - p;
        if (d.norm() >= radius)
          continue;
        sum += d;
        sum_sq += d * d.transpose();
        ++neighbours;
      }
    if (neighbours < std::max(params.min_grid_neighbours, 2))  // a plane needs three points
      continue;
    const float n = float(neighbours + 1);
    const Eigen::Vector3f mean = sum / n;
    const Eigen::Matrix3f covariance = sum_sq / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver;
    solver.computeDirect(covariance);
    Eigen::Vector3f normal = solver.eigenvectors().col(0);
    if (normal.dot(viewpoint - p) < 0)
      normal = -normal;
    surfels.push_back({ pixel, normal });
  }
  return surfels;
}
}  // namespace

ObjectView::ObjectView(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& up,
                       const Eigen::Vector3f& viewpoint, const ObjectViewParams& params)
{
  if (cloud.height < 2 || cloud.width < 2 || cloud.size() != std::size_t(cloud.width) * cloud.height)
    throw InputError("object recognition needs an organized cloud (got " + std::to_string(cloud.width) + " x " +
                     std::to_string(cloud.height) + ", " + std::to_string(cloud.size()) + " points)");
  if (!up.allFinite() || up.norm() < 1e-6f)
    throw InputError("object recognition: the up vector must be finite and non-zero");
  if (!viewpoint.allFinite())
    throw InputError("object recognition: the viewpoint must be finite");
  up_ = up.normalized();

  std::vector<int> finite;
  finite.reserve(indices.size());
  for (int index : indices)
  {
    if (index < 0 || std::size_t(index) >= cloud.size())
      throw InputError("object recognition: index " + std::to_string(index) + " outside the " +
                       std::to_string(cloud.width) + " x " + std::to_string(cloud.height) + " cloud");
    const PointT& p = cloud[index];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      finite.push_back(index);
  }
  const std::vector<Surfel> surfels = gridNeighbourhoods(cloud, finite, viewpoint, params);
  if (int(surfels.size()) < params.min_points)
    throw InputError("object recognition: the object has " + std::to_string(surfels.size()) + " usable points (" +
                     std::to_string(finite.size()) + " finite, " + std::to_string(indices.size()) +
                     " indices), at least " + std::to_string(params.min_points) + " are needed");
  std::vector<cv::Vec3b> colours;
  colours.reserve(surfels.size());
  points_.reserve(surfels.size());
  normals_.reserve(surfels.size());
  for (const Surfel& s : surfels)
  {
    const PointT& p = cloud[s.pixel];
    points_.emplace_back(p.x, p.y, p.z);
    normals_.push_back(s.normal);
    colours.emplace_back(p.b, p.g, p.r);
  }
  bgr_ = cv::Mat(colours, true);

  centroid_ = Eigen::Vector3f::Zero();
  for (const auto& p : points_)
    centroid_ += p;
  centroid_ /= float(points_.size());
  Eigen::Vector3f towards = viewpoint - centroid_;
  towards -= towards.dot(up_) * up_;
  if (towards.norm() < 1e-6f)  // camera straight above: any horizontal axis will do
    towards = up_.unitOrthogonal();
  towards_camera_ = towards.normalized();
}

}  // namespace kitchen_recognition
