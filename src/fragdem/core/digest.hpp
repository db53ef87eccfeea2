// A short content digest (64-bit FNV-1a, as 16 hex digits): tells two texts apart for
// bookkeeping (a sweep's scenario, a checkpoint's scenario text, a run's identity).  Not a
// cryptographic hash: it guards against mistakes, not against tampering.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace fragdem {

inline std::string digest_hex(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace fragdem
