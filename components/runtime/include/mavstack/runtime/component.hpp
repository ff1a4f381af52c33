#pragma once
// A component is "load config, build the pure core, wire readers to core calls, publish outputs".
// The host process creates components by type name from a process file, so the same components run
// one per process or several in one process (composition) with no code change.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mavstack/runtime/lockstep.hpp"

namespace mavstack::config {
class ConfigNode;
}
namespace mavstack::dds {
class Participant;
}

namespace mavstack::runtime {
struct ComponentHealth {
  int level{0};          // 0 ok, 1 warn, 2 error (msg::StatusLevel)
  std::string message;
  std::vector<std::pair<std::string, std::uint64_t>> counters;
  bool finished{false};  // done with its job (e.g. a bounded source): the host may exit
};

class Component {
 public:
  virtual ~Component() = default;
  /// Called once every component of the process exists; start threads here, not in the constructor.
  virtual void start() {}
  /// Stop producing; the host calls it in reverse order of creation, before destruction.
  virtual void stop() {}
  virtual ComponentHealth health() const { return {}; }
};

struct ComponentContext {
  std::string instance_name;
  std::string process_name;
  dds::Participant& participant;
  ClockSettings clock{};  // the process's clock: lockstep (the protocol's settings) or real time
};

/// Version of everything a component plugin shares with the host: Component, ComponentHealth,
/// ComponentContext, ComponentRegistry, and the SDK libraries' types it uses (dds::Participant, Reader,
/// Writer, config::ConfigNode, the message types). Bump it whenever one of their layouts changes.
inline constexpr int kComponentAbiVersion = 1;

class ComponentRegistry;

/// Entry point a component plugin library exports (use MAVSTACK_COMPONENT_PLUGIN): registers its
/// component types only if `host_abi_version` equals the plugin's kComponentAbiVersion, and always
/// returns the plugin's kComponentAbiVersion so that the host can name both on a mismatch.
extern "C" {
using RegisterComponentsFunction = int (*)(ComponentRegistry* registry, int host_abi_version);
}
inline constexpr const char* kRegisterComponentsSymbol = "mavstack_register_components";

/// Component types by name. load() validates a component's config before any DDS entity exists;
/// make() builds it from the validated config.
class ComponentRegistry {
 public:
  struct Entry {
    std::string type;
    std::string description;
    std::function<std::shared_ptr<const void>(const config::ConfigNode&)> load;
    std::function<std::unique_ptr<Component>(const ComponentContext&, const void* config)> make;
  };

  template <class Config>
  void add(std::string type, std::string description, Config (*load)(const config::ConfigNode&),
           std::unique_ptr<Component> (*make)(const ComponentContext&, const Config&)) {
    Entry e;
    e.type = std::move(type);
    e.description = std::move(description);
    e.load = [load](const config::ConfigNode& node) -> std::shared_ptr<const void> {
      return std::make_shared<const Config>(load(node));
    };
    e.make = [make](const ComponentContext& ctx, const void* cfg) {
      return make(ctx, *static_cast<const Config*>(cfg));
    };
    add_entry(std::move(e));
  }
  const Entry* find(std::string_view type) const;
  std::vector<std::string> types() const;
  const std::vector<Entry>& entries() const { return entries_; }

  /// dlopen()s `path` and calls its kRegisterComponentsSymbol. A library already loaded into this
  /// registry (same canonical path) is skipped. It is never unloaded: the components it makes run its
  /// code. Start-up only: entries found before may move. @throws std::runtime_error naming the file and dlerror(), the missing symbol, both ABI
  /// versions, or what registration threw (a type registered twice); nothing is registered then.
  void load_library(const std::string& path);

 private:
  void add_entry(Entry entry);
  std::vector<Entry> entries_;
  std::vector<std::string> libraries_;  // canonical paths already loaded
};
}  // namespace mavstack::runtime

/// Defines the plugin entry point; `register_function` is `void f(ComponentRegistry&)`, calling add().
#define MAVSTACK_COMPONENT_PLUGIN(register_function)                                        \
  extern "C" __attribute__((visibility("default"))) int mavstack_register_components(       \
      ::mavstack::runtime::ComponentRegistry* registry, int host_abi_version) {             \
    if (host_abi_version == ::mavstack::runtime::kComponentAbiVersion) {                    \
      register_function(*registry);                                                          \
    }                                                                                        \
    return ::mavstack::runtime::kComponentAbiVersion;                                       \
  }
