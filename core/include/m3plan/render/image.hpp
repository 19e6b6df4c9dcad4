#pragma once
/// \file
/// \brief A small RGB raster with the drawing the top-view pictures need, written as PNG.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace m3plan::render {

/// \brief An 8-bit RGB colour.
struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// \brief A width × height RGB image, origin at the top-left pixel.
class Image {
 public:
  Image(int width, int height, Color background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  /// \brief Pixel (x, y); no bounds check.
  Color pixel(int x, int y) const;
  /// \brief Sets a pixel, blending with `alpha` in [0, 1]; ignores pixels outside the image.
  void blend(int x, int y, Color c, double alpha = 1.0);
  /// \brief Fills the axis-aligned rectangle [x0, x1) × [y0, y1).
  void fillRect(int x0, int y0, int x1, int y1, Color c, double alpha = 1.0);
  /// \brief A line of the given width in pixels.
  void line(double x0, double y0, double x1, double y1, Color c, double width = 1.0, double alpha = 1.0);
  /// \brief A filled convex polygon (vertices in order).
  void fillPolygon(const std::vector<std::array<double, 2>>& vertices, Color c, double alpha = 1.0);
  /// \brief A filled disc.
  void fillCircle(double cx, double cy, double radius, Color c, double alpha = 1.0);

  /// \brief Writes a PNG (8-bit RGB, zlib-compressed). Throws std::runtime_error on I/O failure.
  void writePng(const std::filesystem::path& path) const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace m3plan::render
