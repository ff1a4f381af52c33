#include "mavstack/recorder/recorder.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "mavstack/common/paths.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/foxglove_messages.hpp"

// gen/cyclone_descriptors.c: every descriptor idlc generated, null-terminated.
extern "C" const dds_topic_descriptor_t* const mavstack_recorder_cyclone_descriptors[];

namespace mavstack::recorder {
namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

uint64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<uint64_t>(ts.tv_nsec);
}

const dds_topic_descriptor_t* find_descriptor(const std::string& type) {
  for (const dds_topic_descriptor_t* const* d = mavstack_recorder_cyclone_descriptors; *d; ++d) {
    if (type == (*d)->m_typename) return *d;
  }
  return nullptr;
}

dds_entity_t check(dds_entity_t result, const std::string& what) {
  if (result < 0) throw std::runtime_error("Cyclone DDS: " + what + ": " + dds_strretcode(result));
  return result;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the Cyclone DDS configuration '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string config_path(const RecorderOptions& options) {
  if (!options.cyclone_config.empty()) return options.cyclone_config;
  if (const char* env = std::getenv("MAVSTACK_CYCLONE_CONFIG"); env && *env) return env;
  return paths::data_file("cyclonedds/localhost.xml");
}

// The stack's writer QoS decides what a reader may request (asking a best-effort writer for reliable
// matches nothing), so the reader takes reliability and durability from the effective QoS of the topic in
// deploy/qos/mavstack_profiles.xml, the file the stack's own endpoints use.
dds_qos_t* reader_qos(const dds::TopicInfo& topic) {
  bool reliable = false, transient_local = false;
  try {
    const std::string q = dds::describe_topic_qos(topic);  // "{reliability: RELIABLE, durability: ..."
    reliable = q.find("reliability: RELIABLE") != std::string::npos;
    transient_local = q.find("durability: TRANSIENT_LOCAL") != std::string::npos;
  } catch (const std::exception&) {  // profiles file unreadable: the shipped profiles' choices by name
    reliable = topic.qos_profile == "latched" || topic.qos_profile == "request" || topic.qos_profile == "status";
    transient_local = topic.qos_profile == "latched";
  }
  dds_qos_t* q = dds_create_qos();
  if (reliable) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(q, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  // Deep enough that a scheduling stall of the recorder thread drops nothing: lockstep flights publish
  // 1 kHz topics at ~10 kHz, and 10000 samples are a second of that.
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10000);
  return q;
}
}  // namespace

struct Recorder::Impl {
  struct Topic {
    dds::TopicInfo info;
    dds_entity_t reader = 0;
    uint16_t channel = 0;
    bool derives = false;  // a source of derived channels
    std::atomic<uint64_t> messages{0};
  };

