#include "mavstack/runtime/process.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <thread>

#include "mavstack/common/clock.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/common/scheduling.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/status.h"

namespace mavstack::runtime {
namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}
}  // namespace

ConfigOverride parse_override(const std::string& text) {
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--set " + text + ": " + why + " (expected COMPONENT.KEY[.KEY...]=VALUE)");
  };
  if (eq == std::string::npos) throw bad("no '='");
  ConfigOverride o;
  o.text = text;
  o.value = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::string path = text.substr(0, eq);
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (parts.size() < 2) throw bad("no key after the component name");
  for (const auto& p : parts) {
    if (p != "*" && !is_identifier(p)) throw bad("'" + p + "' is not a name");
  }
  if (o.value.empty()) throw bad("empty value");
  o.component = parts.front();
  o.keys.assign(parts.begin() + 1, parts.end());
  return o;
}

namespace {
// ConfigNode is not assignable: one merge per recursion level, in the overrides' order.
config::ConfigNode apply_overrides_from(const config::ConfigNode& config, const std::string& name,
                                        const std::vector<ConfigOverride>& overrides, std::size_t first,
                                        std::vector<std::string>* applied) {
  for (std::size_t i = first; i < overrides.size(); ++i) {
    const ConfigOverride& o = overrides[i];
    if (o.component != name && !(o.component == "*" && config.has(o.keys.front()))) continue;
    // Block YAML, one level per key: VALUE is parsed exactly as it would be in a config file.
    std::string yaml;
    for (std::size_t k = 0; k < o.keys.size(); ++k) {
      yaml += std::string(2 * k, ' ') + o.keys[k] + ":" + (k + 1 < o.keys.size() ? "\n" : " " + o.value + "\n");
    }
    if (applied) applied->push_back(o.text);
    return apply_overrides_from(config::ConfigNode::merged(config, config::ConfigNode::load_string(yaml, "--set " + o.text)),
                                name, overrides, i + 1, applied);
  }
  return config;
}
}  // namespace

config::ConfigNode apply_overrides(const config::ConfigNode& config, const std::string& name,
                                   const std::vector<ConfigOverride>& overrides, std::vector<std::string>* applied) {
  return apply_overrides_from(config, name, overrides, 0, applied);
}

void check_overrides_applied(const std::vector<ConfigOverride>& overrides, const std::vector<const ProcessSpec*>& specs) {
  std::vector<const ComponentSpec*> components;
  std::vector<std::string> names;
  for (const ProcessSpec* s : specs) {
    for (const ComponentSpec& c : s->components) {
      components.push_back(&c);
      names.push_back(c.name);
    }
  }
  for (const ConfigOverride& o : overrides) {
    const bool used = std::any_of(components.begin(), components.end(), [&](const ComponentSpec* c) {
      return std::find(c->overrides.begin(), c->overrides.end(), o.text) != c->overrides.end();
    });
    if (!used) {
      throw std::invalid_argument("--set " + o.text + ": " +
                                  (o.component == "*" ? "no component has the key '" + o.keys.front() + "'"
                                                      : "no component named '" + o.component + "' (components: " +
                                                            join(names) + ")"));
    }
  }
}

SchedulingKeys read_scheduling(const config::ConfigNode& node, ProcessSpec* spec) {
  SchedulingKeys found;
  found.realtime_priority = node.read_optional("realtime_priority", &spec->realtime_priority);
  node.check(spec->realtime_priority >= 0 && spec->realtime_priority <= 99, "realtime_priority",
             "must be in 0..99 (0: normal scheduling, 1..99: SCHED_FIFO priority)");
  found.cpus = node.read_optional("cpus", &spec->cpus);
  node.check(!found.cpus || !spec->cpus.empty(), "cpus",
             "expected a non-empty list of CPU numbers (leave the key out for any CPU)");
  for (int c : spec->cpus) {
    node.check(c >= 0 && c < CPU_SETSIZE, "cpus", "CPU " + std::to_string(c) + " is not a CPU number");
  }
  return found;
}

