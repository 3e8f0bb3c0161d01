#pragma once
// Shared machinery of wetdem's HDF5 files (snapshots, checkpoints, series.h5):
//  - RAII ownership of HDF5 identifiers (Handle) and silencing of HDF5's own error printing;
//  - H5Status: a collective sequence of HDF5 calls notes each rank's first failure and carries
//    on, so that every rank makes the same collective calls; agree() then stops every rank
//    together with one message (never a hang, never a message on one rank only);
//  - files opened for parallel access (MPI-IO driver) or by one process (default driver);
//  - attributes of a few scalar types and strings;
//  - row-block datasets: a dataset of shape (total, d1, d2, ...) of which each rank writes or
//    reads one contiguous block of rows [offset, offset + count) with one collective call,
//    together with an order-independent checksum of the contents (attribute "checksum").
#include "io/errors.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wetdem::io::h5 {

/// Turns off HDF5's automatic printing of its error stack (idempotent). Our own messages say
/// what failed; the stack would be printed by every rank.
void silence_errors();

/// Owns one HDF5 identifier and closes it with the matching H5?close function.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
    Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { close(); }

    [[nodiscard]] hid_t get() const noexcept { return id_; }
    [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }
    /// Closes now; returns the close function's result (0 when there was nothing to close).
    herr_t close() noexcept;

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

/// First failure of this rank in a sequence of HDF5 calls.
class H5Status {
public:
    /// Notes a failure when rc < 0; returns rc >= 0.
    bool check(herr_t rc, const std::string& what);
    /// Notes a failure when id < 0; returns the id either way.
    hid_t check_id(hid_t id, const std::string& what);
    /// Notes a failure described by `message` (not an HDF5 call).
    void fail(const std::string& message);
    [[nodiscard]] bool ok() const noexcept { return error_.empty(); }
    [[nodiscard]] const std::string& error() const noexcept { return error_; }

    /// Collective: when any rank has failed, throws OutputError on every rank with the message of
    /// the lowest failing rank, prefixed by `context` ("snapshot 'out/snapshot_000004.h5': ...").
    void agree(MPI_Comm comm, const std::string& context) const;
    /// As agree(), but throws CaseError (bad input rather than a failed output).
    void agree_input(MPI_Comm comm, const std::string& context) const;
    /// Collective: true on every rank when any rank failed; `message` gets the lowest failing rank's text.
    [[nodiscard]] bool any_failed(MPI_Comm comm, std::string& message) const;

private:
    std::string error_;
};

/// Creates (truncates) `path` for collective writing by every rank of comm (MPI-IO driver,
/// file format of HDF5 1.8 or later so that long attributes such as the case text fit).
/// `size_bound` is an upper bound of the file's size in bytes: when the disk or the file-size
/// limit has no room for it, nothing is created and the failure is noted (disk_room.hpp).
[[nodiscard]] Handle create_parallel_file(const std::string& path, std::uint64_t size_bound, MPI_Comm comm,
                                          H5Status& status);
/// Opens `path` read-only for collective reading by every rank of comm.
[[nodiscard]] Handle open_parallel_file(const std::string& path, MPI_Comm comm, H5Status& status);
/// Creates, opens read-write or opens read-only `path` in this process alone (default driver).
[[nodiscard]] Handle create_serial_file(const std::string& path, H5Status& status);
[[nodiscard]] Handle open_serial_file(const std::string& path, bool writable, H5Status& status);
/// Creates a group (collective on a parallel file).
[[nodiscard]] Handle create_group(hid_t loc, const std::string& name, H5Status& status);
[[nodiscard]] Handle open_group(hid_t loc, const std::string& name, H5Status& status);
/// True when loc has a link `name` (a dataset or a group).
[[nodiscard]] bool exists(hid_t loc, const std::string& name);

