#include "report/plots.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "report/format.hpp"

namespace crossdyn::report {
namespace {

// One colour per engine, the same in every plot (colour-blind-friendly
// first); beyond 10 engines the dash pattern changes too.
const char* kColors[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00",
                         "#56b4e9", "#000000", "#8c564b", "#7f7f7f", "#bcbd22"};
constexpr int kNumColors = 10;

std::string colour(int c) {
  if (c < 0) return "lc rgb '#999999'";
  return "lc rgb '" + std::string(kColors[c % kNumColors]) + "' dt " + std::to_string(c / kNumColors % 5 + 1);
}

// Earlier curves are drawn wider, so a later curve on top of an identical
// one (two engines that agree) leaves the first visible around it.
std::string widths(std::size_t i, bool points) {
  char buf[64];
  const double lw = std::max(1.2, 3.4 - 0.5 * static_cast<double>(i));
  const double ps = std::max(0.5, 1.5 - 0.2 * static_cast<double>(i));
  std::snprintf(buf, sizeof buf, points ? " lw %.1f ps %.1f" : " lw %.1f", lw, ps);
  return buf;
}

std::string y_expr(const Curve& c, bool logy) {
  const std::string col = "$" + std::to_string(c.y);
  const std::string v = c.abs_y ? "abs(" + col + ")" : col;
  return logy ? "(fl(" + v + "))" : "(" + v + ")";
}

}  // namespace

std::string palette_colour(int c) { return c < 0 ? "#999999" : kColors[c % kNumColors]; }

std::string script_path(const Plot& p) { return "plots/" + p.name + ".gp"; }
std::string image_path(const Plot& p) { return "plots/" + p.name + ".svg"; }

std::string gnuplot_script(const Plot& p) {
  std::ostringstream s;
  s << "# crossdyn report plot: " << one_line(p.title) << "\n"
    << "# Run from the report directory: gnuplot " << script_path(p) << "\n"
    << "set terminal svg size " << p.width << "," << p.height
    << " dynamic noenhanced font 'sans,12' background '#ffffff'\n"
    << "set encoding utf8\n"
    << "set output " << gnuplot_quote(image_path(p)) << "\n"
    << "set datafile separator ','\n"
    << "F = " << exact_number(kLogFloor) << "  # log-axis floor: smaller values (and zeros) are drawn here\n"
    << "fl(y) = (y != y) ? NaN : (y > F ? y : F)\n"
    << "set title " << gnuplot_quote(p.title) << "\n"
    << "set xlabel " << gnuplot_quote(p.xlabel) << "\n"
    << "set ylabel " << gnuplot_quote(p.ylabel) << "\n"
    << "set key outside below center horizontal Left reverse noenhanced maxcols 3 spacing 1.1\n"
    << "set grid xtics ytics lc rgb '#dddddd'\n";
  if (p.logy)
    s << "set logscale y\nset format y '%.0e'\nset mytics 1  # no minor ticks: a decade per major tick\n";
  if (p.logx && p.xticks_plain)
    s << "set logscale x 2\nset format x '%g'\nset mxtics 1\n";
  else if (p.logx)
    s << "set logscale x\nset format x '%.0e'\nset mxtics 1\n";
  if (!std::isnan(p.xmin) && !std::isnan(p.xmax))
    s << "set xrange [" << exact_number(p.xmin) << ":" << exact_number(p.xmax) << "]\n";

  std::vector<std::string> items;
  if (!p.bars.columns.empty()) {
    s << "set style data histograms\n"
      << "set style histogram clustered gap 1\n"
      << "set style fill solid 0.85 border -1\n"
      << "set boxwidth 0.9 relative\n"
      << "set xtics noenhanced\n";
    if (p.logy) s << "set yrange [F:*]  # bars rise from the floor\n";
    for (std::size_t i = 0; i < p.bars.columns.size(); ++i) {
      const std::string file = i == 0 ? gnuplot_quote(p.bars.data) : "''";
      std::string item = file + " skip 1 using " +
                         (p.logy ? "(fl($" + std::to_string(p.bars.columns[i]) + "))"
                                 : "" + std::to_string(p.bars.columns[i])) +
                         (i == 0 ? ":xtic(1)" : "") + " lc rgb '" +
                         kColors[std::max(0, p.bars.colors[i]) % kNumColors] + "' title " +
                         gnuplot_quote(p.bars.titles[i]);
      items.push_back(item);
    }
  } else {
    for (std::size_t i = 0; i < p.curves.size(); ++i) {
      const Curve& c = p.curves[i];
      items.push_back(gnuplot_quote(c.data) + " skip 1 using " + std::to_string(c.x) + ":" +
                      y_expr(c, p.logy) + (c.points ? " with linespoints pt 7 " : " with lines ") +
                      colour(c.color) + widths(i, c.points) + " title " + gnuplot_quote(c.title));
    }
    for (const HLine& h : p.hlines)
      items.push_back((p.logy ? "fl(" + exact_number(h.y) + ")" : exact_number(h.y)) +
                      " with lines dt 2 lw 1.4 lc rgb '#444444' title " + gnuplot_quote(h.title));
    for (const SlopeLine& l : p.slopes)
      items.push_back(exact_number(l.y0) + "*(x/" + exact_number(l.x0) + ")**" + exact_number(l.order) +
                      " with lines dt 3 lw 2 lc rgb '#000000' title " + gnuplot_quote(l.title));
  }
  s << "plot \\\n";
  for (std::size_t i = 0; i < items.size(); ++i)
    s << "  " << items[i] << (i + 1 < items.size() ? ", \\\n" : "\n");
  return s.str();
}

}  // namespace crossdyn::report
