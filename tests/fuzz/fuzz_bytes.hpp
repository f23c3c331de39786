// Reading a fuzzer's input as a stream of bytes: past the end every byte is 0, so a short input is a
// valid (if dull) program. Each fuzzer maps the bytes to values its own way on top of this.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace robossis::fuzz {

struct ByteReader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  [[nodiscard]] bool done() const { return at >= size; }
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  /// The next 8 bytes as the bits of a double (any NaN, denormal or infinity included).
  double raw() {
    double d = 0.0;
    std::uint8_t b[sizeof d] = {};
    for (auto& x : b) x = byte();
    std::memcpy(&d, b, sizeof d);
    return d;
  }
};

}  // namespace robossis::fuzz
