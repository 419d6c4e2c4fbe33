// index.html: one self-contained file. CSS inline, plots embedded as
// data: URIs; no script, no external reference, so it opens from disk offline.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "report/document.hpp"
#include "report/format.hpp"

namespace crossdyn::report {
namespace {

const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; margin: 2em auto;
       max-width: 1360px; padding: 0 1em; color: #1b1f24; line-height: 1.45; }
h1 { border-bottom: 2px solid #d0d7de; padding-bottom: .3em; }
h2 { border-bottom: 1px solid #d0d7de; padding-bottom: .2em; margin-top: 2em; }
h4 { margin-bottom: .3em; }
.scroll { overflow-x: auto; margin: .6em 0 1em; }
table { border-collapse: collapse; font-size: 0.86em; }
th, td { border: 1px solid #d0d7de; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f3f4f6; }
tr:nth-child(even) td { background: #fafbfc; }
td.pass { color: #116329; }
td.fail { background: #ffd7d5 !important; color: #82071e; font-weight: bold; }
td.unresolved { background: #fff1c2 !important; color: #6b4b00; font-weight: bold; }
td.skip { color: #6e7781; }
td.na { color: #6e7781; font-style: italic; }
td.overridden { background: #ddf4ff !important; font-weight: bold; }
td[title] { cursor: help; }
figure { margin: 1.2em 0 2em; }
figure img { max-width: 100%; height: auto; border: 1px solid #d0d7de; }
.panels { display: flex; flex-wrap: wrap; gap: 8px; }
.panels img { max-width: calc(33.3% - 8px); }
td a { color: inherit; text-decoration: none; display: block; }
td a:hover { text-decoration: underline; }
table.matrix { font-size: 0.78em; }
table.matrix td, table.matrix th { white-space: nowrap; padding: 2px 5px; }
details > summary { cursor: pointer; font-weight: 600; margin: .4em 0; }
figcaption { font-size: 0.9em; color: #444c56; max-width: 960px; }
figcaption code, p code { font-size: 0.95em; }
pre { background: #f6f8fa; padding: .7em; overflow-x: auto; }
)";

const char* mark_class(Mark m) {
  switch (m) {
    case Mark::pass: return "pass";
    case Mark::fail: return "fail";
    case Mark::skip: return "skip";
    case Mark::unresolved: return "unresolved";
    case Mark::na: return "na";
    case Mark::overridden: return "overridden";
    case Mark::none: break;
  }
  return "";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the plot image");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void table(std::ostringstream& o, const Table& t) {
  o << "<div class=\"scroll\"><table" << (t.compact ? " class=\"matrix\"" : "") << ">\n<tr>";
  for (const std::string& h : t.header) o << "<th>" << html_escape(h) << "</th>";
  o << "</tr>\n";
  for (const auto& row : t.rows) {
    o << "<tr>";
    for (const Cell& c : row) {
      o << "<td";
      if (const char* cls = mark_class(c.mark); *cls) o << " class=\"" << cls << "\"";
      if (!c.note.empty()) o << " title=\"" << html_escape(c.note) << "\"";
      const std::string symbol = !t.compact                   ? ""
                                 : c.mark == Mark::pass       ? "✓ "
                                 : c.mark == Mark::fail       ? "✗ "
                                 : c.mark == Mark::unresolved ? "? "
                                                              : "";
      if (c.link.empty())
        o << ">" << symbol << html_escape(c.text) << "</td>";
      else
        o << "><a href=\"#" << html_anchor(c.link) << "\">" << symbol << html_escape(c.text) << "</a></td>";
    }
    o << "</tr>\n";
  }
  o << "</table></div>\n";
}

}  // namespace

std::string html_anchor(const std::string& heading) { return file_stem(heading); }

std::string render_html(const Document& doc, const std::string& dir) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << html_escape(doc.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  for (const Block& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::heading: {
        const std::string tag = "h" + std::to_string(b.level);
        o << "<" << tag << " id=\"" << html_anchor(b.text) << "\">" << html_escape(b.text) << "</" << tag
          << ">\n";
        break;
      }
      case Block::Kind::paragraph: o << "<p>" << html_escape(b.text) << "</p>\n"; break;
      case Block::Kind::code: o << "<pre><code>" << html_escape(b.text) << "</code></pre>\n"; break;
      case Block::Kind::list:
        o << "<ul>\n";
        for (const std::string& item : b.items) o << "<li>" << html_escape(item) << "</li>\n";
        o << "</ul>\n";
        break;
      case Block::Kind::table:
        if (b.collapsed) o << "<details>\n<summary>" << html_escape(b.text) << "</summary>\n";
        table(o, b.table);
        if (b.collapsed) o << "</details>\n";
        break;
      case Block::Kind::figure: {
        const Figure& f = b.figure;
        o << "<figure>\n" << (f.images.size() > 1 ? "<div class=\"panels\">\n" : "");
        for (const std::string& image : f.images)
          o << "<img alt=\"" << html_escape(f.title) << "\" src=\"data:image/svg+xml;base64,"
            << base64(read_file(dir + "/" + image)) << "\">\n";
        o << (f.images.size() > 1 ? "</div>\n" : "") << "<figcaption>" << html_escape(f.caption);
        if (!f.data.empty() || !f.scripts.empty()) {  // an animation has neither (animation.hpp)
          o << " Data:";
          for (const std::string& d : f.data) o << " <code>" << html_escape(d) << "</code>";
          o << "; " << (f.scripts.size() > 1 ? "scripts" : "script") << ":";
          for (const std::string& sc : f.scripts) o << " <code>" << html_escape(sc) << "</code>";
          o << " (beside this report).";
        } else {
          for (const std::string& image : f.images) o << " File: <code>" << html_escape(image) << "</code>.";
        }
        o << "</figcaption>\n</figure>\n";
        break;
      }
    }
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace crossdyn::report
