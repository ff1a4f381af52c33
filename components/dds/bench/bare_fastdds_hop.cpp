// The reference side of hop_latency_bench: the publisher and subscriber as the Fast DDS examples write them,
// with the same XML file, profiles and type as the runtime, so the two differ only by our layer; and the
// relays of its bare ring (--chain), each forwarding every sample unchanged. No DDS
// deadline on either side: the runtime monitors its topics' deadlines itself (DeadlineMonitor), which is
// part of the layer measured.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "hop_common.hpp"
#include "mavstack/msg/sensorsPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace mavstack::bench {
namespace {
struct MatchWait {
  std::mutex mutex;
  std::condition_variable cv;
  int matched{0};

  void set(int n) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      matched = n;
    }
    cv.notify_all();
  }
  bool wait(int n, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return matched >= n; });
  }
};

struct WriterListener : public fdds::DataWriterListener {
  MatchWait match;
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    match.set(s.current_count);
  }
};

struct ReaderListener : public fdds::DataReaderListener {
  explicit ReaderListener(HopRecorder& r) : recorder(r) {}
  HopRecorder& recorder;
  MatchWait match;
  msg::ImuSample sample;  // only the listener thread touches it

  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      const std::uint64_t now = clock::now_ns();
      if (info.valid_data) recorder.on_sample(now, sample.header());
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    match.set(s.current_count);
  }
};

// A ring's relay: forwards each sample of its main input (0) unchanged, first, and records after, so that
// the recording is not on the ring's path. With other inputs it waits for them too, as the stack's rate
// loop (trigger: command) waits for the IMU sample and the estimator's state of step k as well as the
// command: sample k goes out once every input has delivered seq k, from whichever input came last.
struct JoinRelay {
  JoinRelay(HopRecorder& r, std::size_t inputs) : recorder(r), newest(inputs, 0) {}
  HopRecorder& recorder;
  fdds::DataWriter* writer{nullptr};  // set before the readers exist
  std::mutex mutex;
  std::vector<std::uint64_t> newest;  // per input: the newest seq delivered
  msg::ImuSample pending;              // the main input's newest sample, until forwarded
  bool has_pending{false};

  void on_sample(std::size_t input, const msg::ImuSample& s, std::uint64_t now) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::uint64_t seq = s.header().seq();
    newest[input] = std::max(newest[input], seq);
    if (input == 0) {
      pending = s;
      has_pending = true;
    }
    if (has_pending) {
      const std::uint64_t k = pending.header().seq();
      if (std::all_of(newest.begin(), newest.end(), [&](std::uint64_t n) { return n >= k; })) {
        writer->write(&pending);
        has_pending = false;
      }
    }
    if (input == 0) recorder.on_sample(now, s.header());
  }
};

struct JoinInput : public fdds::DataReaderListener {
  JoinInput(JoinRelay& j, std::size_t i) : join(j), input(i) {}
  JoinRelay& join;
  std::size_t input;
  MatchWait match;
  msg::ImuSample sample;

  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      const std::uint64_t now = clock::now_ns();
      if (info.valid_data) join.on_sample(input, sample, now);
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    match.set(s.current_count);
  }
};

// Participant with the ImuSample type; no participant listener: one with StatusMask::all() would swallow
// on_data_available.
struct BareParticipant {
  fdds::DomainParticipant* participant{nullptr};
  fdds::Publisher* publisher{nullptr};
  fdds::Subscriber* subscriber{nullptr};
  std::string type_name;
  const HopConfig& config;

