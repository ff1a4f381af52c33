#pragma once
// The component types built into mavstack (components/builtin/builtin.cpp): the one place that knows every
// component, above all of them and above the runtime that hosts them.
#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
/// Every component type built into mavstack, in one greppable list.
void register_builtin_components(ComponentRegistry& registry);
/// The registry with the built-ins.
const ComponentRegistry& builtin_registry();
}  // namespace mavstack::runtime
