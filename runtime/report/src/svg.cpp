#include "rumex/report/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rumex::report {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string attributes(const Style& s) {
  std::string a = fmt::format("stroke=\"{}\" stroke-width=\"{:.2f}\" fill=\"{}\"", s.stroke, s.width, s.fill);
  if (!s.dash.empty()) a += fmt::format(" stroke-dasharray=\"{}\"", s.dash);
  if (s.opacity < 1.0) a += fmt::format(" opacity=\"{:.2f}\"", s.opacity);
  return a;
}

// Tick spacing of 1, 2 or 5 times a power of ten, about `count` ticks over `span`.
double nice_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * power) return m * power;
  return 10.0 * power;
}

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::fabs(v) < step * 1e-6 ? 0.0 : v, decimals);
}

}  // namespace

SvgDocument::SvgDocument(double width_px, double height_px) : width_(width_px), height_(height_px) {}

void SvgDocument::text(XY at, const std::string& text, double size_px, const std::string& anchor,
                       const std::string& weight) {
  add(fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{:.1f}\" text-anchor=\"{}\" font-weight=\"{}\">{}</text>",
                  at.x, at.y, size_px, anchor, weight, escape(text)));
}

std::string SvgDocument::str() const {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n{2}</svg>\n",
      width_, height_, body_);
}

Axes::Axes(SvgDocument& doc, Box pixels, Box world, bool equal_aspect) : doc_(doc), pixels_(pixels), world_(world) {
  if (world_.x1 - world_.x0 <= 0) world_.x0 -= 0.5, world_.x1 += 0.5;
  if (world_.y1 - world_.y0 <= 0) world_.y0 -= 0.5, world_.y1 += 0.5;
  if (equal_aspect) {
    const double sx = (pixels_.x1 - pixels_.x0) / (world_.x1 - world_.x0);
    const double sy = (pixels_.y1 - pixels_.y0) / (world_.y1 - world_.y0);
    const double s = std::min(sx, sy);
    const double cx = (world_.x0 + world_.x1) / 2, cy = (world_.y0 + world_.y1) / 2;
    const double hx = (pixels_.x1 - pixels_.x0) / s / 2, hy = (pixels_.y1 - pixels_.y0) / s / 2;
    world_ = {cx - hx, cx + hx, cy - hy, cy + hy};
  }
}

XY Axes::to_px(XY w) const {
  return {pixels_.x0 + (w.x - world_.x0) / (world_.x1 - world_.x0) * (pixels_.x1 - pixels_.x0),
          pixels_.y1 - (w.y - world_.y0) / (world_.y1 - world_.y0) * (pixels_.y1 - pixels_.y0)};
}

void Axes::frame(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::string& subtitle) {
  doc_.add(fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" stroke=\"#444\" fill=\"none\"/>",
                       pixels_.x0, pixels_.y0, pixels_.x1 - pixels_.x0, pixels_.y1 - pixels_.y0));
  const double width_px = pixels_.x1 - pixels_.x0, height_px = pixels_.y1 - pixels_.y0;
  const double xstep = nice_step(world_.x1 - world_.x0, std::max(2, static_cast<int>(width_px / 90)));
  for (double x = std::ceil(world_.x0 / xstep) * xstep; x <= world_.x1 + 1e-9 * xstep; x += xstep) {
    const XY p = to_px({x, world_.y0});
    doc_.add(fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>", p.x,
                         pixels_.y0, pixels_.y1));
    doc_.text({p.x, pixels_.y1 + 15}, tick_label(x, xstep), 11, "middle");
  }
  const double ystep = nice_step(world_.y1 - world_.y0, std::max(3, static_cast<int>(height_px / 35)));
  for (double y = std::ceil(world_.y0 / ystep) * ystep; y <= world_.y1 + 1e-9 * ystep; y += ystep) {
    const XY p = to_px({world_.x0, y});
    doc_.add(fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>",
                         pixels_.x0, p.y, pixels_.x1));
    doc_.text({pixels_.x0 - 5, p.y + 4}, tick_label(y, ystep), 11, "end");
  }
  if (subtitle.empty()) {
    doc_.text({(pixels_.x0 + pixels_.x1) / 2, pixels_.y0 - 8}, title, 14, "middle", "bold");
  } else {
    doc_.text({(pixels_.x0 + pixels_.x1) / 2, pixels_.y0 - 24}, title, 14, "middle", "bold");
    doc_.text({(pixels_.x0 + pixels_.x1) / 2, pixels_.y0 - 7}, subtitle, 12, "middle");
  }
  doc_.text({(pixels_.x0 + pixels_.x1) / 2, pixels_.y1 + 32}, x_label, 12, "middle");
  const XY yl{pixels_.x0 - 42, (pixels_.y0 + pixels_.y1) / 2};
  doc_.add(fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" font-size=\"12\" text-anchor=\"middle\" "
                       "transform=\"rotate(-90 {0:.1f} {1:.1f})\">{2}</text>",
                       yl.x, yl.y, escape(y_label)));
}

