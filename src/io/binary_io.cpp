#include "io/binary_io.h"

#include <cstring>

namespace spudsim {

void ByteWriter::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) buffer_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) buffer_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::f64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  u64(bits);
}

void ByteReader::need(std::size_t n, const char* what) const {
  if (end_ - pos_ < n)
    throw ByteReaderError(source_ + ": truncated or corrupt: " + what + " at byte " + std::to_string(pos_) + " needs " +
                          std::to_string(n) + " bytes, " + std::to_string(end_ - pos_) + " left");
}

std::uint32_t ByteReader::u32(const char* what) {
  need(4, what);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
  pos_ += 4;
  return v;
}

std::uint64_t ByteReader::u64(const char* what) {
  need(8, what);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
  pos_ += 8;
  return v;
}

double ByteReader::f64(const char* what) {
  const std::uint64_t bits = u64(what);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

Vec3 ByteReader::vec3(const char* what) {
  const double x = f64(what), y = f64(what), z = f64(what);
  return Vec3(x, y, z);
}

Quat ByteReader::quat(const char* what) {
  const double w = f64(what), x = f64(what), y = f64(what), z = f64(what);
  return Quat(w, x, y, z);
}

std::string ByteReader::text(const char* what) {
  const std::uint64_t n = count(what, 1);
  std::string s = data_.substr(pos_, std::size_t(n));
  pos_ += std::size_t(n);
  return s;
}

std::uint64_t ByteReader::count(const char* what, std::size_t record_bytes) {
  const std::uint64_t n = u64(what);
  if (record_bytes > 0 && n > remaining() / record_bytes)
    throw ByteReaderError(source_ + ": corrupt: " + what + " says " + std::to_string(n) + " records of " +
                          std::to_string(record_bytes) + " bytes, but only " + std::to_string(remaining()) +
                          " bytes follow");
  return n;
}

}  // namespace spudsim
