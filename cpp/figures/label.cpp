#include "figures/label.hpp"

#include <stdexcept>

#include "figures/cairo_canvas.hpp"

namespace dancevo::figures {

Picture draw_label(const std::string& text, int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("a label of " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels: both must be 1 to 16384");
  Canvas canvas(width, height);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 0.08, 0.08, 0.09);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  const double size = 0.6 * height;
  cairo_set_font_size(cr, size);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  // Baseline so that the font's ascent and descent sit centred in the strip.
  const double baseline = 0.5 * (height + font.ascent - font.descent);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_move_to(cr, 0.3 * height, baseline);
  cairo_show_text(cr, text.c_str());
  return canvas.picture();
}

}  // namespace dancevo::figures
