// libFuzzer target: the suite loader (src/harness/suite.cpp and
// suite_reader.cpp, every scenario unit's keys) on any bytes, read from a
// file in a scratch directory whose models/ is the repository's. Bad input
// must come back as an InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "crossdyn/engine.hpp"
#include "fuzz_input.hpp"
#include "harness/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = crossdyn::fuzz::write_input("suites/fuzz.yaml", data, size);
  try {
    (void)crossdyn::harness::load_suite(path);
  } catch (const crossdyn::InputError&) {
  }
  return 0;
}
