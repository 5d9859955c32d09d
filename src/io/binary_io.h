#pragma once
// Little-endian encoding of fixed-size values, independent of the host's byte order, for checkpoints.
// Doubles are stored as their IEEE-754 bit patterns, so a round trip is exact.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/math_types.h"

namespace spudsim {

class ByteWriter {
 public:
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v);
  void vec3(const Vec3& v) {
    f64(v.x());
    f64(v.y());
    f64(v.z());
  }
  void quat(const Quat& q) {
    f64(q.w());
    f64(q.x());
    f64(q.y());
    f64(q.z());
  }
  void raw(const std::string& bytes) { buffer_ += bytes; }
  void text(const std::string& s) {
    u64(s.size());
    raw(s);
  }
  const std::string& bytes() const { return buffer_; }

 private:
  std::string buffer_;
};

// Thrown for data that ends early or is malformed; the message names `source` (a file) and the offset.
class ByteReaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const std::string& data, std::size_t begin, std::size_t end, std::string source)
      : data_(data), pos_(begin), end_(end), source_(std::move(source)) {}
  // `what` names the field in the error message ("clump 3 position").
  std::uint32_t u32(const char* what);
  std::uint64_t u64(const char* what);
  std::int32_t i32(const char* what) { return static_cast<std::int32_t>(u32(what)); }
  double f64(const char* what);
  Vec3 vec3(const char* what);
  Quat quat(const char* what);
  std::string text(const char* what);
  // A record count, checked against the bytes left (each record is at least `record_bytes`), so a corrupt
  // count cannot make us allocate gigabytes.
  std::uint64_t count(const char* what, std::size_t record_bytes);
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return end_ - pos_; }

 private:
  void need(std::size_t n, const char* what) const;
  const std::string& data_;
  std::size_t pos_, end_;
  std::string source_;
};

}  // namespace spudsim