  Impl(const std::string& path, const RecorderOptions& options) : writer(path, options.mcap), deriver(options.scene_options) {
    const auto& catalog = dds::TopicCatalog::builtin();
    std::vector<const dds::TopicInfo*> selected;
    if (options.topics.empty()) {
      for (const auto& t : catalog.topics()) selected.push_back(&t);
    } else {
      for (const auto& key : options.topics) selected.push_back(&catalog.get(key));  // throws on unknown
    }

    const std::string config = read_text_file(config_path(options));
    domain = check(dds_create_domain(static_cast<dds_domainid_t>(options.domain_id), config.c_str()),
                   "create domain " + std::to_string(options.domain_id) + " with " + config_path(options));
    dds_qos_t* pq = dds_create_qos();
    dds_qset_entity_name(pq, "mav_record");
    participant = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), pq, nullptr);
    dds_delete_qos(pq);
    check(participant, "create participant");
    waitset = check(dds_create_waitset(participant), "create waitset");

    std::map<std::string, uint16_t> schema_of_type;
    for (const dds::TopicInfo* info : selected) {
      const msg::TypeEntry* type = msg::find_type(info->type);
      const dds_topic_descriptor_t* desc = find_descriptor(info->type);
      if (!type || !desc) throw std::runtime_error("topic '" + info->key + "': no Cyclone type for " + info->type);
      auto t = std::make_unique<Topic>();
      t->info = *info;
      auto [it, fresh] = schema_of_type.emplace(info->type, 0);
      if (fresh) it->second = writer.add_schema(info->type, "omgidl", msg::self_contained_idl(type->idl_family));
      t->channel = writer.add_channel(it->second, info->dds_name, "cdr",
                                      {{"topic_key", info->key}, {"qos_profile", info->qos_profile}});
      const dds_entity_t topic =
          check(dds_create_topic(participant, desc, info->dds_name.c_str(), nullptr, nullptr), "topic " + info->dds_name);
      dds_qos_t* q = reader_qos(*info);
      t->reader = dds_create_reader(participant, topic, q, nullptr);
      dds_delete_qos(q);
      check(t->reader, "reader " + info->dds_name);
      const dds_entity_t cond = check(dds_create_readcondition(t->reader, DDS_ANY_STATE), "read condition");
      check(dds_waitset_attach(waitset, cond, static_cast<dds_attach_t>(topics.size())), "waitset attach");
      topics.push_back(std::move(t));
    }
    if (options.scene) add_scene_channels();
  }

  // One channel per derived channel whose source is recorded, one schema per Foxglove type.
  void add_scene_channels() {
    std::map<std::string, uint16_t> schema_of_type;
    const auto& channels = scene_channels();
    scene_channel_ids.assign(channels.size(), kNoChannel);
    for (std::size_t i = 0; i < channels.size(); ++i) {
      Topic* source = nullptr;
      Topic* second = nullptr;
      for (auto& t : topics) {
        if (t->info.key == channels[i].source) source = t.get();
        if (t->info.key == channels[i].second_source) second = t.get();
      }
      if (!source || (!channels[i].second_source.empty() && !second)) continue;
      source->derives = true;
      if (second) second->derives = true;
      auto [it, fresh] = schema_of_type.emplace(channels[i].type, 0);
      if (fresh) {
        it->second = writer.add_schema(foxglove::schema_name(channels[i].type), "omgidl",
                                       foxglove::schema_text(channels[i].type));
      }
      const std::string from = channels[i].source + (second ? "," + channels[i].second_source : "");
      scene_channel_ids[i] = writer.add_channel(it->second, channels[i].topic, "cdr", {{"derived_from", from}});
    }
  }

  ~Impl() {
    if (domain > 0) dds_delete(domain);  // deletes the participant and everything under it
  }

  // Takes every sample waiting on one reader into the open chunk.
  void drain(Topic& t) {
    constexpr uint32_t kBatch = 64;
    ddsi_serdata* samples[kBatch];
    dds_sample_info_t infos[kBatch];
    for (;;) {
      const int n = dds_takecdr(t.reader, samples, kBatch, infos, DDS_ANY_STATE);
      if (n <= 0) return;
      const uint64_t now = realtime_ns();
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          // Cyclone's serialized form starts with the 4-byte encapsulation header as received
          // (CDR_LE 00 01 00 00 from Fast DDS), which is what MCAP's "cdr" encoding wants.
          const uint32_t size = ddsi_serdata_size(samples[i]);
          buffer.resize(size);
          ddsi_serdata_to_ser(samples[i], 0, size, buffer.data());
          const auto publish_time = static_cast<uint64_t>(infos[i].source_timestamp);
          writer.write_message(t.channel, now, publish_time, buffer.data(), size);
          t.messages.fetch_add(1, std::memory_order_relaxed);
          ++total;
          if (t.derives) {
            derived.clear();
            deriver.on_sample(t.info.key, buffer.data(), size, &derived);
            for (const DerivedMessage& d : derived) {
              if (scene_channel_ids[d.channel] == kNoChannel) continue;  // a source of it is not recorded
              writer.write_message(scene_channel_ids[d.channel], now, publish_time, d.data.data(), d.data.size());
              derived_total.fetch_add(1, std::memory_order_relaxed);
            }
          }
        }
        ddsi_serdata_unref(samples[i]);
      }
      if (static_cast<uint32_t>(n) < kBatch) return;
    }
  }

  void record(const std::atomic<bool>& stop_a, const std::atomic<bool>& stop_b, double duration_s,
              uint64_t max_messages) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    const double cpu0 = thread_cpu_s();
    std::vector<dds_attach_t> triggered(topics.size());
    while (!stop_a.load() && !stop_b.load()) {
      if (duration_s > 0.0 && std::chrono::steady_clock::now() >= until) break;
      if (max_messages > 0 && total >= max_messages) break;
      // Short timeout: stop flags and chunk age are checked even when nothing arrives.
      const dds_return_t n = dds_waitset_wait(waitset, triggered.data(), triggered.size(), DDS_MSECS(50));
      for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(triggered.size()); ++i) {
        drain(*topics[static_cast<std::size_t>(triggered[static_cast<std::size_t>(i)])]);
      }
      writer.flush_if_older(realtime_ns());
      cpu_s.store(cpu_before + thread_cpu_s() - cpu0, std::memory_order_relaxed);
    }
    if (max_messages == 0 || total < max_messages) {
      for (auto& t : topics) drain(*t);  // what arrived before the stop
    }
    cpu_before += thread_cpu_s() - cpu0;
    cpu_s.store(cpu_before, std::memory_order_relaxed);
  }

  McapWriter writer;
  dds_entity_t domain = 0, participant = 0, waitset = 0;
  std::vector<std::unique_ptr<Topic>> topics;
  std::vector<unsigned char> buffer;
  uint64_t total = 0;
  SceneDeriver deriver;
  static constexpr uint16_t kNoChannel = 0xFFFF;
  std::vector<uint16_t> scene_channel_ids;  // MCAP channel per scene_channels() entry (if its source is recorded)
  std::vector<DerivedMessage> derived;      // reused
  std::atomic<uint64_t> derived_total{0};
  double cpu_before = 0.0;          // CPU of earlier record() calls (s)
  std::atomic<double> cpu_s{0.0};   // of every record() call so far (s), read by other threads
};

