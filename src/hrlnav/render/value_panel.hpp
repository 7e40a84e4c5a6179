#pragma once
// A live bar chart beside an animation frame: the agent's explanation (e.g. the
// skill vector the hierarchical agent chose at this step), one bar per value.
#include <string>
#include <vector>

#include "hrlnav/render/image.hpp"

namespace hrlnav {

/// `frame` with a panel of width `panel_px` on its right: `title`, then one
/// labelled horizontal bar per value on a shared axis [0, max_value].
Image with_value_panel(const Image& frame, const std::string& title, const std::vector<std::string>& names,
                       const std::vector<double>& values, double max_value, int panel_px = 280);

}  // namespace hrlnav
