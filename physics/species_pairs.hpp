#pragma once
// Values per pair of particle species, looked up in the pair loops by the two particles' species
// indices (core/particle_fields.hpp `species`): an n x n table, row-major and symmetric, built
// once at set-up (drivers/species_model.hpp), so that no mixing rule runs per pair and step.
// A case without [[species]] tables has n = 1: every particle is species 0 and the loops take
// their one-parameter path (the same code, and bits, as before species existed).
#include "core/particle_fields.hpp"  // k_max_species

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::physics {

/// Index of a species pair's row in a SpeciesPairTable of n species (n^2 <= k_max_species^2 fit).
using PairRow = std::uint16_t;
static_assert(k_max_species * k_max_species <= 65536, "pair rows must fit a PairRow");

template <class P>
struct SpeciesPairTable {
    std::size_t n = 1;     ///< species
    std::vector<P> values; ///< n x n: entry (a, b) at a n + b, (a, b) and (b, a) equal

    [[nodiscard]] bool single() const noexcept { return n == 1; }
    [[nodiscard]] PairRow row(std::uint8_t a, std::uint8_t b) const noexcept
    {
        return static_cast<PairRow>(static_cast<std::size_t>(a) * n + b);
    }
    [[nodiscard]] const P& of(std::uint8_t a, std::uint8_t b) const noexcept { return values[row(a, b)]; }
    [[nodiscard]] const P& first() const noexcept { return values.front(); }
};

/// A table of one species holding p.
template <class P>
[[nodiscard]] SpeciesPairTable<P> single_species(const P& p)
{
    return {1, {p}};
}

/// The parameters of the items of a staged batch (physics/contact_batch.hpp): the same for all
/// (one species), or item k's entry of a species-pair table through rows[k].
template <class P>
struct SameParams {
    const P& p;
    [[nodiscard]] const P& operator()(std::size_t) const noexcept { return p; }
    [[nodiscard]] const P& any() const noexcept { return p; }
};

template <class P>
struct TabledParams {
    const P* table;
    const PairRow* rows;
    [[nodiscard]] const P& operator()(std::size_t k) const noexcept { return table[rows[k]]; }
    [[nodiscard]] const P& any() const noexcept { return table[0]; }
};

/// Calls f once with the parameters of a block's items: SameParams of the one entry when `values`
/// holds one (one species: no lookup per item), else TabledParams of values through rows (item
/// k's entry values[rows[k]]). `values`: a SpeciesPairTable's n x n entries (rows from row()), or
/// one entry per species (rows: the species indices). The pair loops and the wall loop all
/// dispatch through here.
template <class P, class F>
void with_block_params(const std::vector<P>& values, const PairRow* rows, F&& f)
{
    if (values.size() == 1)
        f(SameParams<P>{values.front()});
    else
        f(TabledParams<P>{values.data(), rows});
}

}  // namespace wetdem::physics
