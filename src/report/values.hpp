// Inputs as a reader wants them: numbers in the shortest form that reads
// back exactly, and "overridden" decided by value, not by spelling. The
// adapters print their settings as text (some with 17 digits, some with
// units or brackets); the report only tidies and compares that text.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace crossdyn::report {

// The shortest decimal that parses back to exactly `v` (std::to_chars):
// -9.81, 0.04, 1e-10, 1e+30; "nan", "inf", "-inf" when not finite.
std::string shortest_number(double v);

// `text` with every decimal number that has a fraction or exponent
// ("-9.8100000000000005", "0.040000000000000001") rewritten in its shortest
// round-trip form; everything else (words, units, integers) as it was.
std::string tidy_numbers(const std::string& text);

// The numbers of `text` when it holds nothing else but separators (spaces,
// commas, brackets) and an optional trailing unit word: "0 -9.81 0",
// "(0, -9.81, 0) m/s^2", "0,-9.81,0", "1e+30", "inf". Otherwise nullopt.
struct NumberList {
  std::vector<double> values;
  std::string unit;  // "" or the trailing word
};
std::optional<NumberList> number_list(const std::string& text);

// Whether crossdyn's value differs from the engine's default. Both parse
// as number lists: compared as numbers, element-wise, a single default
// standing for every element ("0 0 0" against "0" is the default). Same
// text: not overridden. Otherwise the adapter's own judgement, `declared`.
bool overridden_by_value(const std::string& used, const std::string& engine_default, bool declared);

}  // namespace crossdyn::report
