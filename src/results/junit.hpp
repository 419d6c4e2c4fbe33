// Writers for a results document: JUnit XML (one testcase per engine x
// scenario x check) and the plain-text table validate prints.
#pragma once

#include <ostream>
#include <string>

#include "results/engine_json.hpp"

namespace crossdyn::results {

void write_junit(const Json& results, std::ostream& out);
void write_table(const Json& results, std::ostream& out);
// Text safe inside XML/HTML content and attribute values (&, <, >, quotes;
// control characters other than newline and tab become spaces).
std::string xml_escape(const std::string& s);
// 3 significant digits for tables; "-" for null.
std::string short_number(const Json& v);

}  // namespace crossdyn::results
