// Small text helpers shared by the report's writers.
#pragma once

#include <string>

#include "results/engine_json.hpp"

namespace crossdyn::report {

using results::Json;

// A number for a table: 3 significant digits ("1.23e-05"); "—" for null.
std::string short_number(const Json& v);
std::string short_number(double v);
// A number that reads back exactly (17 significant digits), "nan" if not finite.
std::string exact_number(double v);
// A JSON value as one line of text: strings bare, numbers short, arrays "[a, b]".
std::string brief(const Json& v);
// j[key] as text: a string bare, anything else brief(); `fallback` when j is
// not an object or has no such key (or it is null).
std::string field_text(const Json& j, const char* key, const std::string& fallback = "");
// A name safe in a file name: [A-Za-z0-9._-], everything else '_'; at most 96
// characters (a longer one: its first 80 and a hash of the whole).
std::string file_stem(const std::string& name);
// Text with every newline and carriage return replaced by a space: safe in
// a one-line comment of a script (a newline would start a command).
std::string one_line(const std::string& s);
// A string as a gnuplot single-quoted literal ('' for ', newlines dropped).
std::string gnuplot_quote(const std::string& s);
// A CSV field, quoted if it holds a comma, quote or newline.
std::string csv_field(const std::string& s);
std::string base64(const std::string& bytes);
std::string html_escape(const std::string& s);

}  // namespace crossdyn::report
