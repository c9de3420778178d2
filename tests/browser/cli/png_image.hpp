// Reading a PNG screenshot back into pixels, for the browser test's "the
// page is not blank" check: 8-bit RGB or RGBA, non-interlaced (what Chromium
// writes), inflated with zlib and un-filtered as the PNG specification
// (ISO/IEC 15948, section 9) defines. Anything else is refused with a reason.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bladesail::testing {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgb;  ///< 0xRRGGBB per pixel, row by row.
  std::string error;               ///< Non-empty: why the file could not be read.
};

PngImage read_png(const std::filesystem::path& file);

}  // namespace bladesail::testing
