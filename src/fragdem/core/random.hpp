// Reproducible random streams: every random choice derives from run.seed and a stream name,
// so adding a new random consumer never changes the numbers an existing one draws.
#pragma once
#include <cstdint>
#include <random>
#include <string_view>

namespace fragdem {

// SplitMix64 finaliser (Steele, Lea & Flood 2014): decorrelates nearby seeds.
constexpr std::uint64_t mix_seed(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t hash_name(std::string_view s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

inline std::mt19937_64 random_stream(std::uint64_t seed, std::string_view stream) {
  return std::mt19937_64(mix_seed(seed ^ hash_name(stream)));
}

// Uniform in [0, 1) from the top 53 bits of one engine output: the same numbers with every
// standard library (std::uniform_real_distribution's algorithm is implementation-defined).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace fragdem
