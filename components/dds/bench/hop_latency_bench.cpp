// hop_latency_bench: one-hop latency of the 'imu' topic at 1 kHz between two processes, through our runtime
// (dds::Writer / dds::Reader) and through bare Fast DDS with the same type and XML profiles.
// The parent publishes; for every run it forks+execs itself as the subscriber (--role sub), which measures
// clock::now_ns() on reception minus the stamp taken just before write() (CLOCK_MONOTONIC is host-wide)
// and reports back over a pipe. Runs alternate runtime, bare, runtime, bare... each on its own domain.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hop_common.hpp"
#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/scheduling.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"

namespace mavstack::bench {
namespace {
constexpr const char* kTopicKey = "imu";
constexpr const char* kParticipantProfile = "mavstack_localhost";
constexpr double kReportTimeoutS = 10.0;  // publishing done -> subscriber's result line

struct Options {
  std::string role{"parent"};  // parent | sub
  std::string impl;            // runtime | bare (sub only)
  int domain{-1};
  int count{5000};
  int rounds{2};
  int warmup{200};
  int domain_base{150};
  std::string data_sharing{"auto"};  // auto: as in the XML file; off: a copy with data sharing off
  std::string qos_file;              // sub only: the file the parent chose
  int report_fd{-1};                 // sub only
  int chain{0};                      // >= 2: a bare ring of this many processes instead of the one-hop runs
  std::vector<int> cpus;             // chain: the CPU of each stage (empty: any)
  int priority{0};                   // chain: SCHED_FIFO priority of every stage (0: normal scheduling)
  int index{0};                      // relay only: its stage, 1..chain-1
  std::string shape{"ring"};         // chain: ring | control (the stack's dataflow, --chain 5 only)
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "hop_latency_bench: " << why << "\n"
            << "usage: hop_latency_bench [--count N=5000] [--rounds R=2] [--warmup W=200] [--domain-base D=150]\n"
            << "                         [--data-sharing auto|off]\n"
            << "       hop_latency_bench --chain N [--cpus C0,C1,...] [--priority P] [--count N] [--warmup W]\n"
            << "                         [--domain-base D] [--shape ring|control]\n"
            << "                         a bare Fast DDS ring of N processes; --shape control (N = 5): stage 3\n"
            << "                         also reads stages 0 and 1, as the stack's rate loop does\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage("missing value after " + a);
    const std::string v = argv[++i];
    const auto number = [&] {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end != '\0' || n < 0 || n > 100000000) usage("bad number for " + a + ": " + v);
      return static_cast<int>(n);
    };
    if (a == "--role") o.role = v;
    else if (a == "--impl") o.impl = v;
    else if (a == "--domain") o.domain = number();
    else if (a == "--count") o.count = number();
    else if (a == "--rounds") o.rounds = number();
    else if (a == "--warmup") o.warmup = number();
    else if (a == "--domain-base") o.domain_base = number();
    else if (a == "--data-sharing") o.data_sharing = v;
    else if (a == "--qos-file") o.qos_file = v;
    else if (a == "--report-fd") o.report_fd = number();
    else if (a == "--chain") o.chain = number();
    else if (a == "--priority") o.priority = number();
    else if (a == "--index") o.index = number();
    else if (a == "--shape") o.shape = v;
    else if (a == "--cpus") {
      std::stringstream in(v);
      for (std::string item; std::getline(in, item, ',');) {
        char* end = nullptr;
        const long cpu = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || cpu < 0 || cpu > 1023) usage("bad CPU in --cpus: " + v);
        o.cpus.push_back(static_cast<int>(cpu));
      }
    } else usage("unknown option " + a);
  }
  if (o.chain != 0) {
    if (o.chain < 2 || o.chain > 16) usage("--chain is 2..16 stages");
    if (!o.cpus.empty() && static_cast<int>(o.cpus.size()) != o.chain) usage("--cpus needs one CPU per stage");
    if (o.priority > 99) usage("--priority is 0..99");
    if (o.shape != "ring" && o.shape != "control") usage("--shape is ring or control");
    if (o.shape == "control" && o.chain != 5) usage("--shape control needs --chain 5");
    if (o.domain_base > 232) usage("--domain-base past 232");
    if (o.role == "relay" && (o.index < 1 || o.index >= o.chain || o.domain < 0 || o.report_fd < 0)) {
      usage("--role relay needs --index 1..chain-1, --domain and --report-fd");
    }
    if (o.role == "relay" || o.role == "parent") return o;
  }
  if (o.count < 1 || o.rounds < 1) usage("--count and --rounds must be >= 1");
  if (o.data_sharing != "auto" && o.data_sharing != "off") usage("--data-sharing is auto or off");
  if (o.role == "sub" && ((o.impl != "runtime" && o.impl != "bare") || o.domain < 0 || o.report_fd < 0)) {
    usage("--role sub needs --impl runtime|bare, --domain and --report-fd");
  }
  if (o.role != "sub" && o.role != "parent") usage("--role is sub (internal) or omitted");
  if (o.domain_base + 2 * o.rounds - 1 > 232) usage("domain ids past 232: lower --domain-base or --rounds");
  return o;
}

