// Seed corpora of the harnesses, from the repository's own files, into the build tree:
//   fuzz_config      every YAML file of deploy/ and tests/, as the kind its folder or first key says (and
//                    as the generic kind); the component configs of deploy/ for every component type
//   fuzz_trajectory  deploy/trajectories/*.yaml, loaded and encoded (trajectory_input.hpp)
//   fuzz_allocator   each shipped vehicle, with no, one and two rotors lost, hover and attainable requests
//   fuzz_mcap        a recording of every topic type (as `mav record` names the channels), in each
//                    compression, and the same cut short
//   fuzz_cdr         the recording's samples, one file each, byte 0 the type
// usage: fuzz_seeds SOURCE_DIR OUT_DIR
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "config_kinds.hpp"
#include "mavstack/builtin/builtin.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/header.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_writer.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "sample_fill.hpp"
#include "trajectory_input.hpp"

namespace fs = std::filesystem;
using namespace mavstack;

namespace {
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string slug(const fs::path& p, const fs::path& root) {
  std::string s = fs::relative(p, root).string();
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

// The kind of a YAML file: its first key for the runtime's files, else its folder.
int config_kind(const fs::path& p, const std::string& text) {
  const std::string dir = p.parent_path().filename().string();
  const std::string name = p.filename().string();
  auto starts = [&](const char* key) { return text.find(std::string("\n") + key + ":") != std::string::npos ||
                                              text.rfind(std::string(key) + ":", 0) == 0; };
  if (starts("deployment")) return fuzz::kDeployment;
  if (starts("process")) return fuzz::kProcess;
  if (starts("scenario")) return fuzz::kScenario;
  if (dir == "vehicles") return fuzz::kVehicle;
  if (dir == "trajectories") return fuzz::kTrajectoryRequest;
  if (dir == "sim") return fuzz::kSim;
  if (name == "rate_control.yaml") return fuzz::kRateController;
  if (name == "position_control.yaml") return fuzz::kPositionController;
  if (dir == "estimation") return fuzz::kEstimator;
  if (dir == "sysid") return fuzz::kComponentConfig;
  return fuzz::kGeneric;
}

std::string config_seed(int kind, int sub, const std::string& text) {
  return std::string(1, static_cast<char>(kind)) + static_cast<char>(sub) + text;
}

void config_seeds(const fs::path& src, const fs::path& out) {
  fs::create_directories(out);
  std::vector<fs::path> files;
  for (const char* dir : {"deploy", "tests"}) {
    for (const auto& e : fs::recursive_directory_iterator(src / dir)) {
      if (e.is_regular_file() && e.path().extension() == ".yaml" &&
          e.path().string().find("node_modules") == std::string::npos) {
        files.push_back(e.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  const int types = static_cast<int>(runtime::builtin_registry().entries().size());
  for (const fs::path& p : files) {
    const std::string text = read(p);
    const std::string name = slug(p, src);
    const int kind = config_kind(p, text);
    write(out / (name + ".k" + std::to_string(kind)), config_seed(kind, 0, text));
    write(out / (name + ".generic"), config_seed(fuzz::kGeneric, 0, text));
    // Component configs (the files processes name under `config:`) for every component type.
    const std::string dir = p.parent_path().filename().string();
    if (p.string().find("/deploy/") != std::string::npos &&
        (dir == "control" || dir == "estimation" || dir == "sim" || dir == "sysid")) {
      for (int t = 0; t < types; ++t) {
        write(out / (name + ".component" + std::to_string(t)), config_seed(fuzz::kComponentConfig, t, text));
      }
    }
  }
  std::printf("fuzz_config: %zu files\n", files.size());
}

void trajectory_seeds(const fs::path& src, const fs::path& out) {
  fs::create_directories(out);
  int n = 0;
  for (const auto& e : fs::directory_iterator(src / "deploy/trajectories")) {
    const trajectory::TrajectoryRequest r =
        trajectory::load_trajectory_request(config::ConfigNode::load_file(e.path().string()));
    write(out / e.path().stem(), fuzz::encode_trajectory(r));
    ++n;
  }
  std::printf("fuzz_trajectory: %d requests\n", n);
}

void allocator_seeds(const fs::path& src, const fs::path& out) {
  fs::create_directories(out);
  std::vector<fs::path> vehicles;
  for (const auto& e : fs::directory_iterator(src / "deploy/vehicles")) {
    if (e.path().extension() == ".yaml") vehicles.push_back(e.path());
  }
  std::sort(vehicles.begin(), vehicles.end());  // the harness's order
  for (std::size_t v = 0; v < vehicles.size(); ++v) {
    for (const std::uint8_t mask : {0x00, 0x01, 0x03, 0x05}) {
      fuzz::Output hover;  // u_i = (0, 0, 0, g)
      hover.byte(static_cast<std::uint8_t>(v));
      hover.byte(mask);
      hover.byte(0);
      for (const double u : {0.0, 0.0, 0.0, 9.8}) hover.number(u);
      write(out / (vehicles[v].stem().string() + "_hover_" + std::to_string(mask)), hover.bytes());
      std::string attainable{static_cast<char>(v), static_cast<char>(mask), 1};
      for (int i = 0; i < 8; ++i) attainable += static_cast<char>(40 + 25 * i);
      write(out / (vehicles[v].stem().string() + "_attainable_" + std::to_string(mask)), attainable);
    }
  }
  std::printf("fuzz_allocator: %zu vehicles\n", vehicles.size());
}

// Every topic type on its catalog topic, three samples each, stamped 1 ms apart.
void recording(const fs::path& path, recorder::McapCompression compression, std::vector<std::string>* cdr) {
  recorder::McapWriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = 4096;  // several chunks
  recorder::McapWriter writer(path.string(), options);
  std::map<std::string, std::uint16_t> channels;
  std::uint64_t stamp = 1'000'000'000;
  for (int round = 0; round < 3; ++round) {
    for (const dds::TopicInfo& t : dds::TopicCatalog::builtin().topics()) {
      const msg::TypeEntry* type = msg::find_type(t.type);
      if (type == nullptr) continue;
      if (channels.count(t.dds_name) == 0) {
        const std::uint16_t schema = writer.add_schema(t.type, "omgidl", msg::self_contained_idl(type->idl_family));
        channels[t.dds_name] = writer.add_channel(schema, t.dds_name, "cdr");
      }
      test::AnySample sample(*type);
      test::fill_sample(*type, sample.get(), static_cast<std::uint64_t>(round * 100 + channels[t.dds_name]));
      msg::StampHeader& h = type->mutable_header_of(sample.get());
      h.stamp_ns(stamp);
      h.seq(static_cast<std::uint64_t>(round + 1));
      const std::vector<std::uint8_t> bytes = test::cdr_bytes(*type, sample.get());
      writer.write_message(channels[t.dds_name], stamp, stamp, bytes.data(), bytes.size());
      if (cdr != nullptr) {
        const auto index = static_cast<char>(type - msg::type_table().data());
        cdr->push_back(std::string(1, index) + std::string(bytes.begin(), bytes.end()));
      }
      stamp += 1'000'000;
    }
  }
  writer.close();
}

void mcap_and_cdr_seeds(const fs::path& out_mcap, const fs::path& out_cdr) {
  fs::create_directories(out_mcap);
  fs::create_directories(out_cdr);
  std::vector<std::string> cdr;
  recording(out_mcap / "all_topics_none.mcap", recorder::McapCompression::kNone, &cdr);
  recording(out_mcap / "all_topics_lz4.mcap", recorder::McapCompression::kLz4, nullptr);
  recording(out_mcap / "all_topics_zstd.mcap", recorder::McapCompression::kZstd, nullptr);
  const std::string whole = read(out_mcap / "all_topics_none.mcap");
  write(out_mcap / "all_topics_cut", whole.substr(0, whole.size() * 2 / 3));
  for (std::size_t i = 0; i < cdr.size(); ++i) write(out_cdr / ("sample_" + std::to_string(i)), cdr[i]);
  std::printf("fuzz_mcap: 4 recordings; fuzz_cdr: %zu samples\n", cdr.size());
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_seeds SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  try {
    const fs::path src = argv[1], out = argv[2];
    fs::remove_all(out);
    config_seeds(src, out / "fuzz_config");
    trajectory_seeds(src, out / "fuzz_trajectory");
    allocator_seeds(src, out / "fuzz_allocator");
    mcap_and_cdr_seeds(out / "fuzz_mcap", out / "fuzz_cdr");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
