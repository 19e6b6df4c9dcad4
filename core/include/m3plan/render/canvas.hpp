#pragma once
/// \file
/// \brief Canvas: a Cairo drawing surface that ends as a PNG or an SVG file, chosen by the file's
/// extension. The pictures (top views, metric plots) draw on it; Cairo gives anti-aliasing and text.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace m3plan::render {

/// \brief An RGB colour, each channel in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// \brief A picture being drawn; write() ends it. Coordinates in pixels (SVG: points), origin at
/// the top left. Throws std::runtime_error when Cairo cannot make or write the surface.
class Canvas {
 public:
  /// \brief `file` ending in .svg gives an SVG, anything else a PNG.
  Canvas(const std::filesystem::path& file, double width, double height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  double width() const { return width_; }
  double height() const { return height_; }
  /// \brief The cairo_t* to draw with (opaque here, to keep Cairo's header out of users').
  void* cairo() const { return cr_; }

  void setColor(const Rgb& c, double alpha = 1.0);
  void fillRect(double x, double y, double w, double h, const Rgb& c, double alpha = 1.0);
  void line(double x0, double y0, double x1, double y1, const Rgb& c, double width, double alpha = 1.0);
  /// \brief A closed polygon, filled with `fillAlpha` (0 = not filled) and outlined with `lineWidth`.
  void polygon(const std::vector<std::array<double, 2>>& points, const Rgb& c, double fillAlpha, double lineWidth);
  void circle(double x, double y, double radius, const Rgb& c, double alpha = 1.0);
  /// \brief Text with its left end of the baseline at (x, y); `align` 0 left, 0.5 centre, 1 right.
  /// With `maxWidth` > 0, a longer text is set smaller (down to 70 % of `size`), then cut with "…".
  void text(double x, double y, const std::string& text, double size, const Rgb& c, double align = 0.0,
            bool bold = false, double maxWidth = 0.0);

  /// \brief Finishes the picture and writes it.
  void write();

 private:
  std::filesystem::path file_;
  bool svg_;
  double width_, height_;
  void* surface_;
  void* cr_;
  bool written_ = false;
};

}  // namespace m3plan::render
