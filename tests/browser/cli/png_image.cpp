#include "browser/cli/png_image.hpp"

#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace bladesail::testing {

namespace {

std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

/// Reverses the per-row filters in place (`bpp` bytes per pixel); false on an unknown filter.
bool unfilter(std::vector<unsigned char>& data, int height, std::size_t stride, int bpp) {
  std::vector<unsigned char> prior(stride, 0);
  for (int y = 0; y < height; ++y) {
    unsigned char* row = data.data() + static_cast<std::size_t>(y) * (stride + 1);
    const int type = row[0];
    unsigned char* px = row + 1;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(bpp) ? px[i - bpp] : 0, b = prior[i];
      const int c = i >= static_cast<std::size_t>(bpp) ? prior[i - bpp] : 0;
      const int add = type == 0   ? 0
                      : type == 1 ? a
                      : type == 2 ? b
                      : type == 3 ? (a + b) / 2
                      : type == 4 ? paeth(a, b, c)
                                  : -1;
      if (add < 0) return false;
      px[i] = static_cast<unsigned char>(px[i] + add);
    }
    prior.assign(px, px + stride);
  }
  return true;
}

}  // namespace

PngImage read_png(const std::filesystem::path& file) {
  PngImage img;
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
  static constexpr unsigned char kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) {
    img.error = "not a PNG file";
    return img;
  }
  std::vector<unsigned char> idat;
  int channels = 0;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = big_endian(&bytes[at]);
    const std::string type(bytes.begin() + at + 4, bytes.begin() + at + 8);
    const unsigned char* body = &bytes[at + 8];
    if (at + 12 + length > bytes.size()) break;
    if (type == "IHDR") {
      img.width = static_cast<int>(big_endian(body));
      img.height = static_cast<int>(big_endian(body + 4));
      channels = body[9] == 2 ? 3 : body[9] == 6 ? 4 : 0;
      if (body[8] != 8 || channels == 0 || body[12] != 0) {
        img.error = "only 8-bit RGB/RGBA non-interlaced PNG is read";
        return img;
      }
    } else if (type == "IDAT") {
      idat.insert(idat.end(), body, body + length);
    }
    at += 12 + length;
  }
  const std::size_t stride = static_cast<std::size_t>(img.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * static_cast<std::size_t>(img.height));
  uLongf size = raw.size();
  if (channels == 0 || uncompress(raw.data(), &size, idat.data(), idat.size()) != Z_OK ||
      size != raw.size() || !unfilter(raw, img.height, stride, channels)) {
    img.error = "corrupt or truncated image data";
    return img;
  }
  img.rgb.reserve(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const unsigned char* px = raw.data() + static_cast<std::size_t>(y) * (stride + 1) + 1;
    for (int x = 0; x < img.width; ++x, px += channels) {
      img.rgb.push_back((std::uint32_t{px[0]} << 16) | (std::uint32_t{px[1]} << 8) | px[2]);
    }
  }
  return img;
}

}  // namespace bladesail::testing
