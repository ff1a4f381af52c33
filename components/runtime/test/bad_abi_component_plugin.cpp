// A component plugin built against another component ABI: it must be refused at load time.
#include "mavstack/runtime/component.hpp"

extern "C" __attribute__((visibility("default"))) int mavstack_register_components(
    mavstack::runtime::ComponentRegistry* /*registry*/, int /*host_abi_version*/) {
  return mavstack::runtime::kComponentAbiVersion + 1;
}