  explicit BareParticipant(const HopConfig& c) : config(c) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(c.qos_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("bare: cannot load '" + c.qos_file + "'");
    }
    participant = factory->create_participant_with_profile(static_cast<fdds::DomainId_t>(c.domain_id),
                                                           c.participant_profile);
    if (participant == nullptr) throw std::runtime_error("bare: cannot create participant '" + c.participant_profile + "'");
    fdds::TypeSupport type(new msg::ImuSamplePubSubType());
    if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      release();
      throw std::runtime_error("bare: cannot register ImuSample");
    }
    type_name = type.get_type_name();
  }
  ~BareParticipant() { release(); }
  BareParticipant(const BareParticipant&) = delete;
  BareParticipant& operator=(const BareParticipant&) = delete;

  fdds::Topic* topic(const std::string& name) {
    fdds::Topic* t = participant->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw std::runtime_error("bare: cannot create topic '" + name + "'");
    return t;
  }
  fdds::DataWriter* writer(const std::string& topic_name, fdds::DataWriterListener* listener) {
    if (publisher == nullptr) publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (publisher == nullptr) throw std::runtime_error("bare: cannot create publisher");
    fdds::DataWriterQos qos;
    if (publisher->get_datawriter_qos_from_profile(config.qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("bare: no data_writer profile '" + config.qos_profile + "'");
    }
    fdds::DataWriter* w =
        publisher->create_datawriter(topic(topic_name), qos, listener, fdds::StatusMask::publication_matched());
    if (w == nullptr) throw std::runtime_error("bare: cannot create DataWriter on '" + topic_name + "'");
    return w;
  }
  fdds::DataReader* reader(const std::string& topic_name, fdds::DataReaderListener* listener) {
    if (subscriber == nullptr) subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber == nullptr) throw std::runtime_error("bare: cannot create subscriber");
    fdds::DataReaderQos qos;
    if (subscriber->get_datareader_qos_from_profile(config.qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("bare: no data_reader profile '" + config.qos_profile + "'");
    }
    fdds::DataReader* r = subscriber->create_datareader(
        topic(topic_name), qos, listener, fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched());
    if (r == nullptr) throw std::runtime_error("bare: cannot create DataReader on '" + topic_name + "'");
    return r;
  }

  void release() {
    if (participant == nullptr) return;
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
  }
};
}  // namespace

bool run_bare_publisher(const HopConfig& c, const PeerReady& peer_ready) {
  BareParticipant p(c);
  WriterListener listener;
  fdds::DataWriter* writer = p.writer(c.topic_name, &listener);
  const bool ok = listener.match.wait(1, c.match_timeout_s) && peer_ready();
  if (ok) publish_loop(c, [&](msg::ImuSample& s) { writer->write(&s); });
  writer->set_listener(nullptr);
  p.release();
  return ok;
}

bool run_bare_subscriber(const HopConfig& c, HopRecorder& recorder, const std::function<void()>& ready) {
  BareParticipant p(c);
  ReaderListener listener(recorder);
  fdds::DataReader* reader = p.reader(c.topic_name, &listener);
  const bool ok = listener.match.wait(1, c.match_timeout_s);
  if (ok) {
    ready();
    recorder.wait_done(receive_timeout_s(c), kIdleTimeoutS);
  }
  reader->set_listener(nullptr);
  p.release();
  return ok;
}

bool run_bare_ring_source(const HopConfig& c, const std::string& out_topic, const std::string& in_topic,
                          HopRecorder& recorder, const PeerReady& peers_ready, int out_readers) {
  BareParticipant p(c);
  WriterListener writer_listener;
  ReaderListener reader_listener(recorder);
  fdds::DataWriter* writer = p.writer(out_topic, &writer_listener);
  fdds::DataReader* reader = p.reader(in_topic, &reader_listener);
  const bool ok = writer_listener.match.wait(out_readers, c.match_timeout_s) &&
                  reader_listener.match.wait(1, c.match_timeout_s) && peers_ready();
  if (ok) {
    publish_loop(c, [&](msg::ImuSample& s) { writer->write(&s); });
    recorder.wait_done(kIdleTimeoutS, kIdleTimeoutS);  // the last samples are still on their way round
  }
  reader->set_listener(nullptr);
  writer->set_listener(nullptr);
  p.release();
  return ok;
}

bool run_bare_relay(const HopConfig& c, const std::string& in_topic, const std::string& out_topic,
                    HopRecorder& recorder, const std::function<void()>& ready,
                    const std::vector<std::string>& join_topics, int out_readers) {
  BareParticipant p(c);
  WriterListener writer_listener;
  JoinRelay relay(recorder, 1 + join_topics.size());
  relay.writer = p.writer(out_topic, &writer_listener);
  std::vector<std::unique_ptr<JoinInput>> inputs;
  std::vector<fdds::DataReader*> readers;
  for (std::size_t i = 0; i <= join_topics.size(); ++i) {
    inputs.push_back(std::make_unique<JoinInput>(relay, i));
    readers.push_back(p.reader(i == 0 ? in_topic : join_topics[i - 1], inputs.back().get()));
  }
  const bool ok =
      writer_listener.match.wait(out_readers, c.match_timeout_s) &&
      std::all_of(inputs.begin(), inputs.end(), [&](const auto& in) { return in->match.wait(1, c.match_timeout_s); });
  if (ok) {
    ready();
    recorder.wait_done(receive_timeout_s(c), kIdleTimeoutS);
  }
  for (fdds::DataReader* r : readers) r->set_listener(nullptr);
  relay.writer->set_listener(nullptr);
  p.release();
  return ok;
}
}  // namespace mavstack::bench
