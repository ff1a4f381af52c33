#include "alloc_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::tools {
namespace {

constexpr int kExitUsage = 2;
const char* const kAxisNames[] = {"roll", "pitch", "yaw", "thrust"};
const char* const kModifiedNames[] = {"yaw", "roll_pitch", "thrust"};

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "mav alloc: %s\n"
               "usage: mav alloc VEHICLE.yaml --accel WX WY WZ --thrust T [--failed i,j] [--json]\n"
               "  --accel   requested angular acceleration dw/dt in B (rad/s^2)\n"
               "  --thrust  mass-normalized collective thrust T (m/s^2)\n"
               "  --failed  lost rotors, numbered from 1 (replaces allocation.failed_rotors)\n"
               "  --json    print JSON instead of a table\n",
               problem.c_str());
  return kExitUsage;
}

bool parse_number(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(*value);
}

bool parse_rotor_list(const std::string& text, std::vector<int>* rotors) {
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const long rotor = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0') return false;
    rotors->push_back(static_cast<int>(rotor));
  }
  return !rotors->empty();
}

std::string json_numbers(const double* values, int count) {
  std::string text = "[";
  char buffer[32];
  for (int i = 0; i < count; ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", values[i]);
    text += (i > 0 ? ", " : "") + std::string(buffer);
  }
  return text + "]";
}

std::string json_names(unsigned bits, const char* const* names, int count) {
  std::string text = "[";
  for (int i = 0; i < count; ++i) {
    if ((bits & (1U << i)) != 0U) text += (text.size() > 1 ? ", \"" : "\"") + std::string(names[i]) + "\"";
  }
  return text + "]";
}

std::string json_range(double lo, double hi) {
  if (std::isnan(lo)) return "null";
  const double range[] = {lo, hi};
  return json_numbers(range, 2);
}

}  // namespace

int run_alloc(const std::vector<std::string>& args) {
  std::string file;
  Eigen::Vector4d u_i = Eigen::Vector4d::Constant(NAN);
  bool have_accel = false;
  bool have_thrust = false;
  bool json = false;
  bool have_failed = false;
  std::vector<int> failed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--accel") {
      if (i + 3 >= args.size()) return usage("--accel needs 3 numbers");
      for (int k = 0; k < 3; ++k) {
        if (!parse_number(args[i + 1 + static_cast<std::size_t>(k)], &u_i[k])) {
          return usage("--accel: expected a number, got '" + args[i + 1 + static_cast<std::size_t>(k)] + "'");
        }
      }
      i += 3;
      have_accel = true;
    } else if (a == "--thrust") {
      if (i + 1 >= args.size() || !parse_number(args[i + 1], &u_i[3])) return usage("--thrust needs a number");
      ++i;
      have_thrust = true;
    } else if (a == "--failed") {
      if (i + 1 >= args.size() || !parse_rotor_list(args[i + 1], &failed)) {
        return usage("--failed needs rotor numbers like 1,4");
      }
      ++i;
      have_failed = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (file.empty()) {
      file = a;
    } else {
      return usage("more than one vehicle file");
    }
  }
  if (file.empty() || !have_accel || !have_thrust) return usage("needs VEHICLE.yaml, --accel and --thrust");

  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  allocation::AllocationSetup setup;
  try {
    setup = allocation::load_allocation_file(file, &registry);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  }
  const int count = setup.geometry->rotor_count();
  if (have_failed) {
    setup.failed_rotors.assign(static_cast<std::size_t>(count), false);
    for (const int rotor : failed) {
      if (rotor < 1 || rotor > count) {
        return usage("--failed: rotor " + std::to_string(rotor) + " does not exist ('" +
                     setup.vehicle.geometry + "' has rotors 1 to " + std::to_string(count) + ")");
      }
      setup.failed_rotors[static_cast<std::size_t>(rotor - 1)] = true;
    }
  }
  const allocation::Allocator allocator = allocation::make_allocator(setup);
  const allocation::AllocationResult r = allocator.allocate(u_i);
  const allocation::AttainableAtHover& hover = allocator.attainable();

  if (json) {
    std::printf("{\"vehicle\": \"%s\", \"geometry\": \"%s\",\n", setup.vehicle.name.c_str(),
                setup.vehicle.geometry.c_str());
    std::printf(" \"requested\": %s,\n", json_numbers(u_i.data(), 4).c_str());
    std::printf(" \"rotor_speeds\": %s,\n", json_numbers(r.rotor_speeds_rad_s.data(), count).c_str());
    std::printf(" \"rotor_speeds_squared\": %s,\n", json_numbers(r.rotor_speeds_squared.data(), count).c_str());
    std::printf(" \"achieved\": %s,\n", json_numbers(r.achieved.data(), 4).c_str());
    std::printf(" \"saturated\": %s, \"used_null_space\": %s,\n", r.saturated ? "true" : "false",
                r.used_null_space ? "true" : "false");
    std::printf(" \"modified\": %s,\n", json_names(r.modified, kModifiedNames, 3).c_str());
    std::printf(" \"attainable_axes\": %s,\n", json_names(r.attainable_axes, kAxisNames, 4).c_str());
    std::printf(" \"attainable_at_hover\": {");
    for (int axis = 0; axis < 4; ++axis) {
      std::printf("%s\"%s\": %s", axis > 0 ? ", " : "", kAxisNames[axis],
                  json_range(hover.min(axis), hover.max(axis)).c_str());
    }
    std::printf("}}\n");
    return 0;
  }
  std::printf("%s (%s), %d rotors\n", setup.vehicle.name.c_str(), setup.vehicle.geometry.c_str(), count);
  std::printf("%-7s %12s %16s %s\n", "rotor", "n (rad/s)", "n^2 (rad^2/s^2)", "");
  for (int i = 0; i < count; ++i) {
    std::printf("%-7d %12.3f %16.1f %s\n", i + 1, r.rotor_speeds_rad_s(i), r.rotor_speeds_squared(i),
                setup.failed_rotors[static_cast<std::size_t>(i)] ? "failed" : "");
  }
  std::printf("\n%-8s %14s %14s %28s\n", "axis", "requested", "achieved", "range at hover");
  const char* const units[] = {"rad/s^2", "rad/s^2", "rad/s^2", "m/s^2"};
  for (int axis = 0; axis < 4; ++axis) {
    std::printf("%-8s %14.6g %14.6g   [%10.4g, %10.4g] %s%s\n", kAxisNames[axis], u_i(axis), r.achieved(axis),
                hover.min(axis), hover.max(axis), units[axis],
                (r.attainable_axes & (1U << axis)) != 0U ? "" : "  NOT attainable");
  }
  std::printf("\nsaturated: %s (modified: %s)%s\n", r.saturated ? "yes" : "no",
              json_names(r.modified, kModifiedNames, 3).c_str(),
              r.used_null_space ? ", null space used" : "");
  return 0;
}

}  // namespace mavstack::tools
