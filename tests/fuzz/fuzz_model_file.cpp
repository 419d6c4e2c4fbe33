// libFuzzer target: the model loader (src/model/model_file.cpp) on any
// bytes. Bad input must come back as an InputError (exit 2 in the CLI);
// anything else (another exception, a crash, a leak, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "crossdyn/engine.hpp"
#include "model/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const crossdyn::Arm arm = crossdyn::parse_arm_yaml(text, "fuzz.yaml", "fuzz");
    crossdyn::validate_arm(arm, "fuzz.yaml");  // what it accepted must be valid
  } catch (const crossdyn::InputError&) {
  }
  return 0;
}
