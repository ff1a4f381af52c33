// libFuzzer harness: recordings. The bytes are an MCAP file (in memory: a memfd, never on disk) read by
// recorder::read_mcap, by report::load_recording, and analysed as `mav report` does (report::analyze). The
// documented rejection (std::runtime_error: not MCAP, unknown compression) is fine; anything else is a
// finding. Asserted: read_mcap hands over as many messages as it says, and the bytes it calls good lie in the
// file, all of it when nothing is damaged.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_input.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/recorder/mcap_reader.hpp"
#include "mavstack/report/flight_report.hpp"
#include "recording_loader.hpp"

namespace {
// An anonymous in-memory file holding the bytes, opened by path like a recording.
class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(memfd_create("fuzz_mcap", MFD_CLOEXEC)) {
    MAVSTACK_FUZZ_CHECK(fd_ >= 0, "memfd_create");
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = write(fd_, data + done, size - done);
      MAVSTACK_FUZZ_CHECK(n > 0, "write");
      done += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() { close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

const mavstack::report::NominalRates& nominal_rates() {
  static const mavstack::report::NominalRates rates = [] {
    mavstack::report::NominalRates r;
    for (const auto& t : mavstack::dds::TopicCatalog::builtin().topics()) r[t.dds_name] = t.rate_hz;
    return r;
  }();
  return rates;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const MemoryFile file(data, size);
  try {
    std::uint64_t delivered = 0;
    const mavstack::recorder::McapReadResult r =
        mavstack::recorder::read_mcap(file.path(), [&](const mavstack::recorder::McapMessage&) { ++delivered; });
    MAVSTACK_FUZZ_CHECK(r.messages == delivered, "says %llu messages, delivered %llu",
                        static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(delivered));
    MAVSTACK_FUZZ_CHECK(r.file_bytes == size && r.good_bytes <= r.file_bytes, "good %llu of %llu bytes (file %zu)",
                        static_cast<unsigned long long>(r.good_bytes), static_cast<unsigned long long>(r.file_bytes), size);
    MAVSTACK_FUZZ_CHECK(!r.damage.empty() || r.good_bytes == r.file_bytes, "no damage, yet only %llu of %llu bytes good",
                        static_cast<unsigned long long>(r.good_bytes), static_cast<unsigned long long>(r.file_bytes));
  } catch (const std::runtime_error&) {
    return 0;  // not MCAP: load_recording says the same
  }
  try {
    const mavstack::report::Recording recording = mavstack::report::load_recording(file.path());
    mavstack::report::analyze(recording, nominal_rates());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
