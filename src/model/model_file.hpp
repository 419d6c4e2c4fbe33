// Reading an arm from a model file (YAML, see docs/conventions.md).
#pragma once

#include <string>

#include "crossdyn/arm.hpp"

namespace crossdyn {

// How far from 1 the length of a joint axis given as a vector may be [1].
// The loader accepts such a vector and scales it to length 1; named axes
// (x, y, z) are stored exactly.
inline constexpr double kAxisUnitTolerance = 1e-9;

// Loads and validates a model file. Throws InputError naming the file, the
// line and the field for anything the contract does not allow.
Arm load_arm_file(const std::string& path);

// Same, from text; `source` names it in messages (a file path or "<string>").
// `default_name` is used when the text has no `name:`.
Arm parse_arm_yaml(const std::string& text, const std::string& source, const std::string& default_name);

// Checks the values of an arm built in code (links count, finiteness, signs,
// unit joint axes).
// Throws InputError naming the field.
void validate_arm(const Arm& arm, const std::string& source);

}  // namespace crossdyn

namespace crossdyn {
// The contract's default arm (models/arm3.yaml; a test keeps them equal).
// Used where an engine must be built without a model file (`crossdyn engines`).
Arm default_arm();
}  // namespace crossdyn
