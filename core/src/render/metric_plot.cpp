#include "m3plan/render/metric_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "m3plan/render/canvas.hpp"

namespace m3plan::render {
namespace {

constexpr Rgb kInk{0.1, 0.1, 0.1};
constexpr Rgb kGrid{0.88, 0.88, 0.88};
constexpr Rgb kDexterity{0.16, 0.35, 0.86};
constexpr Rgb kFormation{0.12, 0.63, 0.24};
constexpr Rgb kClearance{0.96, 0.55, 0.10};
constexpr Rgb kMetric{0.10, 0.10, 0.10};
constexpr Rgb kThreshold{0.86, 0.16, 0.16};

std::string label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

/// A "nice" tick step near range / 6.
double tickStep(double range) {
  const double raw = range / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

}  // namespace

void plotMetrics(const std::vector<double>& times, const std::vector<MetricSeries>& robots, double threshold,
                 const std::filesystem::path& file, const std::string& title) {
  if (robots.empty() || times.empty()) throw std::runtime_error(file.string() + ": nothing to plot (no waypoints)");
  constexpr double kWidth = 900, kPanel = 150, kLeft = 60, kRight = 20, kTop = 60, kGap = 36, kBottom = 40;
  const double height = kTop + robots.size() * (kPanel + kGap) + kBottom;
  Canvas canvas(file, kWidth, height);
  auto* cr = static_cast<cairo_t*>(canvas.cairo());
  const double t0 = times.front(), t1 = std::max(times.back(), t0 + 1e-6);
  const double plotWidth = kWidth - kLeft - kRight;
  const auto px = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * plotWidth; };
  canvas.text(kLeft, 22, title.empty() ? "redundancy metric along the plan" : title, 14, kInk, 0.0, true);
  // Legend.
  double lx = kLeft;
  for (const auto& [c, name] : {std::pair{kDexterity, "dexterity μ"}, {kFormation, "formation F"}, {kClearance, "clearance B"},
                               {kMetric, "f_RC = μ·F·B"}, {kThreshold, "threshold"}}) {
    canvas.line(lx, 40, lx + 22, 40, c, 2.5);
    canvas.text(lx + 28, 44, name, 11, kInk);
    lx += 150;
  }
  const double step = tickStep(t1 - t0);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const double top = kTop + r * (kPanel + kGap) + 14;
    const auto py = [&](double v) { return top + (1.0 - std::clamp(v, 0.0, 1.0)) * kPanel; };
    canvas.text(kLeft, top - 4, "robot " + robots[r].robot, 12, kInk, 0.0, true);
    for (double v = 0; v <= 1.0001; v += 0.25) {
      canvas.line(kLeft, py(v), kLeft + plotWidth, py(v), kGrid, 1.0);
      canvas.text(kLeft - 6, py(v) + 4, label(v), 10, kInk, 1.0);
    }
    for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9; t += step) {
      canvas.line(px(t), top, px(t), top + kPanel, kGrid, 1.0);
      canvas.text(px(t), top + kPanel + 14, label(t), 10, kInk, 0.5);
    }
    canvas.polygon({{kLeft, top}, {kLeft + plotWidth, top}, {kLeft + plotWidth, top + kPanel}, {kLeft, top + kPanel}}, kInk,
                   0.0, 1.0);
    const auto& values = robots[r].values;
    const std::size_t n = std::min(values.size(), times.size());
    const auto series = [&](const Rgb& c, double width, auto get) {
      canvas.setColor(c);
      cairo_set_line_width(cr, width);
      cairo_new_path(cr);
      for (std::size_t k = 0; k < n; ++k) {
        const double x = px(times[k]), y = py(get(values[k]));
        k == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
      }
      cairo_stroke(cr);
    };
    series(kDexterity, 1.5, [](const redundancy::MetricValue& m) { return m.dexterity; });
    series(kFormation, 1.5, [](const redundancy::MetricValue& m) { return m.formation; });
    series(kClearance, 1.5, [](const redundancy::MetricValue& m) { return m.clearance; });
    series(kMetric, 2.5, [](const redundancy::MetricValue& m) { return m.value; });
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    canvas.line(kLeft, py(threshold), kLeft + plotWidth, py(threshold), kThreshold, 1.5);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  canvas.text(kLeft + plotWidth / 2, height - 8, "time from start [s]", 11, kInk, 0.5);
  canvas.write();
}

}  // namespace m3plan::render
