#pragma once

#include <string>

#include "mavstack/allocation/geometry.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::allocation {

// Built-in layouts have no parameters of their own; a `params` map is then a mistake.
inline void reject_params(const GeometryParams& params, const std::string& name) {
  params.allocation.check(!params.allocation.has("params"), "params",
                          "geometry '" + name + "' takes no params");
}

}  // namespace mavstack::allocation
