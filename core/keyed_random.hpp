#pragma once
// Counter-based random numbers: a value is a pure function of (seed, particle id, stream), so
// particle insertion gives the same bits whatever rank or order creates a particle (issue #7).
#include "core/vec3.hpp"

#include <cstdint>

namespace wetdem {

/// splitmix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// Uniform in [-1, 1), keyed by (seed, id, stream).
inline double keyed_uniform(std::uint64_t seed, GlobalId id, std::uint64_t stream) noexcept
{
    const std::uint64_t bits = mix64(mix64(seed ^ mix64(id)) + stream);
    return static_cast<double>(bits >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // 53 random bits
}

/// Vector of three keyed uniforms in [-1, 1), streams 3k, 3k+1, 3k+2.
inline Vec3 keyed_uniform_vec(std::uint64_t seed, GlobalId id, std::uint64_t k) noexcept
{
    return {keyed_uniform(seed, id, 3 * k), keyed_uniform(seed, id, 3 * k + 1), keyed_uniform(seed, id, 3 * k + 2)};
}

}  // namespace wetdem