// ---- attributes (on a parallel file every rank must write the same value) ----
void write_attribute(hid_t obj, const std::string& name, double value, H5Status& status);
void write_attribute(hid_t obj, const std::string& name, std::int64_t value, H5Status& status);
void write_attribute(hid_t obj, const std::string& name, std::uint64_t value, H5Status& status);
void write_attribute(hid_t obj, const std::string& name, const std::string& value, H5Status& status);
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value, H5Status& status);
/// The provenance attributes of every file wetdem writes: `wetdem_version`, `git_commit` (the
/// hash the binary was built from, "+modified" appended for a modified tree; core/build_info.hpp).
void write_provenance_attributes(hid_t obj, H5Status& status);
/// Reads an attribute; nothing when it is missing or of another kind (no failure is noted).
[[nodiscard]] std::optional<double> read_double_attribute(hid_t obj, const std::string& name);
[[nodiscard]] std::optional<std::int64_t> read_int_attribute(hid_t obj, const std::string& name);
[[nodiscard]] std::optional<std::uint64_t> read_uint_attribute(hid_t obj, const std::string& name);
[[nodiscard]] std::optional<std::string> read_string_attribute(hid_t obj, const std::string& name);

/// Shape of a dataset (empty when it cannot be opened).
[[nodiscard]] std::vector<hsize_t> dataset_shape(hid_t loc, const std::string& name);

// ---- row blocks ----

/// This rank's rows [offset, offset + count) of a dataset of `total` rows.
struct RowBlock {
    std::uint64_t offset = 0;
    std::uint64_t count = 0;
    std::uint64_t total = 0;
};

/// Rows split evenly over the ranks of comm (rank r: [r N / P, (r + 1) N / P)).
[[nodiscard]] RowBlock even_rows(std::uint64_t total, MPI_Comm comm);

/// Element types of row datasets.
enum class Type { Float64, Int64, UInt64, Int32, UInt8 };
template <class T>
constexpr Type type_of();
template <> constexpr Type type_of<double>() { return Type::Float64; }
template <> constexpr Type type_of<std::int64_t>() { return Type::Int64; }
template <> constexpr Type type_of<std::uint64_t>() { return Type::UInt64; }
template <> constexpr Type type_of<std::int32_t>() { return Type::Int32; }
template <> constexpr Type type_of<std::uint8_t>() { return Type::UInt8; }

/// Collective over the ranks sharing the file `loc` belongs to (`comm`): creates dataset `name`
/// of shape (rows.total, row_shape...) and writes this rank's rows from `data` (count x
/// prod(row_shape) elements, row-major) in one collective call. Writes the attribute
/// "checksum" (see checksum_of) and, when `units` is not empty, "units".
/// With comm == MPI_COMM_NULL the file is serial and the write independent.
void write_rows(hid_t loc, const std::string& name, Type type, const RowBlock& rows, const std::vector<hsize_t>& row_shape,
                const void* data, const std::string& units, MPI_Comm comm, H5Status& status);

/// Collective: reads this rank's rows of dataset `name` into `data`, after checking that the
/// dataset has shape (rows.total, row_shape...) and element type `type`, and (when the dataset
/// has a "checksum" attribute) that the checksum of everything read by all ranks matches it.
/// A mismatch is noted in `status` (the same on every rank for the checksum).
void read_rows(hid_t loc, const std::string& name, Type type, const RowBlock& rows, const std::vector<hsize_t>& row_shape,
               void* data, MPI_Comm comm, H5Status& status);

template <class T>
void write_rows(hid_t loc, const std::string& name, const RowBlock& rows, const std::vector<hsize_t>& row_shape,
                const T* data, const std::string& units, MPI_Comm comm, H5Status& status)
{
    write_rows(loc, name, type_of<T>(), rows, row_shape, data, units, comm, status);
}
template <class T>
void read_rows(hid_t loc, const std::string& name, const RowBlock& rows, const std::vector<hsize_t>& row_shape, T* data,
               MPI_Comm comm, H5Status& status)
{
    read_rows(loc, name, type_of<T>(), rows, row_shape, data, comm, status);
}

/// True when the last write_rows() on a parallel file went through collective MPI-IO (as
/// H5Pget_mpio_actual_io_mode reports it), for tests.
[[nodiscard]] bool last_write_was_collective() noexcept;

/// Checksum of `elements` elements of `bytes_per_element` bytes, the first of which has global
/// element index `first_index`: the wrapping sum of mix(index, bits) over the elements. Sums of
/// parts add up to the checksum of the whole, so every rank checksums only its own rows.
[[nodiscard]] std::uint64_t checksum_of(const void* data, std::size_t elements, std::size_t bytes_per_element,
                                        std::uint64_t first_index);

}  // namespace wetdem::io::h5
