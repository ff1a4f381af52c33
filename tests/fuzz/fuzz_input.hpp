#pragma once
// Structured input of the numeric harnesses (fuzz_trajectory, fuzz_allocator) and its encoder for seeds.
// A number is a tag byte and 1, 2, 4 or 8 bytes: small decimals (int8 / 10, int16 / 1000) are what real
// requests hold, float32 and double reach extremes, NaN and infinity. The reader never fails: past the end
// every byte is 0, so each input decodes to exactly one request.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace mavstack::fuzz {
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  bool at_end() const { return pos_ >= size_; }

  double number() {
    switch (byte() % 4) {
      case 0:
        return static_cast<std::int8_t>(byte()) / 10.0;
      case 1: {
        std::int16_t v;
        fill(&v, sizeof v);
        return v / 1000.0;
      }
      case 2: {
        float v;
        fill(&v, sizeof v);
        return v;
      }
      default: {
        double v;
        fill(&v, sizeof v);
        return v;
      }
    }
  }

 private:
  void fill(void* out, std::size_t n) {
    auto* p = static_cast<std::uint8_t*>(out);
    for (std::size_t i = 0; i < n; ++i) p[i] = byte();
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_{0};
};

/// The inverse of Input, for seeds: numbers as int8 / 10 where that is exact, else as doubles.
class Output {
 public:
  void byte(std::uint8_t b) { bytes_.push_back(static_cast<char>(b)); }
  void number(double v) {
    const double tenths = v * 10.0;
    if (tenths >= -128.0 && tenths <= 127.0 && static_cast<double>(static_cast<int>(tenths)) == tenths &&
        static_cast<std::int8_t>(tenths) / 10.0 == v) {
      byte(0);
      byte(static_cast<std::uint8_t>(static_cast<std::int8_t>(tenths)));
      return;
    }
    byte(3);
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    bytes_.append(b, sizeof v);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};
}  // namespace mavstack::fuzz

#include <cstdio>
#include <cstdlib>

/// A property the harness asserts: a failure prints it and aborts, which libFuzzer reports as a crash.
#define MAVSTACK_FUZZ_CHECK(condition, ...)                                             \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      std::fprintf(stderr, "%s:%d: property failed: %s: ", __FILE__, __LINE__, #condition); \
      std::fprintf(stderr, __VA_ARGS__);                                                \
      std::fprintf(stderr, "\n");                                                       \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)
