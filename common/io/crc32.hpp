#pragma once
// CRC-32 of IEEE 802.3 (reflected polynomial 0xEDB88320, initial value and final XOR 0xFFFFFFFF;
// the checksum of zlib, PNG and gzip). Check value: crc32("123456789") = 0xCBF43926.
#include <cstddef>
#include <cstdint>

namespace aero::io {

/// Continues a CRC: crc32(b, crc32(a)) is the CRC of a followed by b; start with crc = 0.
std::uint32_t crc32(const void* data, std::size_t bytes, std::uint32_t crc = 0);

}  // namespace aero::io
