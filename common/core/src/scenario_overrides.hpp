// `--set dotted.key=value`: merged into the scenario's YAML tree before it is read, so an
// override is checked exactly like the file's own keys (errors name the override).
#pragma once

#include <string>

#include "grf/yaml_read.hpp"

namespace grf {

// Merges one "dotted.key=value" into `root` and records it in `src` (for error locations).
void applyOverride(YAML::Node& root, const std::string& text, yaml::Source& src);

}  // namespace grf
