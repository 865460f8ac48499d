// A small display list of 2-D shapes in pixel coordinates (y down), written as SVG text or
// handed as JSON to a matplotlib script that draws the same shapes into a PNG. Drawing only: the
// pictures (draw/shot_picture.h) are built from the models' results, never the other way round.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace imbbop::draw {

// A point in pixels (x right, y down).
struct Point {
  double x = 0.0;  // px from the left edge
  double y = 0.0;  // px from the top edge
};

// How a shape is painted. Colours are "#rrggbb" or "none" (both renderers read them).
struct Style {
  std::string stroke = "none";
  std::string fill = "none";
  double stroke_width = 1.0;    // px
  double fill_opacity = 1.0;    // 0..1
  double stroke_opacity = 1.0;  // 0..1
  std::vector<double> dash;     // px on, px off, ...; empty: solid
};

// Text placement and look.
struct TextStyle {
  double size = 12.0;            // px
  std::string fill = "#000000";  // colour
  std::string anchor = "start";  // "start", "middle" or "end" (SVG text-anchor)
  bool bold = false;
};

// One shape of the display list.
struct Shape {
  // What the shape is.
  enum class Kind { kRect, kLine, kCircle, kPolygon, kPolyline, kText };
  Kind kind = Kind::kLine;    // what it is
  std::vector<Point> points;  // rect: top-left and size; line: 2; circle: centre; poly: all
  double radius = 0.0;        // circle, px
  Style style;                // how a non-text shape is painted
  TextStyle text_style;       // how kText is written
  std::string text;           // kText: UTF-8, drawn with its baseline at points[0]
};

// A picture: its size in pixels and its shapes, painted in order.
class Drawing {
 public:
  // An empty picture width x height px.
  Drawing(double width, double height) : width_(width), height_(height) {}

  // Adds a rectangle w x h px with its top-left corner at top_left.
  void Rect(Point top_left, double w, double h, const Style& style);
  // Adds a line from a to b (px).
  void Line(Point a, Point b, const Style& style);
  // Adds a circle of radius r px around centre.
  void Circle(Point centre, double r, const Style& style);
  // Adds a closed polygon through points (px).
  void Polygon(std::vector<Point> points, const Style& style);
  // Adds an open polyline through points (px).
  void Polyline(std::vector<Point> points, const Style& style);
  // Adds text with its baseline starting (or centred or ending: style.anchor) at baseline (px).
  void Text(Point baseline, std::string text, const TextStyle& style);

  // The picture's width (px).
  double width() const { return width_; }
  // The picture's height (px).
  double height() const { return height_; }
  // The shapes, in painting order.
  const std::vector<Shape>& shapes() const { return shapes_; }

  // The drawing as a standalone SVG document; title becomes its <title>.
  std::string ToSvg(std::string_view title) const;
  // The drawing as {"width", "height", "shapes": [...]} for the matplotlib renderer.
  nlohmann::json ToJson() const;

 private:
  double width_;
  double height_;
  std::vector<Shape> shapes_;
};

// text with &, <, >, " and ' escaped for XML.
std::string XmlEscape(std::string_view text);

// The matplotlib script that draws Drawing::ToJson() (read on stdin, with "out" the file to
// write as PNG). It exits with status 3 if matplotlib cannot be imported.
std::string_view MatplotlibScript();

}  // namespace imbbop::draw
