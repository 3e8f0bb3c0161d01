#pragma once
// The particle fields of core/particle_fields.hpp on their way into an HDF5 file, shared by the
// checkpoints and the snapshots: one field of plain values (ids, numbers, vectors) as a dataset
// of rows, of shape (N) or (N, 3), named and with units as the registry declares it; written
// from a store's owned particles in the id order of a KeyOrder (io/snapshot_order.hpp), one
// field at a time.
#include "core/particle_store.hpp"
#include "io/hdf5_common.hpp"
#include "io/snapshot_order.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace wetdem::io {

/// Whether a field's values are plain (one dataset of rows: ids, numbers, vectors): the types
/// that ordered_values and the snapshots handle.
template <class T>
inline constexpr bool is_plain_field =
    std::is_same_v<T, GlobalId> || std::is_same_v<T, double> || std::is_same_v<T, Vec3> || std::is_same_v<T, std::uint8_t>;

/// Trailing dataset shape of one row of a plain field (after the particle index).
inline std::vector<hsize_t> row_shape(const std::vector<GlobalId>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<double>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<std::uint8_t>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<Vec3>&) { return {3}; }

/// The id order of the owned particles of `s` (key (gid, 0) each, in slot order). Collective.
[[nodiscard]] inline KeyOrder id_order(const ParticleStore& s, MPI_Comm comm)
{
    std::vector<OrderKey> keys(s.num_owned());
    for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = {s.gid[i], 0};
    return KeyOrder(keys, comm);
}

/// The first `owned` values of a plain column (a store field, ghosts after them) in the id order
/// of `order`, as a dataset holds them (a vector as 3 doubles). Collective.
template <class T>
auto ordered_values(const KeyOrder& order, const std::vector<T>& column, std::size_t owned)
{
    static_assert(is_plain_field<T>, "ordered_values orders ids, numbers and vectors");
    if constexpr (std::is_same_v<T, Vec3>) {
        std::vector<double> local(3 * owned);
        for (std::size_t i = 0; i < owned; ++i)
            for (int c = 0; c < 3; ++c) local[3 * i + static_cast<std::size_t>(c)] = column[i][c];
        return order.apply(local, 3);
    } else {
        return order.apply(column.data(), owned, 1);
    }
}

}  // namespace wetdem::io
