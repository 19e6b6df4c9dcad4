#include "m3plan/render/image.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace m3plan::render {

Image::Image(int width, int height, Color background)
    : width_(width), height_(height), rgb_(static_cast<std::size_t>(width) * height * 3) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
}

Color Image::pixel(int x, int y) const {
  const auto i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Image::blend(int x, int y, Color c, double alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const auto i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  const auto mix = [alpha](std::uint8_t old, std::uint8_t add) {
    return static_cast<std::uint8_t>(std::lround(old * (1.0 - alpha) + add * alpha));
  };
  rgb_[i] = mix(rgb_[i], c.r);
  rgb_[i + 1] = mix(rgb_[i + 1], c.g);
  rgb_[i + 2] = mix(rgb_[i + 2], c.b);
}

void Image::fillRect(int x0, int y0, int x1, int y1, Color c, double alpha) {
  for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) blend(x, y, c, alpha);
}

void Image::line(double x0, double y0, double x1, double y1, Color c, double width, double alpha) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0)));
  const double r = 0.5 * width;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    if (r <= 0.75) {
      blend(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), c, alpha);
    } else {
      fillCircle(x, y, r, c, alpha);
    }
  }
}

void Image::fillPolygon(const std::vector<std::array<double, 2>>& v, Color c, double alpha) {
  if (v.size() < 3) return;
  double ymin = v[0][1], ymax = v[0][1];
  for (const auto& p : v) {
    ymin = std::min(ymin, p[1]);
    ymax = std::max(ymax, p[1]);
  }
  // Scanline fill at pixel centres.
  for (int y = std::max(0, static_cast<int>(std::floor(ymin))); y <= std::min(height_ - 1, static_cast<int>(std::ceil(ymax))); ++y) {
    const double sy = y + 0.5;
    std::vector<double> xs;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto& a = v[i];
      const auto& b = v[(i + 1) % v.size()];
      if ((a[1] <= sy && b[1] > sy) || (b[1] <= sy && a[1] > sy)) {
        xs.push_back(a[0] + (sy - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      for (int x = static_cast<int>(std::ceil(xs[i] - 0.5)); x <= static_cast<int>(std::floor(xs[i + 1] - 0.5)); ++x) {
        blend(x, y, c, alpha);
      }
    }
  }
}

void Image::fillCircle(double cx, double cy, double radius, Color c, double alpha) {
  for (int y = static_cast<int>(std::floor(cy - radius)); y <= static_cast<int>(std::ceil(cy + radius)); ++y)
    for (int x = static_cast<int>(std::floor(cx - radius)); x <= static_cast<int>(std::ceil(cx + radius)); ++x)
      if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= radius * radius) blend(x, y, c, alpha);
}

namespace {

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void writeChunk(std::ofstream& file, const char type[4], const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> head;
  putU32(head, static_cast<std::uint32_t>(data.size()));
  file.write(reinterpret_cast<const char*>(head.data()), 4);
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  file.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  std::vector<std::uint8_t> crc;
  putU32(crc, static_cast<std::uint32_t>(::crc32(0, body.data(), static_cast<uInt>(body.size()))));
  file.write(reinterpret_cast<const char*>(crc.data()), 4);
}

}  // namespace

void Image::writePng(const std::filesystem::path& path) const {
  std::vector<std::uint8_t> raw;  // each row: filter byte 0, then RGB
  raw.reserve(static_cast<std::size_t>(height_) * (1 + width_ * 3));
  for (int y = 0; y < height_; ++y) {
    raw.push_back(0);
    const auto begin = rgb_.begin() + static_cast<std::ptrdiff_t>(y) * width_ * 3;
    raw.insert(raw.end(), begin, begin + width_ * 3);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> compressed(size);
  if (compress2(compressed.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK) {
    throw std::runtime_error(path.string() + ": PNG compression failed");
  }
  compressed.resize(size);

  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path.string() + ": cannot open for writing");
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  file.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<std::uint8_t> header;
  putU32(header, static_cast<std::uint32_t>(width_));
  putU32(header, static_cast<std::uint32_t>(height_));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit, truecolour, deflate, no filter, no interlace
  writeChunk(file, "IHDR", header);
  writeChunk(file, "IDAT", compressed);
  writeChunk(file, "IEND", {});
  if (!file.flush()) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace m3plan::render
