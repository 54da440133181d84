#pragma once
// How a fuzz input becomes checkpoint bytes, shared by fuzz_checkpoint.cpp and the regression
// test of its findings (tests/test_fuzz_regressions.cpp). The first byte chooses: odd, the rest is
// a checkpoint whose header length and trailing FNV-1a checksum are set to match it (so that the
// fuzzer reaches the sections behind the checksum, as a damaged file whose damage the checksum
// missed, or a file written by a faulty program, would); even, the rest is taken as it is.
#include <cstdint>
#include <cstring>
#include <string>

#include "src/drum/checkpoint.hpp"

namespace drumdem::fuzz {

inline std::string checkpoint_bytes(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  constexpr std::size_t length_at = 11 + 4 + 4, header = length_at + 8, checksum = 8;  // docs/checkpoint.md "Format"
  if ((data[0] & 1) == 0 || bytes.size() < header + checksum) return bytes;
  const std::uint64_t total = bytes.size();
  std::memcpy(bytes.data() + length_at, &total, sizeof total);
  const std::uint64_t sum = drum::fnv1a64(bytes.data(), bytes.size() - checksum);
  std::memcpy(bytes.data() + bytes.size() - checksum, &sum, sizeof sum);
  return bytes;
}

}  // namespace drumdem::fuzz
