#include "alloc_command.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/common/json_writer.hpp"
#include "mavstack/config/config_node.hpp"
#include "cli_args.hpp"

namespace mavstack::tools {
namespace {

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

constexpr const char* kNumber = "%.17g";  // round-trips every double

// The names of the set bits, as a JSON array.
void names(json::JsonWriter& w, unsigned bits, const char* const* names, int count) {
  w.begin_array();
  for (int i = 0; i < count; ++i) {
    if ((bits & (1U << i)) != 0U) w.string(names[i]);
  }
  w.end_array();
}

std::string names_text(unsigned bits, const char* const* list, int count) {
  json::JsonWriter w;
  names(w, bits, list, count);
  return w.text();
}

void print_json(const allocation::AllocationSetup& setup, const Eigen::Vector4d& u_i, const allocation::AllocationResult& r,
                const allocation::AttainableAtHover& hover, int count) {
  const auto n = static_cast<std::size_t>(count);
  json::JsonWriter w;
  w.begin_object().key("vehicle").string(setup.vehicle.name).key("geometry").string(setup.vehicle.geometry);
  w.line_break(" ").key("requested").numbers(u_i.data(), 4, kNumber);
  w.line_break(" ").key("rotor_speeds").numbers(r.rotor_speeds_rad_s.data(), n, kNumber);
  w.line_break(" ").key("rotor_speeds_squared").numbers(r.rotor_speeds_squared.data(), n, kNumber);
  w.line_break(" ").key("achieved").numbers(r.achieved.data(), 4, kNumber);
  w.line_break(" ").key("saturated").boolean(r.saturated).key("used_null_space").boolean(r.used_null_space);
  w.line_break(" ").key("modified");
  names(w, r.modified, kModifiedNames, 3);
  w.line_break(" ").key("attainable_axes");
  names(w, r.attainable_axes, kAxisNames, 4);
  w.line_break(" ").key("attainable_at_hover").begin_object();
  for (int axis = 0; axis < 4; ++axis) {
    w.key(kAxisNames[axis]);
    if (std::isnan(hover.min(axis))) {
      w.null();
    } else {
      const double range[] = {hover.min(axis), hover.max(axis)};
      w.numbers(range, 2, kNumber);
    }
  }
  w.end_object().end_object();
  std::printf("%s\n", w.text().c_str());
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
  std::vector<std::string> files;
  try {
    files = ArgParser()
                .flag("--json", &json)
                .option(
                    "--accel", 3,
                    [&](const std::vector<std::string>& v) {
                      for (int k = 0; k < 3; ++k) {
                        const std::optional<double> x = parse_number(v[static_cast<std::size_t>(k)]);
                        if (!x) throw UsageError("--accel: expected a number, got '" + v[static_cast<std::size_t>(k)] + "'");
                        u_i[k] = *x;
                      }
                      have_accel = true;
                    },
                    "needs 3 numbers")
                .option(
                    "--thrust", 1,
                    [&](const std::vector<std::string>& v) {
                      const std::optional<double> x = parse_number(v[0]);
                      if (!x) throw UsageError("--thrust needs a number");
                      u_i[3] = *x;
                      have_thrust = true;
                    },
                    "needs a number")
                .option(
                    "--failed", 1,
                    [&](const std::vector<std::string>& v) {
                      try {
                        failed = parse_int_list("--failed", v[0], INT_MIN, INT_MAX);
                      } catch (const std::invalid_argument&) {
                        throw UsageError("--failed needs rotor numbers like 1,4");
                      }
                      have_failed = true;
                    },
                    "needs rotor numbers like 1,4")
                .parse(args);
  } catch (const UsageError& e) {
    return usage(e.what());
  }
  if (files.size() > 1) return usage("more than one vehicle file");
  if (!files.empty()) file = files[0];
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
    print_json(setup, u_i, r, hover, count);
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
              names_text(r.modified, kModifiedNames, 3).c_str(),
              r.used_null_space ? ", null space used" : "");
  return 0;
}

}  // namespace mavstack::tools
