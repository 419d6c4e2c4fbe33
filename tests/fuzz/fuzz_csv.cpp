// libFuzzer target: the CSV reader (src/io/csv.cpp). The expected header is
// the input's own first line (up to 64 columns), so most inputs get past
// the header and the rows are what is fuzzed; a header that does not match
// is exercised by the inputs whose first line is blank. Bad input must come
// back as an InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"
#include "fuzz_input.hpp"
#include "io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> expected;
  {
    std::istringstream first(text.substr(0, text.find('\n')));
    std::string cell;
    while (expected.size() < 64 && std::getline(first, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r");
      const auto e = cell.find_last_not_of(" \t\r");
      expected.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
  }
  if (expected.empty()) expected = {"q1", "q2", "q3"};
  const std::string path = crossdyn::fuzz::write_input("fuzz.csv", data, size);
  try {
    const crossdyn::io::CsvTable t = crossdyn::io::read_csv(path, expected);
    for (const auto& row : t.rows)
      if (row.size() != expected.size()) __builtin_trap();  // the reader's promise
  } catch (const crossdyn::InputError&) {
  }
  return 0;
}
