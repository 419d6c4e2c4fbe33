// CSV in and out, as the contract fixes them: a header row naming the
// columns, one state per row, numbers written with 17 significant digits so
// they read back bit for bit.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace crossdyn::io {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // every row has header.size() numbers
};

// Reads a CSV whose header must equal `expected` (names compared after
// trimming spaces). Throws InputError naming the file, line and column on an
// unreadable file, a wrong header, a wrong column count or a non-finite or
// malformed number. "-" reads standard input.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& expected);

// "q1".."qN" style names: prefix1 .. prefixN.
std::vector<std::string> numbered(const std::string& prefix, int n);

// The shortest text that reads back as exactly x ("%.17g").
std::string format_number(double x);

// Writes to a temporary file beside `path` and renames it over `path` on
// commit(), so a failed run never leaves a half-written output. An empty
// path or "-" means standard output (written through directly).
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write_row(const std::vector<std::string>& cells);
  void write_row(const std::vector<double>& values);
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace crossdyn::io
