#pragma once
// The particle fields of core/particle_fields.hpp on their way into an HDF5 file, shared by the
// checkpoints and the snapshots:
//  - rows: one per owned particle, its fields of one policy as bytes (ParticleStore::pack)
//    behind its id, the key by which order_by_key (io/snapshot_order.hpp) sorts them over the
//    ranks; once sorted, the rows unpack into a store again, field by field;
//  - columns: one field of plain values (ids, numbers, vectors) as a dataset of rows, of shape
//    (N) or (N, 3), named and with units as the registry declares it.
#include "core/particle_store.hpp"
#include "io/hdf5_common.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace wetdem::io {

/// The owned particles of `s` as rows: each its id and its fields of `Policy` as bytes. `Row` is
/// trivially copyable with members `std::uint64_t id` and `std::byte fields[bytes_per_particle(Policy)]`;
/// its other members are left zero for the caller.
template <std::uint32_t Policy, class Row>
std::vector<Row> packed_rows(const ParticleStore& s)
{
    static_assert(sizeof(Row::fields) == ParticleStore::bytes_per_particle(Policy), "Row::fields holds the fields of Policy");
    std::vector<Row> rows(s.num_owned());
    std::vector<std::byte> packed;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        packed.clear();
        s.pack(i, Policy, packed);
        rows[i].id = s.gid[i];
        std::memcpy(rows[i].fields, packed.data(), sizeof rows[i].fields);
    }
    return rows;
}

/// The fields of `Policy` of `rows` (made by packed_rows) as owned particles: slot k holds
/// rows[k]; the fields of other policies are zero.
template <std::uint32_t Policy, class Row>
ParticleStore unpacked_store(const std::vector<Row>& rows)
{
    ParticleStore s;
    s.resize_owned(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) s.unpack(k, Policy, rows[k].fields, 0);
    return s;
}

/// Whether a field's values are plain (one dataset of rows: ids, numbers, vectors), unlike the
/// wall histories, which checkpoints write as a group of datasets.
template <class T>
inline constexpr bool is_plain_field =
    std::is_same_v<T, GlobalId> || std::is_same_v<T, double> || std::is_same_v<T, Vec3> || std::is_same_v<T, std::uint8_t>;

/// Trailing dataset shape of one row of a plain field (after the particle index).
inline std::vector<hsize_t> row_shape(const std::vector<GlobalId>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<double>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<std::uint8_t>&) { return {}; }
inline std::vector<hsize_t> row_shape(const std::vector<Vec3>&) { return {3}; }

/// Vectors as the rows of an (N, 3) dataset.
inline std::vector<double> flat(const std::vector<Vec3>& column)
{
    std::vector<double> out(3 * column.size());
    for (std::size_t i = 0; i < column.size(); ++i)
        for (int c = 0; c < 3; ++c) out[3 * i + static_cast<std::size_t>(c)] = column[i][c];
    return out;
}

/// Writes this rank's rows (block `rows`) of a plain field as dataset f.name of group g, with
/// units f.unit (ids as they are held: uint64). Collective.
template <class T>
void write_plain_field(hid_t g, const FieldInfo& f, const std::vector<T>& column, const h5::RowBlock& rows, MPI_Comm comm,
                       h5::H5Status& status)
{
    static_assert(is_plain_field<T>, "write_plain_field writes ids, numbers and vectors");
    if constexpr (std::is_same_v<T, Vec3>)
        h5::write_rows(g, f.name, rows, row_shape(column), flat(column).data(), f.unit, comm, status);
    else
        h5::write_rows(g, f.name, rows, row_shape(column), column.data(), f.unit, comm, status);
}

}  // namespace wetdem::io
