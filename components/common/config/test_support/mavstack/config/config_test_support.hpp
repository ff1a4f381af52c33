#pragma once
// For config loader tests: the ConfigError a loader throws for a YAML document.
#include <gtest/gtest.h>

#include <string>

#include "mavstack/config/config_node.hpp"

namespace mavstack::config {
/// The ConfigError of `load(ConfigNode of doc)`; fails the calling test if none is thrown.
template <class Loader>
ConfigError config_error_of(Loader load, const std::string& doc, const std::string& name) {
  try {
    load(ConfigNode::load_string(doc, name));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << doc;
  return ConfigError(name, 0, 0, "", "<none>");
}
}  // namespace mavstack::config
