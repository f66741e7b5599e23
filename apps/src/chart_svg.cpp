#include "interlock/apps/chart_svg.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

namespace interlock {
namespace {

// Layout in pixels: the chart square, then the legend to its right.
constexpr double kPlotLeft = 70, kPlotTop = 80, kPlotSize = 440;
constexpr double kLegendLeft = kPlotLeft + kPlotSize + 40;
constexpr double kLineHeight = 18;
constexpr double kWidth = kLegendLeft + 330;
constexpr std::size_t kMaxLegendPairs = 24;  // more would not fit; every polygon keeps its tooltip

const char* const kStronglyConnectedColour = "#8c8c8c";
const char* const kSeparatingColour = "#d62728";

// Fixed precision, so that equal views give equal files.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  const std::string out = text;
  return out == "-0.00" ? "0.00" : out;
}

double pixel_x(const Rational& x) { return kPlotLeft + (x.to_double() + 1) / 2 * kPlotSize; }
double pixel_y(const Rational& y) { return kPlotTop + (1 - y.to_double()) / 2 * kPlotSize; }

std::string pixel_points(const std::vector<Vector>& vertices) {
  std::string out;
  for (const Vector& v : vertices)
    out += (out.empty() ? "" : " ") + number(pixel_x(v[0])) + "," + number(pixel_y(v[1]));
  return out;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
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
      default:
        out += c;
    }
  }
  return out;
}

// Distinct colours without the separating points' red and grey (repeated
// beyond eight ordered pairs; the tooltips still tell them apart).
std::string colour(std::size_t index) {
  static const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                         "#8c564b", "#e377c2", "#bcbd22", "#17becf"};
  return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

class ChartPicture {
 public:
  ChartPicture(const ChartView& view, const std::vector<std::string>& part_names)
      : view_(view), part_names_(part_names), names_(view.space.component_names()) {}

  std::string draw(const std::string& title) {
    std::ostringstream legend_text;
    const double legend_bottom = legend(legend_text);
    const double height = std::max(kPlotTop + kPlotSize + 60, legend_bottom + 20);
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(kWidth) << "\" height=\"" << number(height)
         << "\" viewBox=\"0 0 " << number(kWidth) << " " << number(height)
         << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
         << "<title>" << escaped(title) << "</title>\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
         << "<text x=\"" << number(kPlotLeft) << "\" y=\"28\" font-size=\"16\" font-weight=\"bold\">" << escaped(title)
         << "</text>\n"
         << "<text x=\"" << number(kPlotLeft) << "\" y=\"50\">" << escaped(subtitle()) << "</text>\n";
    axes();
    polygons();
    points();
    out_ << legend_text.str() << "</svg>\n";
    return out_.str();
  }

 private:
  const std::string& axis_name(std::size_t axis) const { return names_[view_.axes[axis]]; }

  // The parts of some bodies, as partition names a subset: {A, B}.
  std::string parts_of(const std::vector<std::size_t>& bodies) const {
    std::vector<std::size_t> parts;
    for (const std::size_t b : bodies) parts.insert(parts.end(), view_.bodies[b].begin(), view_.bodies[b].end());
    std::sort(parts.begin(), parts.end());
    std::string out;
    for (const std::size_t p : parts) out += (out.empty() ? "" : ", ") + part_names_.at(p);
    return "{" + out + "}";
  }

  std::string subtitle() const {
    return "chart " + std::to_string(view_.chart) + " of " + std::to_string(names_.size()) + ": twists with " +
           names_[view_.chart] + " = 1 (the opposite twists have the same graphs reversed), " +
           to_string(view_.space.kind) + " in " + std::to_string(view_.space.ambient) + "-D";
  }

  std::string twist_text(const Vector& twist) const {
    std::string out;
    for (std::size_t l = 0; l < twist.size(); ++l)
      out += (out.empty() ? "" : ", ") + names_[l] + " = " + twist[l].to_string();
    return "(" + out + ")";
  }