Recorder::Recorder(const std::string& mcap_path, const RecorderOptions& options)
    : impl_(std::make_unique<Impl>(mcap_path, options)) {}

Recorder::~Recorder() {
  try {
    stop();
  } catch (...) {  // stop() explicitly to see the error
  }
}

void Recorder::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] {
    static const std::atomic<bool> never{false};
    impl_->record(thread_stop_, never, 0.0, 0);
  });
}

void Recorder::run(const std::atomic<bool>& stop_flag, double duration_s, uint64_t max_messages) {
  impl_->record(stop_flag, thread_stop_, duration_s, max_messages);
  stop();
}

uint64_t Recorder::derived_messages() const { return impl_->derived_total.load(std::memory_order_relaxed); }

double Recorder::record_thread_cpu_s() const { return impl_->cpu_s.load(std::memory_order_relaxed); }

void Recorder::stop() {
  thread_stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (!impl_->writer.is_open()) return;
  const double cpu0 = thread_cpu_s();
  impl_->writer.close();  // the last chunk is compressed here: counted as the recorder's work
  impl_->cpu_s.store(impl_->cpu_before + thread_cpu_s() - cpu0, std::memory_order_relaxed);
  file_size_ = impl_->writer.bytes_written();
  final_counts_ = counts();
  // Participant gone before the file is reported: a later process on this domain starts clean.
  dds_delete(impl_->domain);
  impl_->domain = 0;
}

uint32_t Recorder::matched_writers(const std::string& topic_key) const {
  for (const auto& t : impl_->topics) {
    dds_subscription_matched_status_t st{};
    if (t->info.key == topic_key && impl_->domain > 0 && dds_get_subscription_matched_status(t->reader, &st) == 0) {
      return st.current_count;
    }
  }
  return 0;
}

bool Recorder::wait_for_writers(const std::vector<std::string>& topic_keys, double timeout_s) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    bool all = true;
    for (const auto& k : topic_keys) all = all && matched_writers(k) > 0;
    if (all) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::vector<TopicCount> Recorder::counts() const {
  if (impl_->domain <= 0) return final_counts_;
  std::vector<TopicCount> out;
  for (const auto& t : impl_->topics) {
    TopicCount c{t->info.key, t->info.dds_name, t->messages.load(), 0, 0};
    dds_subscription_matched_status_t st{};
    if (impl_->domain > 0 && dds_get_subscription_matched_status(t->reader, &st) == 0) {
      c.writers = st.current_count;
      c.writers_total = st.total_count;
    }
    out.push_back(c);
  }
  return out;
}
}  // namespace mavstack::recorder
