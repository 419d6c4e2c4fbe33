#include "io/csv.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "crossdyn/engine.hpp"
#include "io/interrupt.hpp"

namespace crossdyn::io {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

std::vector<std::string> numbered(const std::string& prefix, int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

std::string format_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

CsvTable read_csv(const std::string& path, const std::vector<std::string>& expected) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (path != "-") {
    file.open(path);
    if (!file) throw InputError(path + ": cannot open input file");
    in = &file;
  }
  CsvTable table;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(*in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(line);
    const std::string at = path + ":" + std::to_string(line_no);
    if (!have_header) {
      if (cells != expected)
        throw InputError(at + ": header is '" + join(cells) + "', expected '" + join(expected) + "'");
      table.header = cells;
      have_header = true;
      continue;
    }
    if (cells.size() != expected.size())
      throw InputError(at + ": " + std::to_string(cells.size()) + " columns, expected " +
                       std::to_string(expected.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& text = cells[c];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size())
        throw InputError(at + ": column " + expected[c] + ": '" + text + "' is not a number");
      if (!std::isfinite(v) || errno == ERANGE)
        throw InputError(at + ": column " + expected[c] + ": '" + text + "' is not a finite number");
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  if (!have_header) throw InputError(path + ": empty file, expected header '" + join(expected) + "'");
  return table;
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") {
    file_ = stdout;
    return;
  }
  tmp_ = path + ".tmp-" + std::to_string(::getpid());
  install_interrupt_handler();  // an interrupted run removes tmp_ (io/interrupt.hpp)
  register_temp_file(tmp_);
  file_ = std::fopen(tmp_.c_str(), "w");
  if (!file_) unregister_temp_file(tmp_);
  if (!file_) throw InputError(path + ": cannot write output file (" + std::strerror(errno) + ")");
}

OutputFile::~OutputFile() {
  if (file_ && file_ != stdout) {
    std::fclose(file_);
    if (!committed_) std::remove(tmp_.c_str());
  }
  if (!tmp_.empty()) unregister_temp_file(tmp_);
}

void OutputFile::write_row(const std::vector<std::string>& cells) {
  std::string line = join(cells);
  line += '\n';
  std::fwrite(line.data(), 1, line.size(), file_);
}

void OutputFile::write_row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(format_number(v));
  write_row(cells);
}

void OutputFile::commit() {
  if (file_ == stdout) {
    std::fflush(stdout);
    return;
  }
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  std::fclose(file_);
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw InputError(path_ + ": could not write output file");
  }
  committed_ = true;
}

}  // namespace crossdyn::io
