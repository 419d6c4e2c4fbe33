// strip_volatile RESULTS.json | JUNIT.xml: writes the document without its
// volatile fields (results::strip_volatile and strip_volatile_junit, the
// one place that knows them; docs/results-format.md) to standard output,
// results.json as one canonical dump, so two runs compare with `cmp`.
// Exit 2 on unreadable input.
#include <fstream>
#include <iostream>
#include <sstream>

#include "results/document.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: strip_volatile RESULTS.json | JUNIT.xml\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "strip_volatile: " << argv[1] << ": cannot read\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().rfind("<?xml", 0) == 0) {  // write_junit's first line
    std::cout << crossdyn::results::strip_volatile_junit(text.str());
    return 0;
  }
  try {
    std::cout << crossdyn::results::strip_volatile(crossdyn::results::Json::parse(text.str())).dump(1)
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "strip_volatile: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}
