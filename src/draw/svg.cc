#include "imbbop/draw/svg.h"

#include <utility>

#include <fmt/core.h>

namespace imbbop::draw {
namespace {

// a coordinate or length, short and exact enough for a picture
std::string Num(double v) {
  std::string s = fmt::format("{:.2f}", v);
  // trim trailing zeros ("12.50" -> "12.5", "3.00" -> "3")
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string StyleAttrs(const Style& s) {
  std::string out = fmt::format(R"(stroke="{}" fill="{}")", s.stroke, s.fill);
  if (s.stroke != "none") {
    out += fmt::format(R"( stroke-width="{}")", Num(s.stroke_width));
    if (s.stroke_opacity < 1.0)
      out += fmt::format(R"( stroke-opacity="{}")", Num(s.stroke_opacity));
    if (!s.dash.empty()) {
      std::string d;
      for (double v : s.dash) {
        if (!d.empty()) d += ',';
        d += Num(v);
      }
      out += fmt::format(R"( stroke-dasharray="{}")", d);
    }
  }
  if (s.fill != "none" && s.fill_opacity < 1.0) {
    out += fmt::format(R"( fill-opacity="{}")", Num(s.fill_opacity));
  }
  return out;
}

std::string PointList(const std::vector<Point>& pts) {
  std::string out;
  for (const Point& p : pts) {
    if (!out.empty()) out += ' ';
    out += Num(p.x);
    out += ',';
    out += Num(p.y);
  }
  return out;
}

}  // namespace

void Drawing::Rect(Point top_left, double w, double h, const Style& style) {
  Shape s;
  s.kind = Shape::Kind::kRect;
  s.points = {top_left, {w, h}};
  s.style = style;
  shapes_.push_back(std::move(s));
}

void Drawing::Line(Point a, Point b, const Style& style) {
  Shape s;
  s.kind = Shape::Kind::kLine;
  s.points = {a, b};
  s.style = style;
  shapes_.push_back(std::move(s));
}

void Drawing::Circle(Point centre, double r, const Style& style) {
  Shape s;
  s.kind = Shape::Kind::kCircle;
  s.points = {centre};
  s.radius = r;
  s.style = style;
  shapes_.push_back(std::move(s));
}

void Drawing::Polygon(std::vector<Point> points, const Style& style) {
  Shape s;
  s.kind = Shape::Kind::kPolygon;
  s.points = std::move(points);
  s.style = style;
  shapes_.push_back(std::move(s));
}

void Drawing::Polyline(std::vector<Point> points, const Style& style) {
  Shape s;
  s.kind = Shape::Kind::kPolyline;
  s.points = std::move(points);
  s.style = style;
  shapes_.push_back(std::move(s));
}

void Drawing::Text(Point baseline, std::string text, const TextStyle& style) {
  Shape s;
  s.kind = Shape::Kind::kText;
  s.points = {baseline};
  s.text = std::move(text);
  s.text_style = style;
  shapes_.push_back(std::move(s));
}

std::string Drawing::ToSvg(std::string_view title) const {
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
      "<title>{2}</title>\n",
      Num(width_), Num(height_), XmlEscape(title));
  for (const Shape& s : shapes_) {
    switch (s.kind) {
      case Shape::Kind::kRect:
        out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n",
                           Num(s.points[0].x), Num(s.points[0].y), Num(s.points[1].x),
                           Num(s.points[1].y), StyleAttrs(s.style));
        break;
      case Shape::Kind::kLine:
        out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>\n",
                           Num(s.points[0].x), Num(s.points[0].y), Num(s.points[1].x),
                           Num(s.points[1].y), StyleAttrs(s.style));
        break;
      case Shape::Kind::kCircle:
        out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>\n", Num(s.points[0].x),
                           Num(s.points[0].y), Num(s.radius), StyleAttrs(s.style));
        break;
      case Shape::Kind::kPolygon:
        out +=
            fmt::format("<polygon points=\"{}\" {}/>\n", PointList(s.points), StyleAttrs(s.style));
        break;
      case Shape::Kind::kPolyline:
        out +=
            fmt::format("<polyline points=\"{}\" {}/>\n", PointList(s.points), StyleAttrs(s.style));
        break;
      case Shape::Kind::kText:
        out += fmt::format(
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\" text-anchor=\"{}\"{}>{}</text>\n",
            Num(s.points[0].x), Num(s.points[0].y), Num(s.text_style.size), s.text_style.fill,
            s.text_style.anchor, s.text_style.bold ? " font-weight=\"bold\"" : "",
            XmlEscape(s.text));
        break;
    }
  }
  out += "</svg>\n";
  return out;
}

