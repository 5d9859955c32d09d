#pragma once
// 64-bit FNV-1a, fed little-endian so a hash does not depend on the machine: identifies a scene in
// checkpoints and results, and checks checkpoint integrity. Not cryptographic.
#include <cstdint>
#include <cstring>
#include <string_view>

namespace spudsim {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ p[i]) * 1099511628211ull;
  }
  void text(std::string_view s) {
    u64(s.size());  // length first, so ("ab", "c") and ("a", "bc") differ
    bytes(s.data(), s.size());
  }
  void u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ull;
};

}  // namespace spudsim
