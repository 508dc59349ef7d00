#pragma once
// Private to cpp/figures: a cairo image surface and its context, owned, and the
// conversion of what was drawn into a Picture.
#include <cairo.h>

#include <memory>

#include "figures/picture.hpp"

namespace dancevo::figures {

struct Canvas {
  using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
  using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

  // An opaque (RGB24) canvas; throws std::runtime_error if cairo cannot make it.
  Canvas(int width, int height);

  cairo_t* cr() const { return context.get(); }
  Picture picture() const;

  Surface surface;
  Context context;
};

}  // namespace dancevo::figures
