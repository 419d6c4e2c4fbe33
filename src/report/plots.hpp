// What one plot shows, and the gnuplot script that draws it. Paths are
// relative to the report directory, where gnuplot runs.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace crossdyn::report {

// Zero cannot sit on a log axis: values below this are drawn at it (captions say so).
constexpr double kLogFloor = 1e-17;

struct Curve {
  std::string title;    // legend entry
  std::string data;     // CSV file (one header line, then numbers; "nan" = missing)
  int x = 1, y = 2;     // 1-based columns
  bool abs_y = false;   // plot |y| (signed drifts on a log axis)
  bool points = false;  // markers at the samples (sweeps), else a line
  int color = -1;       // the engine's colour (its place in its family), -1 grey
  std::string engine;   // the run drawn, "" for a reference curve (drawn in every panel)
};

// y = value, a dashed horizontal line (the reference's own error).
struct HLine {
  std::string title;
  double y = 0;
};

// y = y0 (x / x0)^order, a dotted guide line (the expected convergence order).
struct SlopeLine {
  std::string title;
  double x0 = 1, y0 = 1, order = 1;
};

// Clustered bars: categories in column 1 of `data`, one bar series per column.
struct Bars {
  std::string data;
  std::vector<int> columns;
  std::vector<std::string> titles;
  std::vector<int> colors;  // as Curve::color
};

struct Plot {
  Plot(std::string name_, std::string title_, std::string xlabel_, std::string ylabel_)
      : name(std::move(name_)),
        title(std::move(title_)),
        xlabel(std::move(xlabel_)),
        ylabel(std::move(ylabel_)) {}
  std::string name;  // file stem: plots/NAME.gp, plots/NAME.svg
  std::string title, xlabel, ylabel, caption;
  // Panels of one figure (small multiples, one per engine family) share
  // `figure` (the spec's name); `panel` names the family, "" for a lone plot.
  std::string figure, panel;
  int width = 960, height = 560;  // pixels
  bool logx = false, logy = true;
  bool xticks_plain = false;      // a log x axis in powers of 2, labelled 2, 4, 8 (arm sizes), not 1e+01
  double xmin = NAN, xmax = NAN;  // explicit x range, else autoscale
  std::vector<Curve> curves;
  std::vector<HLine> hlines;
  std::vector<SlopeLine> slopes;
  Bars bars;  // used when bars.columns is not empty (then curves are ignored)
};

// The plots' colour `c` (Curve::color) as "#rrggbb"; grey for c < 0.
std::string palette_colour(int c);

std::string script_path(const Plot& p);  // plots/NAME.gp
std::string image_path(const Plot& p);   // plots/NAME.svg
std::string gnuplot_script(const Plot& p);

}  // namespace crossdyn::report
