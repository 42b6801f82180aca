#pragma once
// The cursor the fuzz targets read their bytes with: in order, zeros past the end.
#include <cstddef>
#include <cstdint>
#include <cstring>

struct ByteReader {
  ByteReader(const std::uint8_t* d, std::size_t n) : data(d), size(n) {}
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  bool more() const { return pos < size; }
  std::uint8_t byte() { return pos < size ? data[pos++] : 0; }
  /// The next 8 bytes as a double (any bit pattern), when 8 are left.
  bool raw_double(double* d) {
    if (size - pos < 8) return false;
    std::memcpy(d, data + pos, 8);
    pos += 8;
    return true;
  }
};