void Axes::polyline(const std::vector<XY>& points, const Style& style) {
  if (points.empty()) return;
  std::string d;
  for (const XY& w : points) {
    const XY p = to_px(w);
    d += fmt::format("{:.1f},{:.1f} ", p.x, p.y);
  }
  doc_.add(fmt::format("<polyline points=\"{}\" {} stroke-linejoin=\"round\"/>", d, attributes(style)));
}

void Axes::polygon(const std::vector<XY>& points, const Style& style) {
  std::string d;
  for (const XY& w : points) {
    const XY p = to_px(w);
    d += fmt::format("{:.1f},{:.1f} ", p.x, p.y);
  }
  doc_.add(fmt::format("<polygon points=\"{}\" {}/>", d, attributes(style)));
}

void Axes::circle(XY center, double radius_world, const Style& style) {
  const XY c = to_px(center);
  const double r = radius_world / (world_.x1 - world_.x0) * (pixels_.x1 - pixels_.x0);
  doc_.add(fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" {}/>", c.x, c.y, r, attributes(style)));
}

void Axes::star(XY center, double radius_px, const Style& style) {
  const XY c = to_px(center);
  std::string d;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 == 0 ? radius_px : radius_px * 0.45;
    const double a = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
    d += fmt::format("{:.1f},{:.1f} ", c.x + r * std::cos(a), c.y + r * std::sin(a));
  }
  doc_.add(fmt::format("<polygon points=\"{}\" {}/>", d, attributes(style)));
}

void Axes::arrow(XY from, XY to, double head_px, const Style& style) {
  const XY a = to_px(from), b = to_px(to);
  const double angle = std::atan2(b.y - a.y, b.x - a.x);
  doc_.add(fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" {}/>", a.x, a.y, b.x, b.y,
                       attributes(style)));
  const XY l{b.x - head_px * std::cos(angle - 0.45), b.y - head_px * std::sin(angle - 0.45)};
  const XY r{b.x - head_px * std::cos(angle + 0.45), b.y - head_px * std::sin(angle + 0.45)};
  doc_.add(fmt::format("<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"{}\" stroke=\"none\"/>",
                       b.x, b.y, l.x, l.y, r.x, r.y, style.stroke));
}

void Axes::horizontal(double y, const Style& style) {
  polyline({{world_.x0, y}, {world_.x1, y}}, style);
}

void Axes::legend_entry(double x, double cy, const LegendEntry& entry) {
  const Style& s = entry.style;
  if (entry.star) {
    std::string d;
    for (int k = 0; k < 10; ++k) {
      const double r = k % 2 == 0 ? 6.0 : 2.7, a = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
      d += fmt::format("{:.1f},{:.1f} ", x + 18 + r * std::cos(a), cy + r * std::sin(a));
    }
    doc_.add(fmt::format("<polygon points=\"{}\" {}/>", d, attributes(s)));
  } else if (s.fill != "none") {
    doc_.add(fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"16\" height=\"10\" {}/>", x + 10, cy - 5,
                         attributes(s)));
  } else {
    doc_.add(fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" {}/>", x + 6, cy, x + 30, cy,
                         attributes(s)));
  }
  doc_.text({x + 38, cy + 4}, entry.label, 11);
}

void Axes::legend(const std::vector<LegendEntry>& entries) {
  const double row = 17, width = 190;
  const double x = pixels_.x1 - width - 8, y = pixels_.y0 + 8;
  doc_.add(fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"white\" "
                       "fill-opacity=\"0.85\" stroke=\"#999\"/>",
                       x, y, width, row * static_cast<double>(entries.size()) + 8));
  for (std::size_t i = 0; i < entries.size(); ++i)
    legend_entry(x, y + 4 + row * (static_cast<double>(i) + 0.5), entries[i]);
}

void Axes::legend_below(const std::vector<LegendEntry>& entries) {
  // Two entries per row: readable on narrow (tall) maps too.
  const double column = (pixels_.x1 - pixels_.x0) / 2, row = 17, y = pixels_.y1 + 50;
  for (std::size_t i = 0; i < entries.size(); ++i)
    legend_entry(pixels_.x0 + column * static_cast<double>(i % 2), y + row * static_cast<double>(i / 2), entries[i]);
}

Box bounds(const std::vector<XY>& points, double margin) {
  Box b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const XY& p : points) {
    b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
    b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
  }
  if (points.empty()) return {0, 1, 0, 1};
  return {b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

}  // namespace rumex::report
