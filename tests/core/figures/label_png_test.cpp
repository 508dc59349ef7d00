#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "figure_checks.hpp"
#include "figures/label.hpp"
#include "figures/picture.hpp"

namespace dancevo::figures {
namespace {

using testing::expect_error;

// A pixel's red, green, blue and alpha.
std::uint32_t pixel(const Picture& p, int x, int y) {
  const std::uint8_t* at = p.rgba.data() + 4 * (static_cast<std::size_t>(y) * p.width + x);
  return std::uint32_t{at[0]} << 24 | std::uint32_t{at[1]} << 16 | std::uint32_t{at[2]} << 8 |
         at[3];
}

std::size_t bright_pixels(const Picture& p) {
  std::size_t bright = 0;
  for (std::size_t i = 0; i < p.rgba.size(); i += 4) bright += p.rgba[i] > 200;
  return bright;
}

TEST(FigureLabel, DrawsWhiteTextOnNearBlackAtTheSizeAsked) {
  const Picture label = draw_label("Dancer 3 at 12.5 s", 320, 40);
  EXPECT_EQ(label.width, 320);
  EXPECT_EQ(label.height, 40);
  ASSERT_EQ(label.rgba.size(), 320u * 40u * 4u);
  EXPECT_EQ(pixel(label, 319, 0), pixel(label, 0, 39)) << "the background is one colour";
  EXPECT_LT(label.rgba[0], 40) << "near-black background";
  EXPECT_GT(bright_pixels(label), 100u) << "the text is drawn";
  EXPECT_EQ(bright_pixels(draw_label("", 320, 40)), 0u);
  // More text, more ink; text too long for the strip is cut, not refused.
  EXPECT_GT(bright_pixels(label), bright_pixels(draw_label("Dancer 3", 320, 40)));
  EXPECT_NO_THROW(draw_label(std::string(500, 'W'), 64, 16));
}

TEST(FigureLabel, RefusesASizeOutsideOneTo16384) {
  for (const auto& [width, height] : {std::pair{0, 40}, std::pair{320, 0}, std::pair{-5, 40},
                                      std::pair{16385, 40}, std::pair{320, 16385}})
    expect_error<std::invalid_argument>([&] { draw_label("x", width, height); },
                                        "both must be 1 to 16384");
  expect_error<std::invalid_argument>([] { draw_label("x", -5, 40); }, "a label of -5 x 40");
}

// PNG bytes back to straight RGBA with cairo's own decoder.
Picture decode(const std::string& png) {
  struct Reader {
    const std::string* bytes;
    std::size_t at = 0;
  } reader{&png};
  const auto read = [](void* closure, unsigned char* out, unsigned int length) {
    auto* r = static_cast<Reader*>(closure);
    if (r->bytes->size() - r->at < length) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(out, r->bytes->data() + r->at, length);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  };
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create_from_png_stream(read, &reader), &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo cannot decode the PNG");
  Picture out;
  out.width = cairo_image_surface_get_width(surface.get());
  out.height = cairo_image_surface_get_height(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const bool has_alpha = cairo_image_surface_get_format(surface.get()) == CAIRO_FORMAT_ARGB32;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      std::uint32_t word = 0;
      std::memcpy(&word, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, sizeof word);
      const std::uint32_t a = has_alpha ? word >> 24 : 255;
      const auto straight = [a](std::uint32_t c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : (c * 255 + a / 2) / a);
      };
      out.rgba.insert(out.rgba.end(), {straight(word >> 16 & 0xff), straight(word >> 8 & 0xff),
                                       straight(word & 0xff), static_cast<std::uint8_t>(a)});
    }
  return out;
}

TEST(FigurePng, RoundTripsOpaquePixelsExactlyAndTranslucentOnesClosely) {
  Picture picture{7, 5, {}};
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x)
      picture.rgba.insert(picture.rgba.end(),
                          {static_cast<std::uint8_t>(37 * x), static_cast<std::uint8_t>(51 * y),
                           static_cast<std::uint8_t>(200 - 9 * x * y),
                           static_cast<std::uint8_t>(y == 4 ? 128 : 255)});
  const std::string png = encode_png(picture);
  ASSERT_EQ(png.substr(1, 3), "PNG");
  const Picture back = decode(png);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  for (std::size_t i = 0; i < picture.rgba.size(); ++i) {
    const bool translucent = i >= 4u * 7u * 4u;  // the last row, alpha 128
    // Premultiplied storage at alpha 128 keeps about 7 bits: within 2 of 255.
    EXPECT_LE(std::abs(int{back.rgba[i]} - int{picture.rgba[i]}), translucent ? 2 : 0)
        << "byte " << i;
  }
  // A label survives the trip as drawn.
  const Picture label = draw_label("Dance Evolution", 200, 30);
  EXPECT_EQ(decode(encode_png(label)).rgba, label.rgba);
}

TEST(FigurePng, RefusesAPictureWhoseSizeDisagreesWithItsPixels) {
  const Picture too_few{4, 4, std::vector<std::uint8_t>(4 * 4 * 4 - 1, 0)};
  expect_error<std::invalid_argument>([&] { encode_png(too_few); },
                                      "a picture of 4 x 4 pixels with 63 bytes");
  expect_error<std::invalid_argument>([] { encode_png(Picture{}); }, "a picture of 0 x 0");
  const Picture negative{-2, 3, {}};
  expect_error<std::invalid_argument>([&] { encode_png(negative); }, "sizes must be 1 to 32767");
  const Picture huge{40000, 1, std::vector<std::uint8_t>(40000 * 4, 0)};
  expect_error<std::invalid_argument>([&] { encode_png(huge); }, "40000 x 1");
}

}  // namespace
}  // namespace dancevo::figures