HopConfig config_for(const Options& o, const std::string& qos_file) {
  const dds::TopicInfo& t = dds::TopicCatalog::builtin().get(kTopicKey);
  HopConfig c;
  c.qos_file = qos_file;
  c.participant_profile = kParticipantProfile;
  c.topic_name = t.dds_name;
  c.qos_profile = t.qos_profile;
  c.rate_hz = t.rate_hz;
  c.warmup = o.warmup;
  c.count = o.count;
  return c;
}

// ---- runtime side ------------------------------------------------------------------------------------

dds::ParticipantOptions participant_options(const HopConfig& c, const char* name) {
  dds::ParticipantOptions p;
  p.domain_id = c.domain_id;
  p.name = name;
  p.profile = c.participant_profile;
  p.qos_file = c.qos_file;
  return p;
}

bool run_runtime_publisher(const HopConfig& c, const PeerReady& peer_ready) {
  dds::Participant participant(participant_options(c, "hop_pub"));
  dds::Writer<msg::ImuSample> writer(participant, kTopicKey);
  if (!writer.wait_for_matched(1, c.match_timeout_s) || !peer_ready()) return false;
  publish_loop(c, [&](msg::ImuSample& s) { writer.write(s); });
  return true;
}

bool run_runtime_subscriber(const HopConfig& c, HopRecorder& recorder, const std::function<void()>& ready) {
  dds::Participant participant(participant_options(c, "hop_sub"));
  dds::Reader<msg::ImuSample> reader(participant, kTopicKey, [&](const msg::ImuSample& s, const dds::SampleInfo&) {
    recorder.on_sample(clock::now_ns(), s.header());
  });
  if (!reader.wait_for_matched(1, c.match_timeout_s)) return false;
  ready();
  recorder.wait_done(receive_timeout_s(c), kIdleTimeoutS);
  return true;
}

