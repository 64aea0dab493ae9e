// The object overlay of any cloud: an organized one as it is, an unorganized
// one on the pixel grid of the camera it is projected through.
#pragma once

#include "kitchen_perception/object_segmentation.h"

#include <opencv2/core.hpp>

namespace kitchen_perception
{
namespace tools
{
/// overlayObjects of an organized cloud; an unorganized one as a camera at
/// viewpointOf sees it (the nearest point on each pixel; z up for a world frame),
/// enlarged by a whole factor (to about 360 rows) when its grid has fewer.
cv::Mat overlayAnyCloud(const Cloud& cloud, const std::vector<Object>& objects);

}  // namespace tools
}  // namespace kitchen_perception
