#include "figures/picture.hpp"

#include <cairo.h>

#include <cstring>
#include <stdexcept>

#include "figures/cairo_canvas.hpp"

namespace dancevo::figures {

namespace {

// cairo stores a pixel as one native-endian 32-bit word, 0xAARRGGBB (alpha
// premultiplied): the same for ARGB32 and, with alpha ignored, RGB24.
std::uint32_t word_of(const unsigned char* row, int x) {
  std::uint32_t word = 0;
  std::memcpy(&word, row + 4 * x, sizeof word);
  return word;
}

}  // namespace

Canvas::Canvas(int width, int height)
    : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height),
              &cairo_surface_destroy),
      context(cairo_create(surface.get()), &cairo_destroy) {
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS ||
      cairo_status(context.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot make a " + std::to_string(width) + " x " +
                             std::to_string(height) + " picture");
}

Picture Canvas::picture() const {
  cairo_surface_flush(surface.get());
  Picture out;
  out.width = cairo_image_surface_get_width(surface.get());
  out.height = cairo_image_surface_get_height(surface.get());
  out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  std::uint8_t* pixel = out.rgba.data();
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x, pixel += 4) {
      const std::uint32_t word = word_of(data + static_cast<std::ptrdiff_t>(y) * stride, x);
      pixel[0] = static_cast<std::uint8_t>(word >> 16);
      pixel[1] = static_cast<std::uint8_t>(word >> 8);
      pixel[2] = static_cast<std::uint8_t>(word);
      pixel[3] = 255;  // the canvases are opaque
    }
  return out;
}

std::string encode_png(const Picture& picture) {
  // The pixels are read by position: a picture whose size disagrees with its
  // pixels would read past them.
  const bool sized = picture.width >= 1 && picture.height >= 1 && picture.width <= 32767 &&
                     picture.height <= 32767 &&
                     picture.rgba.size() == static_cast<std::size_t>(picture.width) *
                                                static_cast<std::size_t>(picture.height) * 4;
  if (!sized)
    throw std::invalid_argument("a picture of " + std::to_string(picture.width) + " x " +
                                std::to_string(picture.height) + " pixels with " +
                                std::to_string(picture.rgba.size()) +
                                " bytes: sizes must be 1 to 32767 and 4 bytes a pixel");
  Canvas::Surface surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, picture.width, picture.height),
      &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot make a picture to encode");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::uint8_t* pixel = picture.rgba.data();
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x, pixel += 4) {
      const std::uint32_t a = pixel[3];
      const auto premultiplied = [a](std::uint32_t c) { return (c * a + 127) / 255; };
      const std::uint32_t word = a << 24 | premultiplied(pixel[0]) << 16 |
                                 premultiplied(pixel[1]) << 8 | premultiplied(pixel[2]);
      std::memcpy(data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, &word, sizeof word);
    }
  cairo_surface_mark_dirty(surface.get());
  std::string bytes;
  const auto sink = [](void* closure, const unsigned char* chunk, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(chunk), length);
    return CAIRO_STATUS_SUCCESS;
  };
  if (cairo_surface_write_to_png_stream(surface.get(), sink, &bytes) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot encode the picture as PNG");
  return bytes;
}

}  // namespace dancevo::figures
