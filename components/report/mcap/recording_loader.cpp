#include "recording_loader.hpp"

#include <algorithm>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_reader.hpp"

namespace mavstack::report {
namespace {
// One reusable sample per schema: any recorded type decodes, so every topic gets its stamps and seq.
class Decoder {
 public:
  explicit Decoder(const msg::TypeEntry& type)
      : type_(type), support_(type.create_type_support()), sample_(support_->createData()) {}
  ~Decoder() { support_->deleteData(sample_); }
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;

  bool decode(const std::vector<std::uint8_t>& data) {
    return msg::deserialize_cdr(type_, data.data(), data.size(), sample_);
  }
  const msg::StampHeader& header() const { return type_.header_of(sample_); }
  /// The sample as T, if that is the schema's type.
  template <class T>
  const T* as() const {
    return &type_ == &msg::type_entry<T>() ? static_cast<const T*>(sample_) : nullptr;
  }

 private:
  const msg::TypeEntry& type_;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support_;
  void* sample_;
};

template <class T>
void sort_by_stamp(std::vector<T>* v) {
  std::stable_sort(v->begin(), v->end(), [](const T& a, const T& b) { return a.stamp_ns < b.stamp_ns; });
}

// DDS names as in idl/topics.yaml (the catalog lives in the DDS runtime, which this loader does not need).
const std::map<std::string, ChainTopic>& chain_topics() {
  static const std::map<std::string, ChainTopic> topics = {{"mavstack/imu", kImu},
                                                           {"mavstack/vehicle_state", kVehicleState},
                                                           {"mavstack/rate_thrust_command", kRateThrustCommand},
                                                           {"mavstack/angular_accel_thrust", kAngularAccelThrust},
                                                           {"mavstack/rotor_command", kRotorCommand}};
  return topics;
}
}  // namespace

Recording load_recording(const std::string& path) {
  Recording rec;
  rec.file = path;
  std::map<std::string, std::unique_ptr<Decoder>> decoders;  // by schema name; nullptr: unknown schema
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> stream_index;  // -> streams
  std::map<int, PhaseWindow> phases;  // by index: a re-sent phase replaces the earlier copy
  const recorder::McapReadResult read = recorder::read_mcap(path, [&](const recorder::McapMessage& m) {
    auto d = decoders.find(m.schema_name);
    if (d == decoders.end()) {
      const msg::TypeEntry* type = msg::find_type(m.schema_name);
      d = decoders.emplace(m.schema_name, type ? std::make_unique<Decoder>(*type) : nullptr).first;
    }
    Decoder* decoder = d->second.get();
    // The recorder's derived channels for Foxglove's 3-D panel (foxglove::* schemas): nothing the report reads.
    if (!decoder && m.schema_name.rfind("foxglove::", 0) == 0) return;
    if (!decoder || !decoder->decode(m.data)) return void(++rec.undecodable);
    const msg::StampHeader& h = decoder->header();

    std::string writer, sequence_writer;
    if (const auto* s = decoder->as<msg::ComponentStatus>()) {
      writer = s->component_name().to_string();
      sequence_writer = s->process_name().to_string() + ":" + std::to_string(s->pid());
      auto f = std::find_if(rec.final_status.begin(), rec.final_status.end(),
                            [&](const ComponentStatusSample& c) { return c.component == writer; });
      if (f == rec.final_status.end()) f = rec.final_status.insert(rec.final_status.end(), ComponentStatusSample{});
      // The newest in file order; a status from a restarted process replaces the old one's.
      f->component = writer;
      f->process = s->process_name().to_string();
      f->stamp_ns = h.stamp_ns();
      f->level = static_cast<int>(s->level());
      f->message = s->message().to_string();
      f->counters.clear();
      for (const msg::StatusCounter& c : s->counters()) f->counters.emplace_back(c.name().to_string(), c.value());
    }
    const auto key = std::make_tuple(m.topic, writer, sequence_writer);
    auto it = stream_index.find(key);
    if (it == stream_index.end()) {
      it = stream_index.emplace(key, rec.streams.size()).first;
      rec.streams.push_back(Stream{m.topic, writer, sequence_writer, {}});
    }
    rec.streams[it->second].messages.push_back({h.stamp_ns(), h.seq(), m.log_time_ns, m.publish_time_ns});

    if (const auto c = chain_topics().find(m.topic); c != chain_topics().end()) {
      // The IMU sample is the root of the chain; every later hop carries its stamp as sample_stamp_ns.
      rec.chain[c->second].push_back({c->second == kImu ? h.stamp_ns() : h.sample_stamp_ns(), m.publish_time_ns});
    }
    if (m.topic == "mavstack/ground_truth") {
      if (const auto* g = decoder->as<msg::GroundTruth>()) {
        TruthSample t;
        t.stamp_ns = h.stamp_ns();
        t.p_W = to_eigen(g->p_W());
        t.v_W = to_eigen(g->v_W());
        t.rotor_count = std::min<int>(g->rotor_count(), 8);
        t.rotor_speed_rad_s = g->rotor_speed_rad_s();
        rec.truth.push_back(t);
      }
    } else if (m.topic == "mavstack/controller_reference") {
      if (const auto* c = decoder->as<msg::ControllerReference>()) {
        rec.reference.push_back({h.stamp_ns(), to_eigen(c->p_ref_W()), to_eigen(c->v_ref_W())});
      }
    } else if (m.topic == "mavstack/vehicle_state") {
      if (const auto* v = decoder->as<msg::VehicleState>()) {
        const auto& cov = v->covariance_diag();
        rec.state.push_back({h.stamp_ns(), to_eigen(v->p_W()), Eigen::Vector3d(cov[0], cov[1], cov[2]),
                             (v->status_flags() & msg::STATE_OK) != 0u, (v->status_flags() & msg::STATE_DEGRADED) != 0u});
      }
    } else if (m.topic == "mavstack/flight_phase") {
      if (const auto* f = decoder->as<msg::FlightPhase>()) {
        phases[f->index()] = PhaseWindow{f->name().to_string(), f->index(), f->start_ns(), f->end_ns()};
      }
    }
  });
  rec.messages = read.messages;
  rec.damage_warning = recorder::damage_warning(path, read);
  sort_by_stamp(&rec.truth);
  sort_by_stamp(&rec.reference);
  sort_by_stamp(&rec.state);
  for (auto& [index, window] : phases) rec.phases.push_back(window);
  std::stable_sort(rec.phases.begin(), rec.phases.end(),
                   [](const PhaseWindow& a, const PhaseWindow& b) { return a.start_ns < b.start_ns; });
  return rec;
}
}  // namespace mavstack::report
