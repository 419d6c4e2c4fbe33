// report.md: GitHub-flavoured Markdown, images and data beside it by
// relative path, so it renders on a code-hosting site.
#include <cctype>
#include <sstream>

#include "report/document.hpp"

namespace crossdyn::report {
namespace {

// Text safe in a Markdown paragraph or table cell.
std::string md_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '|': o += "\\|"; break;
      case '*': o += "\\*"; break;
      case '\\': o += "\\\\"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '`': o += "\\`"; break;
      case '[': o += "\\["; break;
      case ']': o += "\\]"; break;
      case '\n':
      case '\r': o += ' '; break;
      default: o += c;
    }
  }
  return o;
}

std::string cell(const Cell& c) {
  const std::string t =
      c.link.empty() ? md_escape(c.text) : "[" + md_escape(c.text) + "](#" + markdown_anchor(c.link) + ")";
  switch (c.mark) {
    case Mark::pass: return "✓ " + t;
    case Mark::fail: return "**✗ " + t + "**";
    case Mark::unresolved: return "**? " + t + "**";
    case Mark::skip: return "– " + t;
    case Mark::na: return "_" + t + "_";
    case Mark::overridden: return "**" + t + "**";
    case Mark::none: break;
  }
  return t;
}

}  // namespace

std::string markdown_anchor(const std::string& heading) {
  // GitHub: lower case; letters, digits, '-', '_' and non-ASCII kept;
  // spaces become '-'; other punctuation dropped.
  std::string o;
  for (char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80 || std::isalnum(u) || c == '-' || c == '_')
      o += static_cast<char>(std::tolower(u));
    else if (c == ' ')
      o += '-';
  }
  return o;
}

std::string render_markdown(const Document& doc) {
  std::ostringstream o;
  for (const Block& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        o << std::string(static_cast<std::size_t>(b.level), '#') << " " << md_escape(b.text) << "\n\n";
        break;
      case Block::Kind::paragraph: o << md_escape(b.text) << "\n\n"; break;
      case Block::Kind::code: o << "```\n" << b.text << "\n```\n\n"; break;
      case Block::Kind::list:
        for (const std::string& item : b.items) o << "- " << md_escape(item) << "\n";
        o << "\n";
        break;
      case Block::Kind::table: {
        const Table& t = b.table;
        // GitHub renders a table inside <details> when blank lines surround it.
        if (b.collapsed) o << "<details>\n<summary>" << md_escape(b.text) << "</summary>\n\n";
        o << "|";
        for (const std::string& h : t.header) o << " " << md_escape(h) << " |";
        o << "\n|";
        for (std::size_t i = 0; i < t.header.size(); ++i) o << "---|";
        o << "\n";
        for (const auto& row : t.rows) {
          o << "|";
          for (std::size_t i = 0; i < t.header.size(); ++i)
            o << " " << (i < row.size() ? cell(row[i]) : "") << " |";
          o << "\n";
        }
        o << "\n";
        if (b.collapsed) o << "</details>\n\n";
        break;
      }
      case Block::Kind::figure: {
        const Figure& f = b.figure;
        for (const std::string& image : f.images) o << "![" << md_escape(f.title) << "](" << image << ")\n";
        o << "\n" << md_escape(f.caption);
        if (!f.data.empty() || !f.scripts.empty()) {  // an animation has neither (animation.hpp)
          o << " Data:";
          for (const std::string& d : f.data) o << " [" << md_escape(d) << "](" << d << ")";
          o << "; " << (f.scripts.size() > 1 ? "scripts" : "script") << ":";
          for (const std::string& sc : f.scripts) o << " [" << md_escape(sc) << "](" << sc << ")";
          o << ".";
        } else {
          for (const std::string& image : f.images)
            o << " File: [" << md_escape(image) << "](" << image << ").";
        }
        o << "\n\n";
        break;
      }
    }
  }
  return o.str();
}

}  // namespace crossdyn::report
