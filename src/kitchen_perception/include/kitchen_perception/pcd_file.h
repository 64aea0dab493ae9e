// Reading PCD files (ground-truth clouds, recorded scenes) with one-line errors.
#pragma once

#include "kitchen_perception/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kitchen_perception
{
/// Loads a PCD file with float32 x y z (and rgb/rgba, float32 or uint32, if present);
/// `labels` receives the uint32 `label` field when asked for and present (else it stays
/// empty). Throws InputError "<path>: <problem>" for a missing, empty, truncated or
/// unparsable file, data holding fewer points than the header says, a cloud without points,
/// and x y z, rgb, rgba or label of another type or count (PCL would silently leave such a
/// field at 0).
Cloud::Ptr loadPcd(const std::string& path, std::vector<std::uint32_t>* labels = nullptr);

}  // namespace kitchen_perception