  void axes() {
    out_ << "<g class=\"axes\" stroke=\"#000000\" fill=\"none\">\n"
         << "<polygon class=\"domain\" points=\"" << pixel_points(view_.domain) << "\" stroke-width=\"1\"/>\n"
         << "<line x1=\"" << number(pixel_x(-1)) << "\" y1=\"" << number(pixel_y(0)) << "\" x2=\"" << number(pixel_x(1))
         << "\" y2=\"" << number(pixel_y(0)) << "\" stroke=\"#cccccc\" stroke-dasharray=\"4 4\"/>\n"
         << "<line x1=\"" << number(pixel_x(0)) << "\" y1=\"" << number(pixel_y(-1)) << "\" x2=\"" << number(pixel_x(0))
         << "\" y2=\"" << number(pixel_y(1)) << "\" stroke=\"#cccccc\" stroke-dasharray=\"4 4\"/>\n</g>\n";
    out_ << "<g class=\"ticks\" fill=\"#000000\">\n";
    for (const long tick : {-1, 0, 1}) {
      out_ << "<text x=\"" << number(pixel_x(tick)) << "\" y=\"" << number(kPlotTop + kPlotSize + 16)
           << "\" text-anchor=\"middle\">" << tick << "</text>\n"
           << "<text x=\"" << number(kPlotLeft - 8) << "\" y=\"" << number(pixel_y(tick) + 4)
           << "\" text-anchor=\"end\">" << tick << "</text>\n";
    }
    const double label_y = pixel_y(0);
    out_ << "<text x=\"" << number(pixel_x(0)) << "\" y=\"" << number(kPlotTop + kPlotSize + 36)
         << "\" text-anchor=\"middle\" font-size=\"14\">" << escaped(axis_name(0)) << "</text>\n"
         << "<text x=\"" << number(kPlotLeft - 40) << "\" y=\"" << number(label_y)
         << "\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 " << number(kPlotLeft - 40) << " "
         << number(label_y) << ")\">" << escaped(axis_name(1)) << "</text>\n</g>\n";
  }

  // The ordered pair (moving, fixed) of a polygon, numbered in order of appearance.
  std::size_t ordered_pair(const ChartPolygon& polygon) {
    const auto key = std::make_pair(polygon.moving, polygon.fixed);
    const auto found = pair_index_.find(key);
    if (found != pair_index_.end()) return found->second;
    pair_index_.emplace(key, pairs_.size());
    pairs_.push_back(key);
    return pairs_.size() - 1;
  }

  void polygons() {
    out_ << "<g class=\"polytopes\" stroke-width=\"1\">\n";
    for (std::size_t r = 0; r < view_.polygons.size(); ++r) {
      const ChartPolygon& polygon = view_.polygons[r];
      if (polygon.vertices.empty()) continue;
      const std::string fill = colour(ordered_pair(polygon));
      const std::string tooltip =
          "<title>" +
          escaped("polygon " + std::to_string(r) + ": " + parts_of({polygon.moving}) + " moving against " +
                  parts_of({polygon.fixed}) + ": piece " + std::to_string(polygon.piece) + ", vertices " +
                  exact_vertices(polygon.vertices)) +
          "</title>";
      if (polygon.vertices.size() >= 3) {
        out_ << "<polygon class=\"polytope\" points=\"" << pixel_points(polygon.vertices) << "\" fill=\"" << fill
             << "\" fill-opacity=\"0.22\" stroke=\"" << fill << "\">" << tooltip << "</polygon>\n";
      } else {
        // A segment or a point: a thick stroke (a zero-length one with round
        // caps is a dot, wide enough to show around a point of the search).
        const Vector& from = polygon.vertices.front();
        const Vector& to = polygon.vertices.back();
        out_ << "<path class=\"polytope\" d=\"M " << number(pixel_x(from[0])) << " " << number(pixel_y(from[1]))
             << " L " << number(pixel_x(to[0])) << " " << number(pixel_y(to[1])) << "\" fill=\"none\" stroke=\"" << fill
             << "\" stroke-width=\"" << (polygon.vertices.size() == 1 ? 14 : 5)
             << "\" stroke-opacity=\"0.6\" stroke-linecap=\"round\">" << tooltip << "</path>\n";
      }
    }
    out_ << "</g>\n";
  }

  static std::string exact_vertices(const std::vector<Vector>& vertices) {
    std::string out;
    for (const Vector& v : vertices)
      out += (out.empty() ? "" : " ") + ("(" + v[0].to_string() + ", " + v[1].to_string() + ")");
    return out;
  }

