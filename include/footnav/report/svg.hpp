// Small building blocks of the SVG that footnav draws: escaping, compact numbers, axes with
// "nice" ticks (1, 2, 5 x 10^k) and a plot frame that maps data to pixels. SVG is written as
// text so that the same markup serves a stand-alone .svg file and an HTML page.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace footnav::report {

struct Point2 {
  double x = 0, y = 0;
};

/// Text for XML character data and attribute values (& < > " ').
std::string xml_escape(std::string_view text);

/// A number with at most `digits` decimals and no trailing zeros ("12.5", "-3", "0").
std::string num(double v, int digits = 1);

/// About `count` round tick values covering [lo, hi] (step 1, 2 or 5 x 10^k).
std::vector<double> nice_ticks(double lo, double hi, int count = 6);
/// The round length (1, 2 or 5 x 10^k) not above `at_most`, for scale bars.
double nice_length(double at_most);

/// A rectangle of the drawing and the data ranges it shows. y grows upwards in data and
/// downwards in pixels, as in SVG.
struct PlotFrame {
  double left = 0, top = 0, width = 100, height = 100;  ///< px
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;        ///< data units
  bool y_log = false;                                  ///< log10 y axis (y_lo > 0)

  double px(double x) const;
  double py(double y) const;
};

/// Grid, ticks, tick labels and axis titles of a frame, appended to `out`.
void draw_axes(std::string& out, const PlotFrame& f, std::string_view x_title,
               std::string_view y_title);

/// The opening <svg> tag of a plot: size, viewBox, id and classes.
std::string svg_open(double w, double h, const std::string& id, const std::string& cls);

/// A series drawn in a frame: bucketed to 2 values per pixel column when long, broken at
/// non-finite values, then simplified.
void append_series(std::string& out, const PlotFrame& f, const std::vector<double>& t,
                   const std::vector<double>& v, std::string_view attrs);

/// A row of legend entries from (x, y): each a short line in its style and the label.
void legend(std::string& out, double x, double y,
            const std::vector<std::pair<std::string, std::string>>& items);

/// A top view's scale bar (bottom left, inside the frame) and north arrow (top right), for a
/// view of `scale` px per metre.
void scale_bar_and_north(std::string& out, const PlotFrame& f, double scale);

/// `points` as one <path> with attributes `attrs`; a non-finite point breaks the line.
void append_path(std::string& out, const std::vector<Point2>& points_px, std::string_view attrs);

}  // namespace footnav::report
