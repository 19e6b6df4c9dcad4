#include "m3plan/render/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace m3plan::render {
namespace {

cairo_t* cr(void* p) { return static_cast<cairo_t*>(p); }

}  // namespace

Canvas::Canvas(const std::filesystem::path& file, double width, double height)
    : file_(file), svg_(file.extension() == ".svg"), width_(width), height_(height) {
  cairo_surface_t* surface =
      svg_ ? cairo_svg_surface_create(file.c_str(), width, height)
           : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)), static_cast<int>(std::ceil(height)));
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    throw std::runtime_error(file.string() + ": cannot create the picture: " + why);
  }
  surface_ = surface;
  cr_ = cairo_create(surface);
  cairo_set_line_join(cr(cr_), CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr(cr_), CAIRO_LINE_CAP_ROUND);
  fillRect(0, 0, width, height, {1, 1, 1});
}

Canvas::~Canvas() {
  cairo_destroy(cr(cr_));
  cairo_surface_destroy(static_cast<cairo_surface_t*>(surface_));
}

void Canvas::setColor(const Rgb& c, double alpha) { cairo_set_source_rgba(cr(cr_), c.r, c.g, c.b, alpha); }

void Canvas::fillRect(double x, double y, double w, double h, const Rgb& c, double alpha) {
  setColor(c, alpha);
  cairo_rectangle(cr(cr_), x, y, w, h);
  cairo_fill(cr(cr_));
}

void Canvas::line(double x0, double y0, double x1, double y1, const Rgb& c, double width, double alpha) {
  setColor(c, alpha);
  cairo_set_line_width(cr(cr_), width);
  cairo_move_to(cr(cr_), x0, y0);
  cairo_line_to(cr(cr_), x1, y1);
  cairo_stroke(cr(cr_));
}

void Canvas::polygon(const std::vector<std::array<double, 2>>& points, const Rgb& c, double fillAlpha, double lineWidth) {
  if (points.empty()) return;
  cairo_new_path(cr(cr_));
  cairo_move_to(cr(cr_), points[0][0], points[0][1]);
  for (std::size_t k = 1; k < points.size(); ++k) cairo_line_to(cr(cr_), points[k][0], points[k][1]);
  cairo_close_path(cr(cr_));
  if (fillAlpha > 0) {
    setColor(c, fillAlpha);
    cairo_fill_preserve(cr(cr_));
  }
  if (lineWidth > 0) {
    setColor(c);
    cairo_set_line_width(cr(cr_), lineWidth);
    cairo_stroke_preserve(cr(cr_));
  }
  cairo_new_path(cr(cr_));
}

void Canvas::circle(double x, double y, double radius, const Rgb& c, double alpha) {
  setColor(c, alpha);
  cairo_new_path(cr(cr_));
  cairo_arc(cr(cr_), x, y, radius, 0, 2 * M_PI);
  cairo_fill(cr(cr_));
}

void Canvas::text(double x, double y, const std::string& text, double size, const Rgb& c, double align, bool bold,
                  double maxWidth) {
  cairo_select_font_face(cr(cr_), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  std::string s = text;
  cairo_text_extents_t extents;
  const auto measure = [&](double fontSize) {
    cairo_set_font_size(cr(cr_), fontSize);
    cairo_text_extents(cr(cr_), s.c_str(), &extents);
    return extents.x_advance;
  };
  const double width = measure(size);
  if (maxWidth > 0.0 && width > maxWidth) {
    const double fitted = std::max(0.7 * size, size * maxWidth / width);
    // Too long even at the smallest size: drop characters (whole UTF-8 ones) until it fits with "…".
    std::string kept = text;
    while (measure(fitted) > maxWidth && !kept.empty()) {
      std::size_t cut = kept.size() - 1;
      while (cut > 0 && (static_cast<unsigned char>(kept[cut]) & 0xC0) == 0x80) --cut;
      kept.resize(cut);
      s = kept + "…";
    }
  }
  setColor(c);
  cairo_move_to(cr(cr_), x - align * extents.x_advance, y);
  cairo_show_text(cr(cr_), s.c_str());
}

void Canvas::write() {
  if (written_) return;
  written_ = true;
  auto* surface = static_cast<cairo_surface_t*>(surface_);
  cairo_surface_flush(surface);
  if (!svg_) {
    if (cairo_surface_write_to_png(surface, file_.c_str()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(file_.string() + ": cannot write the PNG");
    }
    return;
  }
  cairo_surface_finish(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) throw std::runtime_error(file_.string() + ": cannot write the SVG");
}

}  // namespace m3plan::render