// ---- subscriber process ------------------------------------------------------------------------------

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("report pipe: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

int subscriber_main(const Options& o) {
  HopConfig c = config_for(o, o.qos_file);
  c.domain_id = o.domain;
  HopRecorder recorder(c);
  const auto ready = [&] { write_all(o.report_fd, "ready\n"); };
  const bool matched = o.impl == "runtime" ? run_runtime_subscriber(c, recorder, ready)
                                           : run_bare_subscriber(c, recorder, ready);
  if (!matched) {
    std::cerr << "hop_latency_bench sub: no writer matched within " << c.match_timeout_s << " s\n";
    return 1;
  }
  write_all(o.report_fd, recorder.result_line());  // after the reader is gone: nothing records any more
  return 0;
}

// The ring's topics: stage i writes ring_topic(i), stage i+1 (mod n) reads it; all on the 'imu' profile.
std::string ring_topic(const HopConfig& c, int i) { return c.topic_name + "_ring" + std::to_string(i); }

// --shape control: the stack's loop, plant (0) -> estimator (1) -> outer loop (2) -> rate loop (3) ->
// allocator (4) -> plant, where the rate loop also reads the plant's IMU and the estimator's state.
constexpr int kControlJoinStage = 3;
bool control_shape(const Options& o) { return o.shape == "control"; }
// The other stages whose topic stage `stage` reads besides its predecessor's.
std::vector<int> joined_stages(const Options& o, int stage) {
  return control_shape(o) && stage == kControlJoinStage ? std::vector<int>{0, 1} : std::vector<int>{};
}
// How many readers stage `stage`'s topic has.
int readers_of(const Options& o, int stage) {
  const auto j = joined_stages(o, kControlJoinStage);
  return 1 + static_cast<int>(std::count(j.begin(), j.end(), stage));
}

// Pins the calling stage to its CPU of --cpus (none given: any) at --priority.
void schedule_stage(const Options& o, int stage, const std::string& name) {
  scheduling::apply_scheduling(name, o.cpus.empty() ? std::vector<int>{} : std::vector<int>{o.cpus[stage]}, o.priority);
}

int relay_main(const Options& o) {
  HopConfig c = config_for(o, o.qos_file);
  c.domain_id = o.domain;
  schedule_stage(o, o.index, "relay " + std::to_string(o.index));
  HopRecorder recorder(c);
  const auto ready = [&] { write_all(o.report_fd, "ready\n"); };
  std::vector<std::string> joined;
  for (int stage : joined_stages(o, o.index)) joined.push_back(ring_topic(c, stage));
  if (!run_bare_relay(c, ring_topic(c, o.index - 1), ring_topic(c, o.index), recorder, ready, joined,
                      readers_of(o, o.index))) {
    std::cerr << "hop_latency_bench relay " << o.index << ": not matched within " << c.match_timeout_s << " s\n";
    return 1;
  }
  write_all(o.report_fd, recorder.result_line());
  return 0;
}

// ---- parent ------------------------------------------------------------------------------------------

class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  ~LineReader() { ::close(fd_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// false on EOF or timeout.
  bool read_line(std::string& line, double timeout_s) {
    const std::uint64_t deadline = clock::now_ns() + static_cast<std::uint64_t>(timeout_s * 1e9);
    for (;;) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return true;
      }
      const std::uint64_t now = clock::now_ns();
      if (now >= deadline) return false;
      pollfd p{fd_, POLLIN, 0};
      const int r = ::poll(&p, 1, static_cast<int>((deadline - now) / 1000000 + 1));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) return false;
      char chunk[65536];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

struct RunResult {
  std::string impl;
  int round{0};
  int domain{0};
  bool ok{false};
  std::size_t received{0};
  std::size_t count{0};
  std::vector<double> latency_us;
  std::string error;
};

// Reaps the child, killing it if it has not exited by the deadline.
int reap(pid_t pid, double timeout_s) {
  const std::uint64_t deadline = clock::now_ns() + static_cast<std::uint64_t>(timeout_s * 1e9);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (clock::now_ns() >= deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    clock::sleep_until_ns(clock::now_ns() + 20000000);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Forks and execs this program with `args` and --report-fd; *read_fd gets the pipe's read end.
pid_t spawn_self(std::vector<std::string> args, int* read_fd) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  args.insert(args.begin(), "hop_latency_bench");
  args.push_back("--report-fd");
  args.push_back(std::to_string(fds[1]));
  // Built before fork: the child only calls async-signal-safe functions before exec.
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::fcntl(fds[1], F_SETFD, 0);  // the write end survives exec; the read end (CLOEXEC) does not
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  *read_fd = fds[0];
  return pid;
}

// Parses a HopRecorder::result_line into r (ok, received, count, latency_us), or sets r.error.
void parse_result(const std::string& line, const std::string& who, RunResult& r) {
  if (line.rfind("result ", 0) != 0) {
    r.error = "no result from " + who;
    return;
  }
  std::istringstream in(line.substr(7));
  in >> r.received >> r.count;
  r.latency_us.reserve(r.received);
  for (std::uint64_t ns; in >> ns;) r.latency_us.push_back(static_cast<double>(ns) / 1000.0);
  r.ok = r.latency_us.size() == r.received;
  if (!r.ok) r.error = "malformed result line from " + who;
}

void read_result(LineReader& from_child, const std::string& who, RunResult& r) {
  std::string line;
  parse_result(from_child.read_line(line, kReportTimeoutS) ? line : std::string(), who, r);
}

RunResult run_one(const Options& o, const HopConfig& base, const std::string& impl, int round, int domain) {
  RunResult r;
  r.impl = impl;
  r.round = round;
  r.domain = domain;
  HopConfig c = base;
  c.domain_id = domain;

  int read_fd = -1;
  const pid_t pid = spawn_self({"--role", "sub", "--impl", impl, "--domain", std::to_string(domain), "--count",
                                std::to_string(o.count), "--warmup", std::to_string(o.warmup), "--qos-file", c.qos_file},
                               &read_fd);
  LineReader from_child(read_fd);

  std::string line;
  const PeerReady peer_ready = [&] { return from_child.read_line(line, c.match_timeout_s) && line == "ready"; };
  bool published = false;
  try {
    published = impl == "runtime" ? run_runtime_publisher(c, peer_ready) : run_bare_publisher(c, peer_ready);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  if (published) {
    read_result(from_child, "the subscriber", r);
  } else if (r.error.empty()) {
    r.error = "no match within " + std::to_string(c.match_timeout_s) + " s";
  }
  const int status = reap(pid, r.ok ? kReportTimeoutS : 1.0);
  if (status != 0 && r.ok) {
    r.ok = false;
    r.error = "subscriber exited with status " + std::to_string(status);
  }
  if (r.count == 0) r.count = static_cast<std::size_t>(o.count);
  return r;
}

// The XML file with data sharing off in the two 'control' profiles: the runtime takes QoS only from XML.
std::string data_sharing_off_copy(const std::string& source) {
  std::ifstream in(source);
  if (!in) throw std::runtime_error("cannot read '" + source + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string xml = buffer.str();
  for (const char* open : {"<data_writer profile_name=\"control\">", "<data_reader profile_name=\"control\">"}) {
    const std::size_t at = xml.find(open);
    const std::size_t qos_end = at == std::string::npos ? at : xml.find("</qos>", at);
    if (qos_end == std::string::npos) throw std::runtime_error(std::string("no ") + open + "<qos> in '" + source + "'");
    xml.insert(qos_end, "<data_sharing><kind>OFF</kind></data_sharing>");
  }
  std::string path = "/tmp/hop_latency_bench_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(path) << xml;
  return path;
}

std::string us(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", v);
  return s;
}
std::string ratio(double a, double b) {
  if (b <= 0.0) return "n/a";
  char s[32];
  std::snprintf(s, sizeof s, "%.2f", a / b);
  return s;
}

LatencySummary summarize(const std::vector<const RunResult*>& runs) {
  LatencyStats stats(1u << 24);
  for (const RunResult* r : runs) {
    for (double v : r->latency_us) stats.add(v);
  }
  return stats.summary();
}

void print_row(const std::string& impl, const std::string& round, std::size_t received, std::size_t count,
               const LatencySummary& s) {
  const double lost = count == 0 ? 0.0 : 100.0 * static_cast<double>(count - received) / static_cast<double>(count);
  char lost_text[32];
  std::snprintf(lost_text, sizeof lost_text, "%.2f", lost);
  std::cout << "| " << impl << " | " << round << " | " << received << " | " << lost_text << " | " << us(s.p50) << " | "
            << us(s.p90) << " | " << us(s.p99) << " | " << us(s.max) << " |\n";
}

int parent_main(const Options& o) {
  std::string qos_file = dds::default_qos_file();
  if (o.data_sharing == "off") qos_file = data_sharing_off_copy(qos_file);
  const HopConfig base = config_for(o, qos_file);
  std::cout << "hop_latency_bench: topic '" << base.topic_name << "' (" << base.rate_hz << " Hz, profile '"
            << base.qos_profile << "'; ours monitors a "
            << dds::TopicCatalog::builtin().get(kTopicKey).deadline_s() * 1e3 << " ms deadline), participant profile '"
            << base.participant_profile << "', data sharing " << o.data_sharing << ", " << o.count
            << " samples per run after " << o.warmup << " warm-up, " << o.rounds << " rounds, domains "
            << o.domain_base << ".." << o.domain_base + 2 * o.rounds - 1 << "\nqos file: " << qos_file << "\n\n";

  std::vector<RunResult> results;
  int domain = o.domain_base;
  for (int round = 1; round <= o.rounds; ++round) {
    for (const char* impl : {"runtime", "bare"}) {
      results.push_back(run_one(o, base, impl, round, domain++));
      const RunResult& r = results.back();
      std::cerr << "run " << impl << " round " << round << " (domain " << r.domain << "): "
                << (r.ok ? std::to_string(r.received) + "/" + std::to_string(r.count) + " received" : r.error)
                << "\n";
    }
  }
  if (o.data_sharing == "off") std::remove(qos_file.c_str());

  std::cout << "| impl | round | received | lost % | p50 (us) | p90 (us) | p99 (us) | max (us) |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  std::vector<const RunResult*> pooled_runtime, pooled_bare;
  for (const RunResult& r : results) {
    print_row(r.impl, std::to_string(r.round), r.received, r.count, summarize({&r}));
    (r.impl == "runtime" ? pooled_runtime : pooled_bare).push_back(&r);
  }
  const auto totals = [](const std::vector<const RunResult*>& runs) {
    std::size_t received = 0, count = 0;
    for (const RunResult* r : runs) {
      received += r->received;
      count += r->count;
    }
    return std::make_pair(received, count);
  };
  const LatencySummary all_runtime = summarize(pooled_runtime), all_bare = summarize(pooled_bare);
  print_row("runtime", "pooled", totals(pooled_runtime).first, totals(pooled_runtime).second, all_runtime);
  print_row("bare", "pooled", totals(pooled_bare).first, totals(pooled_bare).second, all_bare);

  std::cout << "\n| round | p50 runtime/bare | p99 runtime/bare |\n|---|---|---|\n";
  for (std::size_t i = 0; i + 1 < results.size(); i += 2) {
    const LatencySummary a = summarize({&results[i]}), b = summarize({&results[i + 1]});
    std::cout << "| " << results[i].round << " | " << ratio(a.p50, b.p50) << " | " << ratio(a.p99, b.p99) << " |\n";
  }
  std::cout << "| pooled | " << ratio(all_runtime.p50, all_bare.p50) << " | " << ratio(all_runtime.p99, all_bare.p99)
            << " |\n";

  // Data must actually flow: every run failing or getting under half its samples fails the program.
  int status = 0;
  for (const RunResult& r : results) {
    if (!r.ok || 2 * r.received < r.count) {
      std::cerr << "hop_latency_bench: " << r.impl << " round " << r.round << " received " << r.received << "/"
                << r.count << (r.error.empty() ? "" : " (" + r.error + ")") << "\n";
      status = 1;
    }
  }
  return status;
}

// A bare Fast DDS ring of o.chain processes at the topic's rate: this process publishes, stages 1..n-1
// each forward every sample to the next, and the sample's return here is one ring latency: the sum of
// n bare hops in sequence, pinned and prioritized as the stack's processes can be (--cpus, --priority).
int chain_main(const Options& o) {
  const std::string qos_file = dds::default_qos_file();
  HopConfig c = config_for(o, qos_file);
  c.domain_id = o.domain_base;
  std::cout << "hop_latency_bench: bare " << (control_shape(o) ? "control-shaped " : "") << "ring of " << o.chain
            << " processes on '" << ring_topic(c, 0) << "'.., "
            << c.rate_hz << " Hz, profile '" << c.qos_profile << "', CPUs "
            << (o.cpus.empty() ? std::string("any") : scheduling::cpu_list(o.cpus)) << ", "
            << (o.priority > 0 ? "SCHED_FIFO " + std::to_string(o.priority) : std::string("normal scheduling")) << ", "
            << o.count << " samples after " << o.warmup << " warm-up, domain " << c.domain_id << "\n\n";
  std::vector<std::string> base_args = {"--role", "relay", "--chain", std::to_string(o.chain), "--priority",
                                        std::to_string(o.priority), "--domain", std::to_string(c.domain_id),
                                        "--count", std::to_string(o.count), "--warmup", std::to_string(o.warmup),
                                        "--qos-file", qos_file, "--shape", o.shape};
  if (!o.cpus.empty()) {
    base_args.push_back("--cpus");
    base_args.push_back(scheduling::cpu_list(o.cpus));
  }
  // Children first: forked before this process changes its own scheduling, each sets its own.
  std::vector<pid_t> pids;
  std::vector<std::unique_ptr<LineReader>> from_relay;
  for (int i = 1; i < o.chain; ++i) {
    std::vector<std::string> args = base_args;
    args.push_back("--index");
    args.push_back(std::to_string(i));
    int fd = -1;
    pids.push_back(spawn_self(args, &fd));
    from_relay.push_back(std::make_unique<LineReader>(fd));
  }
  schedule_stage(o, 0, "ring source");
  HopRecorder recorder(c);
  const PeerReady relays_ready = [&] {
    std::string line;
    for (auto& r : from_relay) {
      if (!r->read_line(line, c.match_timeout_s) || line != "ready") return false;
    }
    return true;
  };
  std::vector<RunResult> stages(static_cast<std::size_t>(o.chain));
  RunResult& ring = stages.back();  // stage n-1's slot holds the whole ring, as received back here
  bool published = false;
  try {
    published =
        run_bare_ring_source(c, ring_topic(c, 0), ring_topic(c, o.chain - 1), recorder, relays_ready, readers_of(o, 0));
  } catch (const std::exception& e) {
    ring.error = e.what();
  }
  int status = 0;
  for (int i = 1; i < o.chain; ++i) {
    RunResult& r = stages[static_cast<std::size_t>(i - 1)];
    if (published) read_result(*from_relay[static_cast<std::size_t>(i - 1)], "relay " + std::to_string(i), r);
    if (reap(pids[static_cast<std::size_t>(i - 1)], r.ok ? kReportTimeoutS : 1.0) != 0) r.ok = false;
  }
  if (published) {
    parse_result(recorder.result_line(), "the ring", ring);
  } else if (ring.error.empty()) {
    ring.error = "the ring did not match within " + std::to_string(c.match_timeout_s) + " s";
  }
  std::cout << "| bare ring, from the source to | stage | received | lost % | p50 (us) | p90 (us) | p99 (us) | max (us) |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < o.chain; ++i) {
    const RunResult& r = stages[static_cast<std::size_t>(i)];
    const bool last = i == o.chain - 1;
    const std::string who = last ? "ring" : "relay";
    print_row(who, last ? "0 (back)" : std::to_string(i + 1), r.received, r.count == 0 ? o.count : r.count,
              summarize({&r}));
    if (!r.ok || 2 * r.received < static_cast<std::size_t>(o.count)) {
      std::cerr << "hop_latency_bench: " << who << " stage " << (last ? 0 : i + 1) << " received " << r.received
                << "/" << o.count << (r.error.empty() ? "" : " (" + r.error + ")") << "\n";
      status = 1;
    }
  }
  return status;
}
}  // namespace
}  // namespace mavstack::bench

int main(int argc, char** argv) {
  using namespace mavstack::bench;
  try {
    const Options o = parse(argc, argv);
    if (o.role == "relay") return relay_main(o);
    if (o.chain != 0) return chain_main(o);
    return o.role == "sub" ? subscriber_main(o) : parent_main(o);
  } catch (const std::exception& e) {
    std::cerr << "hop_latency_bench: " << e.what() << "\n";
    return 1;
  }
}
