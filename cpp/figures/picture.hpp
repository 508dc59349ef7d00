#pragma once
// A picture the core drew: straight (not premultiplied) 8-bit RGBA, rows top to
// bottom, the layout numpy and most image tools expect.
#include <cstdint>
#include <string>
#include <vector>

namespace dancevo::figures {

struct Picture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // height x width x 4
};

// The picture as PNG bytes. Throws std::invalid_argument for a size under 1 or
// over 32767 pixels or pixels that do not match it, std::runtime_error if cairo
// cannot encode it.
std::string encode_png(const Picture& picture);

}  // namespace dancevo::figures
