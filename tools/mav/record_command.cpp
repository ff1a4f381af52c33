#include "record_command.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "mavstack/dds/participant.hpp"
#include "mavstack/recorder/recorder.hpp"
#include "cli_args.hpp"

namespace mavstack::tools {
namespace {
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

}  // namespace

int run_record(const std::vector<std::string>& args, const std::atomic<bool>& stop) {
  recorder::RecorderOptions options;
  options.domain_id = dds::default_domain_id();
  double duration_s = 0.0, count = 0.0;
  std::vector<std::string> files;
  try {
    files = ArgParser()
                .option("--domain", 1, [&](const std::vector<std::string>& v) { options.domain_id = parse_domain(v[0]); })
                .option("--topics", 1,
                        [&](const std::vector<std::string>& v) {
                          for (const std::string& t : split_list(v[0])) options.topics.push_back(t);
                        })
                .option("--duration", 1,
                        [&](const std::vector<std::string>& v) {
                          const std::optional<double> x = parse_number(v[0]);
                          if (!x || *x < 0.0) throw std::invalid_argument("--duration: expected seconds >= 0, got '" + v[0] + "'");
                          duration_s = *x;
                        })
                .option("--count", 1,
                        [&](const std::vector<std::string>& v) {
                          const std::optional<double> x = parse_number(v[0]);
                          if (!x || *x < 0.0 || *x != static_cast<double>(static_cast<uint64_t>(*x))) {
                            throw std::invalid_argument("--count: expected an integer >= 0, got '" + v[0] + "'");
                          }
                          count = *x;
                        })
                .option("--compression", 1,
                        [&](const std::vector<std::string>& v) {
                          try {
                            options.mcap.compression = recorder::parse_mcap_compression(v[0]);
                          } catch (const std::invalid_argument& e) {
                            throw std::invalid_argument(std::string("--compression: ") + e.what());
                          }
                        })
                .parse(args);
  } catch (const UsageError&) {
    return usage();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav record: %s\n", e.what());
    return kExitUsage;
  }
  if (files.size() != 1) return usage();
  const std::string& file = files[0];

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