ProcessSpec load_process_spec(const config::ConfigNode& root, const ComponentRegistry& registry,
                              const std::vector<ConfigOverride>& overrides) {
  ProcessSpec spec;
  spec.file = root.file();
  root.reject_unknown_keys({"process", "components"});
  const config::ConfigNode proc = root.child("process");
  proc.reject_unknown_keys(
      {"name", "domain_id", "participant_profile", "qos_file", "duration_s", "status_period_s", "realtime_priority",
       "cpus", "clock", "lockstep", "plugins"});
  spec.name = proc.read_required<std::string>("name");
  proc.check(is_identifier(spec.name), "name", "expected letters, digits, '_' or '-'");
  proc.read_optional("domain_id", &spec.domain_id);
  proc.check(spec.domain_id >= -1 && spec.domain_id <= 232, "domain_id", "must be in 0..232");
  proc.read_optional("participant_profile", &spec.participant_profile);
  if (proc.read_optional("qos_file", &spec.qos_file)) spec.qos_file = root.resolve_path(spec.qos_file);
  proc.read_optional("duration_s", &spec.duration_s);
  proc.check(spec.duration_s >= 0.0, "duration_s", "must be >= 0 (0: run until stopped)");
  proc.read_optional("status_period_s", &spec.status_period_s);
  proc.check(spec.status_period_s > 0.0, "status_period_s", "must be > 0");
  read_scheduling(proc, &spec);
  read_clock_settings(proc, &spec.clock);

  // Plugins first: the components below may be of their types. The caller's registry stays as it is (another
  // process file of a deployment has its own plugins); the entries of this one live as long as the specs.
  std::shared_ptr<const ComponentRegistry> types(&registry, [](const ComponentRegistry*) {});
  if (proc.has("plugins")) {
    const config::ConfigNode libraries = proc.child("plugins");
    if (!libraries.is_sequence() || libraries.size() == 0) {
      libraries.fail("expected a non-empty list of component plugin libraries");
    }
    auto extended = std::make_shared<ComponentRegistry>(registry);
    const std::string base_dir = std::filesystem::path(root.file()).parent_path().string();
    for (std::size_t i = 0; i < libraries.size(); ++i) {
      const config::ConfigNode library = libraries.at(i);
      const std::string name = library.as<std::string>();
      const std::string path = paths::resolve_plugin(name, base_dir);
      try {
        extended->load_library(path);
      } catch (const std::runtime_error& e) {
        // A bare name that is in none of the search folders was tried beside the file: say where else it was not.
        const std::vector<std::string> search = paths::plugin_search_path();
        const bool searched = name.find('/') == std::string::npos && !search.empty() &&
                              path == paths::resolve_plugin("./" + name, base_dir);
        library.fail(e.what() + (searched ? " (nor in MAVSTACK_PLUGIN_PATH: " + join(search) + ")" : ""));
      }
      spec.plugins.push_back(path);
    }
    types = std::move(extended);
  }

  const config::ConfigNode list = root.child("components");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a non-empty list of components");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::ConfigNode c = list.at(i);
    c.reject_unknown_keys({"name", "type", "config", "config_file"});
    ComponentSpec cs;
    cs.name = c.read_required<std::string>("name");
    c.check(is_identifier(cs.name), "name", "expected letters, digits, '_' or '-'");
    c.check(names.insert(cs.name).second, "name", "component name '" + cs.name + "' is used twice");
    cs.type = c.read_required<std::string>("type");
    cs.entry = std::shared_ptr<const ComponentRegistry::Entry>(types, types->find(cs.type));
    c.check(cs.entry != nullptr, "type",
            "unknown component type '" + cs.type + "' (known: " + join(types->types()) + ")");
    // config_file is the base and config's keys override it (one shared file, a process's own changes).
    const auto file = [&] {
      return config::ConfigNode::load_file(root.resolve_path(c.read_required<std::string>("config_file")));
    };
    const config::ConfigNode base =
        c.has("config_file") && c.has("config") ? config::ConfigNode::merged(file(), c.child("config"))
        : c.has("config_file")                  ? file()
        : c.has("config")                       ? c.child("config")
                                                : config::ConfigNode::load_string("{}", root.file() + " (" + cs.name + " defaults)");
    cs.config = cs.entry->load(overrides.empty() ? base : apply_overrides(base, cs.name, overrides, &cs.overrides));
    spec.components.push_back(std::move(cs));
  }
  return spec;
}

ProcessSpec load_process_file(const std::string& path, const ComponentRegistry& registry,
                              const std::vector<ConfigOverride>& overrides) {
  return load_process_spec(config::ConfigNode::load_file(path), registry, overrides);
}

