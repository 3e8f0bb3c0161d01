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

/// The stream of a bead's radius (core/radius_distribution.hpp). Streams 0-2 are the lattice
/// jitter (keyed_uniform_vec k = 0), 3-5 the initial velocity (k = 1).
inline constexpr std::uint64_t k_radius_stream = 6;

/// 53 random bits keyed by (seed, id, stream): an integer in [0, 2^53).
constexpr std::uint64_t keyed_bits53(std::uint64_t seed, GlobalId id, std::uint64_t stream) noexcept
{
    return mix64(mix64(seed ^ mix64(id)) + stream) >> 11;
}

/// Uniform in [-1, 1), keyed by (seed, id, stream).
inline double keyed_uniform(std::uint64_t seed, GlobalId id, std::uint64_t stream) noexcept
{
    return static_cast<double>(keyed_bits53(seed, id, stream)) * (2.0 / 9007199254740992.0) - 1.0;
}

/// Uniform in [0, 1), keyed by (seed, id, stream): the same 53 bits as keyed_uniform, scaled by 2^-53.
inline double keyed_unit_uniform(std::uint64_t seed, GlobalId id, std::uint64_t stream) noexcept
{
    return static_cast<double>(keyed_bits53(seed, id, stream)) * (1.0 / 9007199254740992.0);
}

/// Vector of three keyed uniforms in [-1, 1), streams 3k, 3k+1, 3k+2.
inline Vec3 keyed_uniform_vec(std::uint64_t seed, GlobalId id, std::uint64_t k) noexcept
{
    return {keyed_uniform(seed, id, 3 * k), keyed_uniform(seed, id, 3 * k + 1), keyed_uniform(seed, id, 3 * k + 2)};
}

}  // namespace wetdem
