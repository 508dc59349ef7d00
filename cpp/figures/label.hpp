#pragma once
// A line of text as a picture: the captions of the add-on's contact sheet,
// drawn here because the core already draws text (cairo) and Blender's Python
// has no text rasteriser that works without a GPU.
#include <string>

#include "figures/picture.hpp"

namespace dancevo::figures {

// White sans-serif text on near-black, vertically centred, cut at the right
// edge if too long. Throws std::invalid_argument for a size under 1 pixel.
Picture draw_label(const std::string& text, int width, int height);

}  // namespace dancevo::figures