namespace {
void publish_status(dds::Writer<msg::ComponentStatus>& writer, const ProcessSpec& spec, const ComponentSpec& c,
                    const ComponentHealth& h) {
  msg::ComponentStatus s;
  const std::uint64_t now = clock::now_ns();
  s.header().stamp_ns(now);
  s.header().sample_stamp_ns(now);
  s.component_name(c.name.substr(0, 64));
  s.process_name(spec.name.substr(0, 64));
  s.pid(static_cast<std::uint32_t>(::getpid()));
  s.level(h.level >= 2 ? msg::STATUS_ERROR : h.level == 1 ? msg::STATUS_WARN : msg::STATUS_OK);
  s.message(h.message.substr(0, 256));
  for (const auto& [name, value] : h.counters) {
    if (s.counters().size() >= 32) break;
    msg::StatusCounter counter;
    counter.name(name.substr(0, 32));
    counter.value(value);
    s.counters().push_back(counter);
  }
  writer.publish(s);
}

// One line per process: what each DDS hop into it cost, with no recorder needed (docs/BENCHMARKS.md).
void log_reception_latencies(const std::string& name, const dds::Participant& participant) {
  std::string line;
  char cell[160];
  for (const dds::ReceptionLatency& r : participant.reception_latencies()) {
    if (r.count == 0) continue;
    std::snprintf(cell, sizeof cell, "%s%s %.1f/%.1f/%.1f (%llu)", line.empty() ? "" : ", ", r.topic.c_str(),
                  static_cast<double>(r.p50_ns) * 1e-3, static_cast<double>(r.p99_ns) * 1e-3,
                  static_cast<double>(r.max_ns) * 1e-3, static_cast<unsigned long long>(r.count));
    line += cell;
  }
  if (!line.empty()) log::info(name, "reception latency p50/p99/max us (samples): " + line);
}
}  // namespace

ProcessResult run_process(const ProcessSpec& spec, const std::atomic<bool>& stop) {
  scheduling::apply_scheduling(spec.name, spec.cpus, spec.realtime_priority);
  dds::ParticipantOptions popts;
  popts.domain_id = spec.domain_id;
  popts.name = spec.name;
  popts.profile = spec.participant_profile;
  popts.qos_file = spec.qos_file;
  dds::Participant participant(popts);
  dds::Writer<msg::ComponentStatus> status(participant, "status");

  std::vector<std::unique_ptr<Component>> components;
  for (const ComponentSpec& c : spec.components) {
    try {
      components.push_back(c.entry->make(ComponentContext{c.name, spec.name, participant, spec.clock}, c.config.get()));
    } catch (const std::exception& e) {
      throw std::runtime_error("component '" + c.name + "' (" + c.type + "): " + e.what());
    }
  }
  log::info(spec.name, "domain " + std::to_string(participant.domain_id()) + ", " +
                           std::to_string(components.size()) + " component(s), clock " + to_string(spec.clock.mode) +
                           ", QoS from " + participant.qos_file());
  if (spec.observers > 0) {
    // Before start: the first samples (lockstep's first step, the first status) reach the observers too.
    const std::vector<std::string> short_of = participant.wait_for_foreign_readers(spec.observers, 10.0);
    if (!short_of.empty()) {
      log::warn(spec.name, "writers not yet matched by " + std::to_string(spec.observers) + " observer(s) after 10 s: " +
                               join(short_of) + "; starting anyway");
    }
  }
  for (auto& c : components) c->start();

  const std::uint64_t t0 = clock::now_ns();
  const auto status_period_ns = static_cast<std::uint64_t>(spec.status_period_s * 1e9);
  std::uint64_t next_status = t0;
  while (!stop.load()) {
    const std::uint64_t now = clock::now_ns();
    bool all_finished = true;
    const bool send = now >= next_status;
    for (std::size_t i = 0; i < components.size(); ++i) {
      const ComponentHealth h = components[i]->health();
      all_finished = all_finished && h.finished;
      if (send) publish_status(status, spec, spec.components[i], h);
    }
    if (send) next_status += status_period_ns;
    if (all_finished) break;
    if (spec.duration_s > 0.0 && static_cast<double>(now - t0) * 1e-9 >= spec.duration_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  ProcessResult result;
  for (auto it = components.rbegin(); it != components.rend(); ++it) (*it)->stop();
  log_reception_latencies(spec.name, participant);
  for (std::size_t i = 0; i < components.size(); ++i) {
    ComponentHealth h = components[i]->health();
    publish_status(status, spec, spec.components[i], h);
    if (h.level >= 2) result.exit_code = 1;
    result.components.push_back({spec.components[i].name, spec.components[i].type, std::move(h)});
  }
  while (!components.empty()) components.pop_back();  // reverse order of creation
  return result;
}
}  // namespace mavstack::runtime
