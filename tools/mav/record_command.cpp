#include "record_command.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "mavstack/dds/participant.hpp"
#include "mavstack/recorder/recorder.hpp"

namespace mavstack::tools {
namespace {
constexpr int kExitUsage = 2;

int usage() {
  std::fprintf(stderr,
               "usage: mav record FILE.mcap [--domain N] [--topics a,b,...] [--duration S] [--count N]\n"
               "                  [--compression none|lz4|zstd]   (chunks; default zstd)\n");
  return kExitUsage;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

bool parse_number(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && *out >= 0.0;
}
}  // namespace

int run_record(const std::vector<std::string>& args, const std::atomic<bool>& stop) {
  recorder::RecorderOptions options;
  options.domain_id = dds::default_domain_id();
  std::string file;
  double duration_s = 0.0, count = 0.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    double v = 0.0;
    if (a == "--domain" && has_value) {
      if (!parse_number(args[++i], &v) || v > 232 || v != static_cast<int>(v)) {
        std::fprintf(stderr, "mav record: --domain: expected 0..232, got '%s'\n", args[i].c_str());
        return kExitUsage;
      }
      options.domain_id = static_cast<int>(v);
    } else if (a == "--topics" && has_value) {
      std::stringstream list(args[++i]);
      for (std::string t; std::getline(list, t, ',');)
        if (!t.empty()) options.topics.push_back(t);
    } else if (a == "--duration" && has_value) {
      if (!parse_number(args[++i], &duration_s)) {
        std::fprintf(stderr, "mav record: --duration: expected seconds >= 0, got '%s'\n", args[i].c_str());
        return kExitUsage;
      }
    } else if (a == "--count" && has_value) {
      if (!parse_number(args[++i], &count) || count != static_cast<double>(static_cast<uint64_t>(count))) {
        std::fprintf(stderr, "mav record: --count: expected an integer >= 0, got '%s'\n", args[i].c_str());
        return kExitUsage;
      }
    } else if (a == "--compression" && has_value) {
      try {
        options.mcap.compression = recorder::parse_mcap_compression(args[++i]);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "mav record: --compression: %s\n", e.what());
        return kExitUsage;
      }
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      return usage();
    }
  }
  if (file.empty()) return usage();

  std::unique_ptr<recorder::Recorder> rec;
  try {
    rec = std::make_unique<recorder::Recorder>(file, options);
  } catch (const std::invalid_argument& e) {  // unknown topic
    std::fprintf(stderr, "mav record: %s\n", e.what());
    return kExitUsage;
  }
  std::fprintf(stderr, "mav record: recording %s on domain %d (Cyclone DDS); SIGINT/SIGTERM to stop\n", file.c_str(),
               options.domain_id);
  const double cpu0 = cpu_seconds();
  rec->run(stop, duration_s, static_cast<uint64_t>(count));
  const double cpu = cpu_seconds() - cpu0;
  uint64_t total = 0;
  for (const auto& c : rec->counts()) {
    std::printf("%-22s %-32s %10llu messages  (%u writers matched)\n", c.topic.c_str(), c.dds_name.c_str(),
                static_cast<unsigned long long>(c.messages), c.writers_total);
    total += c.messages;
  }
  std::printf("derived %llu messages on the scene channels (mavstack/scene/...)\n",
              static_cast<unsigned long long>(rec->derived_messages()));
  std::printf("total %llu messages, %llu bytes in %s (%s), recorder CPU %.3f s (recording thread %.3f s)\n",
              static_cast<unsigned long long>(total), static_cast<unsigned long long>(rec->file_size()), file.c_str(),
              recorder::compression_name(options.mcap.compression), cpu, rec->record_thread_cpu_s());
  return 0;
}
}  // namespace mavstack::tools
