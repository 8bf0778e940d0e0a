// Rng: the project's own seeded random numbers, identical on every standard library.
//
// xoshiro256** (Blackman & Vigna, "Scrambled linear pseudorandom number generators", 2021),
// seeded through splitmix64. Each component draws from its own named stream
// (Rng(seed, "lidar")), so adding draws in one component never shifts another's numbers.
// Normal variates use Marsaglia's polar method written out here (it makes them in pairs and keeps
// the second for the next call), because std::normal_distribution differs between standard
// libraries.
#ifndef ODOLAB_SIM_RNG_H_
#define ODOLAB_SIM_RNG_H_

#include <array>
#include <cstdint>
#include <string_view>

namespace odolab::sim {

// Returns the splitmix64 finaliser of 'z' (Steele, Lea & Flood 2014): a bijective mix of all 64
// bits, the one mixer behind every seed odolab derives (streams, trials, lattices).
constexpr std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// splitmix64's increment, the golden ratio in 64 bits.
inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

class Rng {
 public:
  // A stream for the component 'stream_name' of the run seeded with 'seed'.
  Rng(std::uint64_t seed, std::string_view stream_name);

  // Returns 64 uniformly random bits. (Inline, with Uniform and Normal's spare: the LiDAR
  // draws one normal a beam, and the calls cost more than the arithmetic.)
  std::uint64_t NextU64() {
    const std::uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = RotateLeft(state_[3], 45);
    return result;
  }
  // Returns a uniform double in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  // Returns a uniform double in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Returns a standard normal variate (mean 0, standard deviation 1).
  double Normal() {
    if (has_spare_normal_) {
      has_spare_normal_ = false;
      return spare_normal_;
    }
    return NormalPair();
  }
  // Returns a normal variate with the given mean and standard deviation.
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

 private:
  static std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // Draws two normals, keeps the second as the spare and returns the first.
  double NormalPair();

  std::array<std::uint64_t, 4> state_{};
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_RNG_H_
