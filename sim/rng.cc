#include "sim/rng.h"

#include <cmath>

namespace odolab::sim {
namespace {

std::uint64_t SplitMix64(std::uint64_t& state) { return Mix64(state += kGoldenGamma); }

// 64-bit FNV-1a of the stream name, so that each name selects its own stream.
std::uint64_t HashName(std::string_view name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

Rng::Rng(std::uint64_t seed, std::string_view stream_name) {
  std::uint64_t mix = seed;
  const std::uint64_t name_hash = HashName(stream_name);
  mix ^= SplitMix64(mix) ^ name_hash;
  for (std::uint64_t& word : state_) word = SplitMix64(mix);
}

// Marsaglia & Bray, "A convenient method for generating normal variables", SIAM Review 6(3),
// 1964: a point uniform in the unit disc (by rejection, 21 % of draws) gives two independent
// normals with one logarithm and one square root and no trigonometry.
double Rng::NormalPair() {
  double u, v, s;
  do {
    u = 2.0 * Uniform() - 1.0;
    v = 2.0 * Uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * scale;
  has_spare_normal_ = true;
  return u * scale;
}

}  // namespace odolab::sim
