// The error of a scenario or experiment file: "where: key: what" (grf/yaml_read.hpp).
#pragma once

#include <stdexcept>

namespace grf {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grf
