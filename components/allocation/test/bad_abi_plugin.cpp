// A plugin built against another geometry ABI: it must be refused at load time.
#include "mavstack/allocation/geometry_registry.hpp"

extern "C" __attribute__((visibility("default"))) int mavstack_register_geometries(
    mavstack::allocation::GeometryRegistry* /*registry*/, int /*host_abi_version*/) {
  return mavstack::allocation::kGeometryAbiVersion + 1;
}
