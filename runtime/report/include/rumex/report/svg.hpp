// A small SVG plotting layer: a document, and axes that map a world box onto
// a pixel box (optionally with equal scales, for maps in metres), draw their
// own ticks and labels, and take lines, shapes, markers and a legend.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rumex::report {

struct XY {
  double x = 0.0;
  double y = 0.0;
};

struct Box {
  double x0 = 0.0, x1 = 1.0;  // left, right
  double y0 = 0.0, y1 = 1.0;  // bottom, top (world); top, bottom (pixels)
};

struct Style {
  explicit Style(std::string stroke_color = "black", double stroke_width = 1.0)
      : stroke(std::move(stroke_color)), width(stroke_width) {}
  Style filled(std::string color) const { Style s = *this; s.fill = std::move(color); return s; }
  Style dashed(std::string pattern) const { Style s = *this; s.dash = std::move(pattern); return s; }
  Style faded(double value) const { Style s = *this; s.opacity = value; return s; }

  std::string stroke;
  double width;
  std::string fill = "none";
  std::string dash;  // SVG dash array, e.g. "4 3"
  double opacity = 1.0;
};

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px);
  void add(const std::string& element) { body_ += element + "\n"; }
  void text(XY at_px, const std::string& text, double size_px, const std::string& anchor = "start",
            const std::string& weight = "normal");
  std::string str() const;

 private:
  double width_, height_;
  std::string body_;
};

class Axes {
 public:
  // `world` grows to fit `pixels` at equal scales when equal_aspect is set.
  Axes(SvgDocument& doc, Box pixels, Box world, bool equal_aspect);

  // Title above (a second line if subtitle is set), ticks and axis labels.
  void frame(const std::string& title, const std::string& x_label, const std::string& y_label,
             const std::string& subtitle = "");
  void polyline(const std::vector<XY>& points, const Style& style);
  void polygon(const std::vector<XY>& points, const Style& style);
  void circle(XY center, double radius_world, const Style& style);
  void star(XY center, double radius_px, const Style& style);
  void arrow(XY from, XY to, double head_px, const Style& style);
  void horizontal(double y, const Style& style);
  // Legend entries in the top right corner, drawn as a short line sample or a marker.
  struct LegendEntry {
    std::string label;
    Style style;
    bool star = false;
  };
  void legend(const std::vector<LegendEntry>& entries);
  // The same entries in one row under the x label, clear of the data.
  void legend_below(const std::vector<LegendEntry>& entries);

  XY to_px(XY world) const;
  const Box& world() const { return world_; }

 private:
  void legend_entry(double x, double cy, const LegendEntry& entry);

  SvgDocument& doc_;
  Box pixels_, world_;
};

// Bounds of points, widened by margin on every side.
Box bounds(const std::vector<XY>& points, double margin);

}  // namespace rumex::report
