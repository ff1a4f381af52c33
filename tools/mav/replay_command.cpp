#include "replay_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "mavstack/common/clock.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_reader.hpp"
#include "mavstack/replay/replay_pacer.hpp"
#include "mavstack/replay/replay_schedule.hpp"
#include "cli_args.hpp"

namespace mavstack::tools {
namespace {
constexpr double kMatchTimeoutS = 10.0;
// A writer that has matched a reader does not mean the reader has matched the writer (the two SEDP
// announcements cross independently), and a best-effort reader drops samples of writers it has not
// matched yet: give the other side this long before the first sample.
constexpr std::uint64_t kMatchSettleNs = 500'000'000;
// Reliable topics have no exposed wait for acknowledgments: keep the writers this long after the last
// sample so that repairs can still be sent.
constexpr std::uint64_t kLingerNs = 500'000'000;
constexpr std::uint64_t kStopPollNs = 50'000'000;  // sleeps are cut into slices this long to see SIGINT
// Later than this is a stall (ReplayPacer): at 2 kHz it leaves at most 20 samples to catch up in a burst,
// well within the 64 of the telemetry history below.
constexpr std::int64_t kMaxCatchUpNs = 10'000'000;

int usage() {
  std::fprintf(stderr,
               "usage: mav replay FILE.mcap [--topics a,b,...] [--rate X] [--domain N] [--wait-readers N]\n");
  return kExitUsage;
}

int fail(const std::string& what) {
  std::fprintf(stderr, "mav replay: %s\n", what.c_str());
  return kExitUsage;
}

struct Recording {
  std::vector<replay::RecordedMessage> messages;  // topic: catalog key
  std::vector<std::vector<std::uint8_t>> payloads;  // CDR, parallel to messages
};

// The messages of every channel that maps to a catalog topic with the recorded type; other channels are
// skipped with one warning each. @throws std::runtime_error from read_mcap.
Recording load(const std::string& path) {
  Recording r;
  std::map<std::pair<std::string, std::string>, std::optional<std::string>> channel_key;  // (topic, schema)
  const recorder::McapReadResult read = recorder::read_mcap(path, [&](const recorder::McapMessage& m) {
    auto [it, inserted] = channel_key.try_emplace({m.topic, m.schema_name});
    if (inserted) {
      const dds::TopicInfo* info = nullptr;
      for (const dds::TopicInfo& t : dds::TopicCatalog::builtin().topics()) {
        if (t.dds_name == m.topic) info = &t;
      }
      if (m.schema_name.rfind("foxglove::", 0) == 0) {
        // The recorder's derived channels for Foxglove (mavstack/scene/...): no DDS topic to replay them on.
      } else if (msg::find_type(m.schema_name) == nullptr) {
        std::fprintf(stderr, "mav replay: warning: skipping channel '%s': schema '%s' is not a mavstack type\n",
                     m.topic.c_str(), m.schema_name.c_str());
      } else if (info == nullptr) {
        std::fprintf(stderr, "mav replay: warning: skipping channel '%s': not a topic of the catalog\n",
                     m.topic.c_str());
      } else if (info->type != m.schema_name) {
        std::fprintf(stderr, "mav replay: warning: skipping channel '%s': recorded as %s, the topic carries %s\n",
                     m.topic.c_str(), m.schema_name.c_str(), info->type.c_str());
      } else {
        it->second = info->key;
      }
    }
    if (!it->second) return;
    r.messages.push_back({*it->second, m.log_time_ns, m.publish_time_ns});
    r.payloads.push_back(m.data);
  });
  if (!read.damage.empty()) std::fprintf(stderr, "mav replay: %s\n", recorder::damage_warning(path, read).c_str());
  return r;
}

struct TopicWriter {
  const msg::TypeEntry* type;
  std::unique_ptr<dds::detail::WriterCore> writer;
  std::unique_ptr<void, void (*)(void*)> sample;  // decoded into before each write
  std::uint64_t sent{0}, undecodable{0}, write_failed{0};
};

bool sleep_until(std::int64_t due_ns, const std::atomic<bool>& stop) {
  for (std::int64_t now = static_cast<std::int64_t>(clock::now_ns()); now < due_ns && !stop;
       now = static_cast<std::int64_t>(clock::now_ns())) {
    clock::sleep_until_ns(static_cast<std::uint64_t>(std::min(due_ns, now + static_cast<std::int64_t>(kStopPollNs))));
  }
  return !stop;
}
}  // namespace

int run_replay(const std::vector<std::string>& args, const std::atomic<bool>& stop) {
  std::vector<std::string> topics;
  double rate = 1.0;
  int domain = dds::default_domain_id();
  int wait_readers = 1;
  std::vector<std::string> files;
  try {
    files = ArgParser()
                .option("--topics", 1,
                        [&](const std::vector<std::string>& v) {
                          for (const std::string& t : split_list(v[0])) {
                            try {
                              dds::TopicCatalog::builtin().get(t);
                            } catch (const std::invalid_argument& e) {
                              throw std::invalid_argument(std::string("--topics: ") + e.what());
                            }
                            topics.push_back(t);
                          }
                        })
                .option("--rate", 1,
                        [&](const std::vector<std::string>& v) {
                          const std::optional<double> x = parse_number(v[0]);
                          if (!x || *x < 0.0) {
                            throw std::invalid_argument("--rate: expected a number >= 0 (0: as fast as possible), got '" +
                                                        v[0] + "'");
                          }
                          rate = *x;
                        })
                .option("--domain", 1, [&](const std::vector<std::string>& v) { domain = parse_domain(v[0]); })
                .option("--wait-readers", 1,
                        [&](const std::vector<std::string>& v) {
                          const std::optional<double> x = parse_number(v[0]);
                          if (!x || *x < 0 || *x > 1000 || *x != std::floor(*x)) {
                            throw std::invalid_argument("--wait-readers: expected an integer >= 0, got '" + v[0] + "'");
                          }
                          wait_readers = static_cast<int>(*x);
                        })
                .parse(args);
  } catch (const UsageError&) {
    return usage();
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  if (files.size() != 1) return usage();
  const std::string& file = files[0];
  if (::access(file.c_str(), R_OK) != 0) return fail(file + ": " + std::strerror(errno));

  Recording rec;
  std::vector<replay::ScheduledMessage> schedule;
  try {
    rec = load(file);
    schedule = replay::make_schedule(rec.messages, topics, rate);
  } catch (const std::exception& e) {  // not MCAP, compressed, topic not recorded
    return fail(e.what());
  }
  if (schedule.empty()) return fail(file + ": no messages to replay");

  dds::ParticipantOptions popts;
  popts.domain_id = domain;
  popts.name = "mav_replay";
  dds::Participant participant(popts);
  std::map<std::string, TopicWriter> writers;  // by key; destroyed before the participant
  for (const replay::ScheduledMessage& s : schedule) {
    const std::string& key = rec.messages[s.index].topic;
    if (writers.count(key) != 0) continue;
    const msg::TypeEntry* type = msg::find_type(dds::TopicCatalog::builtin().get(key).type);
    // Best-effort topics get the telemetry writer profile (same policies, keep-last 1000): a best-effort
    // reader in another process that falls behind loses what the writer's history no longer holds. With the
    // control profile's depth 1 a re-run estimator lost up to a third of a 2 kHz imu replay on a loaded
    // machine; with a deep history only long stalls lose any. History depth is not a request/offered
    // policy: every reader of the topic still matches.
    dds::EndpointOptions eopts;
    const std::string& profile = dds::TopicCatalog::builtin().get(key).qos_profile;
    if (profile == "control" || profile == "sensor") eopts.qos_profile = "telemetry";
    writers.emplace(key, TopicWriter{type, std::make_unique<dds::detail::WriterCore>(participant, key, *type, eopts),
                                     {type->create_sample(), type->destroy_sample}});
  }
  std::string keys;
  for (const auto& [key, w] : writers) keys += (keys.empty() ? "" : ",") + key;
  std::fprintf(stderr, "mav replay: %zu messages of %s from %s on domain %d at rate %g%s\n", schedule.size(),
               keys.c_str(), file.c_str(), domain, rate, rate == 0.0 ? " (as fast as possible)" : "");

  if (wait_readers > 0) {
    const std::uint64_t deadline = clock::now_ns() + static_cast<std::uint64_t>(kMatchTimeoutS * 1e9);
    for (const auto& [key, w] : writers) {
      while (!stop && !w.writer->wait_for_matched(wait_readers, 0.1) && clock::now_ns() < deadline) {
      }
      if (!stop && w.writer->matched() < wait_readers) {
        std::fprintf(stderr, "mav replay: warning: %s has %d of %d readers after %g s; sending anyway\n",
                     key.c_str(), w.writer->matched(), wait_readers, kMatchTimeoutS);
      }
    }
    sleep_until(static_cast<std::int64_t>(clock::now_ns() + kMatchSettleNs), stop);
  }

  // At rate 0 every deadline is the start: being behind it is the point there, not a stall.
  const auto start = static_cast<std::int64_t>(clock::now_ns());
  replay::ReplayPacer pacer(start, rate > 0.0 ? kMaxCatchUpNs : std::numeric_limits<std::int64_t>::max());
  std::size_t done = 0;
  for (const replay::ScheduledMessage& s : schedule) {
    const std::int64_t deadline = pacer.deadline(s.due_offset_ns);
    if (!sleep_until(deadline, stop)) break;
    pacer.sent(deadline, static_cast<std::int64_t>(clock::now_ns()));
    TopicWriter& w = writers.at(rec.messages[s.index].topic);
    const std::vector<std::uint8_t>& data = rec.payloads[s.index];
    if (!msg::deserialize_cdr(*w.type, data.data(), data.size(), w.sample.get())) {
      ++w.undecodable;
    } else if (w.writer->write(w.sample.get())) {
      ++w.sent;
    } else {
      ++w.write_failed;
    }
    ++done;
  }
  const double wall_s = static_cast<double>(static_cast<std::int64_t>(clock::now_ns()) - start) * 1e-9;
  if (!stop) sleep_until(static_cast<std::int64_t>(clock::now_ns() + kLingerNs), stop);

  for (const auto& [key, w] : writers) {
    std::printf("%-22s %-32s %10llu sent", key.c_str(), w.writer->dds_name().c_str(),
                static_cast<unsigned long long>(w.sent));
    if (w.undecodable > 0) std::printf(", %llu undecodable", static_cast<unsigned long long>(w.undecodable));
    if (w.write_failed > 0) std::printf(", %llu write errors", static_cast<unsigned long long>(w.write_failed));
    std::printf("  (%d readers matched)\n", w.writer->matched());
  }
  std::printf("%zu of %zu messages in %.3f s%s", done, schedule.size(), wall_s, stop ? " (stopped)" : "");
  if (rate > 0.0) {
    std::printf("; at most %.3f ms late, %llu stalls over %g ms moved the rest by %.3f ms",
                static_cast<double>(pacer.max_late_ns()) * 1e-6, static_cast<unsigned long long>(pacer.stalls()),
                static_cast<double>(kMaxCatchUpNs) * 1e-6, static_cast<double>(pacer.shift_ns()) * 1e-6);
  }
  std::printf("\n");
  return 0;
}
}  // namespace mavstack::tools