  void points() {
    out_ << "<g class=\"points\" stroke=\"#333333\" stroke-width=\"1\">\n";
    for (const ChartPoint& point : view_.points) {
      std::string tooltip = "point " + exact_vertices({point.point}) + ", twist " + twist_text(point.twist) + ": ";
      if (point.sinks.empty()) {
        tooltip += "strongly connected, nothing moves";
      } else {
        tooltip += "not strongly connected; moves with the twist:";
        for (std::size_t i = 0; i < point.sinks.size(); ++i)
          tooltip += (i == 0 ? " " : " or ") + parts_of(point.sinks[i]);
      }
      std::string cover;
      for (const std::size_t r : point.cover) cover += (cover.empty() ? "" : ", ") + std::to_string(r);
      tooltip += " (in polygons " + (cover.empty() ? std::string("none") : cover) + ")";
      out_ << "<circle class=\"point\" cx=\"" << number(pixel_x(point.point[0])) << "\" cy=\""
           << number(pixel_y(point.point[1])) << "\" r=\"4\" fill=\""
           << (point.sinks.empty() ? kStronglyConnectedColour : kSeparatingColour) << "\"><title>" << escaped(tooltip)
           << "</title></circle>\n";
    }
    out_ << "</g>\n";
  }

  // Writes the legend and returns its lowest y. Drawn first: it numbers the
  // ordered pairs (the polygons' colours) in the polygons' order.
  double legend(std::ostream& out) {
    double y = kPlotTop;
    const auto line = [&](const std::string& text) {
      out << "<text x=\"" << number(kLegendLeft) << "\" y=\"" << number(y) << "\">" << escaped(text) << "</text>\n";
      y += kLineHeight;
    };
    const auto swatch_line = [&](const std::string& swatch, const std::string& text) {
      out << swatch << "<text x=\"" << number(kLegendLeft + 22) << "\" y=\"" << number(y) << "\">" << escaped(text)
          << "</text>\n";
      y += kLineHeight;
    };
    out << "<g class=\"legend\">\n";
    line("chart " + std::to_string(view_.chart) + ": " + names_[view_.chart] + " = 1");
    line("horizontal: " + axis_name(0) + ", vertical: " + axis_name(1));
    y += kLineHeight / 2;
    std::size_t separating = 0;
    for (const ChartPoint& point : view_.points) separating += point.sinks.empty() ? 0 : 1;
    const auto dot = [&](const char* fill) {
      return "<circle cx=\"" + number(kLegendLeft + 8) + "\" cy=\"" + number(y - 4) + "\" r=\"4\" fill=\"" + fill +
             "\" stroke=\"#333333\"/>";
    };
    swatch_line(dot(kStronglyConnectedColour),
                "strongly connected: " + std::to_string(view_.points.size() - separating) + " of the search's points");
    swatch_line(dot(kSeparatingColour), "a subset moves (see tooltip): " + std::to_string(separating));
    y += kLineHeight / 2;
    std::size_t empty = 0;
    for (const ChartPolygon& polygon : view_.polygons) {
      if (polygon.vertices.empty()) {
        ++empty;
        continue;
      }
      ordered_pair(polygon);
    }
    line("polygons: allowed twists of a body against another");
    for (std::size_t o = 0; o < pairs_.size() && o < kMaxLegendPairs; ++o) {
      const std::string swatch = "<rect x=\"" + number(kLegendLeft) + "\" y=\"" + number(y - 11) +
                                 "\" width=\"16\" height=\"12\" fill=\"" + colour(o) +
                                 "\" fill-opacity=\"0.35\" stroke=\"" + colour(o) + "\"/>";
      swatch_line(swatch, parts_of({pairs_[o].first}) + " against " + parts_of({pairs_[o].second}));
    }
    if (pairs_.size() > kMaxLegendPairs)
      line("... and " + std::to_string(pairs_.size() - kMaxLegendPairs) + " more ordered pairs");
    line(std::to_string(view_.polygons.size() - empty) + " drawn, " + std::to_string(empty) + " empty in this chart");
    out << "</g>\n";
    return y;
  }

  const ChartView& view_;
  const std::vector<std::string>& part_names_;
  std::vector<std::string> names_;  // twist components
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> pair_index_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::ostringstream out_;
};

}  // namespace

std::string chart_svg(const ChartView& view, const std::vector<std::string>& part_names, const std::string& title) {
  return ChartPicture(view, part_names).draw(title);
}

}  // namespace interlock
