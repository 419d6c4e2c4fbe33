// A report as plain content: headings, paragraphs, tables, figures. Built once
// from the results (content.cpp) and rendered twice, as HTML (html.cpp) and as
// Markdown (markdown.cpp), so the two never disagree.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crossdyn::report {

// How a table cell is highlighted.
enum class Mark { none, pass, fail, skip, unresolved, na, overridden };

// The mark of a check's status in results.json ("pass", "fail", "skip",
// "missing", "unresolved"); none for anything else.
inline Mark mark_of(const std::string& status) {
  if (status == "pass") return Mark::pass;
  if (status == "fail") return Mark::fail;
  if (status == "skip" || status == "missing") return Mark::skip;
  if (status == "unresolved") return Mark::unresolved;
  return Mark::none;
}

struct Cell {
  Cell(std::string text_ = "", Mark mark_ = Mark::none, std::string note_ = "", std::string link_ = "")
      : text(std::move(text_)), mark(mark_), note(std::move(note_)), link(std::move(link_)) {}
  std::string text;
  Mark mark = Mark::none;
  std::string note;  // why (a check's reason, an n/a's cause): hover text in HTML
  std::string link;  // the text of a heading this cell links to, or ""
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  bool compact = false;  // a matrix: small type, no wrapping, verdict symbols (✓ ✗ ?) in HTML too
};

// A plot: its image and data files, paths relative to the report directory.
// Small multiples (one panel per engine family) have several images.
struct Figure {
  std::string title, caption;
  std::vector<std::string> images;
  std::vector<std::string> data;     // CSVs plotted
  std::vector<std::string> scripts;  // the gnuplot scripts that drew them
};

struct Block {
  enum class Kind { heading, paragraph, table, figure, code, list };
  Kind kind = Kind::paragraph;
  int level = 2;                   // heading level, 1 = the title
  std::string text;                // heading, paragraph or code text
  std::vector<std::string> items;  // list items
  Table table;
  Figure figure;

  bool collapsed = false;  // table: shown folded (HTML <details>), `text` its summary line

  Block(Kind k, int lvl = 0, std::string txt = "") : kind(k), level(lvl), text(std::move(txt)) {}
};

struct Document {
  std::string title;
  std::vector<Block> blocks;

  void heading(int level, std::string text) {
    blocks.push_back({Block::Kind::heading, level, std::move(text)});
  }
  void paragraph(std::string text) { blocks.push_back({Block::Kind::paragraph, 0, std::move(text)}); }
  void code(std::string text) { blocks.push_back({Block::Kind::code, 0, std::move(text)}); }
  void list(std::vector<std::string> items) {
    Block b{Block::Kind::list};
    b.items = std::move(items);
    blocks.push_back(std::move(b));
  }
  void table(Table t) {
    Block b{Block::Kind::table};
    b.table = std::move(t);
    blocks.push_back(std::move(b));
  }
  // A table folded away under a one-line summary (HTML <details>; Markdown too).
  void collapsed_table(std::string summary, Table t) {
    Block b{Block::Kind::table, 0, std::move(summary)};
    b.table = std::move(t);
    b.collapsed = true;
    blocks.push_back(std::move(b));
  }
  void figure(Figure f) {
    Block b{Block::Kind::figure};
    b.figure = std::move(f);
    blocks.push_back(std::move(b));
  }
};

// Renderers. `dir` is the report directory, for reading the plot images that
// the HTML embeds (as data: URIs, so index.html stands alone).
std::string render_html(const Document& doc, const std::string& dir);
std::string render_markdown(const Document& doc);

// A heading's anchor: in index.html (file_stem of its text) and as GitHub
// derives it for report.md (lower case, punctuation dropped, spaces to '-').
std::string html_anchor(const std::string& heading);
std::string markdown_anchor(const std::string& heading);

}  // namespace crossdyn::report