nlohmann::json Drawing::ToJson() const {
  using nlohmann::json;
  json shapes = json::array();
  for (const Shape& s : shapes_) {
    json j;
    switch (s.kind) {
      case Shape::Kind::kRect:
        j["kind"] = "rect";
        break;
      case Shape::Kind::kLine:
        j["kind"] = "line";
        break;
      case Shape::Kind::kCircle:
        j["kind"] = "circle";
        break;
      case Shape::Kind::kPolygon:
        j["kind"] = "polygon";
        break;
      case Shape::Kind::kPolyline:
        j["kind"] = "polyline";
        break;
      case Shape::Kind::kText:
        j["kind"] = "text";
        break;
    }
    json pts = json::array();
    for (const Point& p : s.points) pts.push_back({p.x, p.y});
    j["points"] = std::move(pts);
    if (s.kind == Shape::Kind::kCircle) j["r"] = s.radius;
    if (s.kind == Shape::Kind::kText) {
      j["text"] = s.text;
      j["size"] = s.text_style.size;
      j["color"] = s.text_style.fill;
      j["anchor"] = s.text_style.anchor;
      j["bold"] = s.text_style.bold;
    } else {
      j["stroke"] = s.style.stroke;
      j["fill"] = s.style.fill;
      j["stroke_width"] = s.style.stroke_width;
      j["fill_opacity"] = s.style.fill_opacity;
      j["stroke_opacity"] = s.style.stroke_opacity;
      j["dash"] = s.style.dash;
    }
    shapes.push_back(std::move(j));
  }
  return json{{"width", width_}, {"height", height_}, {"shapes", std::move(shapes)}};
}

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string_view MatplotlibScript() {
  // pixels map to points at 100 dpi: 1 px = 0.72 pt
  return R"PY(
import json
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import patches
    from matplotlib.lines import Line2D
except Exception as e:  # no matplotlib: the caller reports it
    sys.stderr.write("cannot import matplotlib: %s\n" % e)
    sys.exit(3)

d = json.load(sys.stdin)
W, H = float(d["width"]), float(d["height"])
PT = 0.72
fig = plt.figure(figsize=(W / 100.0, H / 100.0), dpi=100)
ax = fig.add_axes([0, 0, 1, 1])
ax.set_xlim(0, W)
ax.set_ylim(H, 0)
ax.axis("off")


def col(c, a):
    return "none" if c == "none" else matplotlib.colors.to_rgba(c, a)


def line_kw(s):
    kw = {"linewidth": s["stroke_width"] * PT}
    if s["dash"]:
        lw = max(s["stroke_width"], 1e-6)
        kw["linestyle"] = (0, tuple(v / lw for v in s["dash"]))
    return kw


z = 0
for s in d["shapes"]:
    z += 1
    k = s["kind"]
    pts = s["points"]
    if k == "text":
        weight = "bold" if s["bold"] else "normal"
        ha = {"start": "left", "middle": "center", "end": "right"}[s["anchor"]]
        ax.text(pts[0][0], pts[0][1], s["text"], fontsize=s["size"] * PT, color=s["color"],
                ha=ha, va="baseline", fontweight=weight, zorder=z)
        continue
    edge = col(s["stroke"], s["stroke_opacity"])
    face = col(s["fill"], s["fill_opacity"])
    kw = line_kw(s)
    if s["stroke"] == "none":
        kw["linewidth"] = 0
    if k == "line" or k == "polyline":
        if s["stroke"] == "none":
            continue
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        ax.add_line(Line2D(xs, ys, color=edge, solid_capstyle="butt", zorder=z, **kw))
        continue
    if k == "rect":
        shape = patches.Rectangle((pts[0][0], pts[0][1]), pts[1][0], pts[1][1])
    elif k == "circle":
        shape = patches.Circle((pts[0][0], pts[0][1]), s["r"])
    else:
        shape = patches.Polygon(pts, closed=True)
    shape.set_facecolor(face)
    shape.set_edgecolor(edge)
    shape.set_linewidth(kw["linewidth"])
    if "linestyle" in kw:
        shape.set_linestyle(kw["linestyle"])
    shape.set_zorder(z)
    ax.add_patch(shape)

fig.savefig(d["out"], format="png", dpi=100)
)PY";
}

}  // namespace imbbop::draw
