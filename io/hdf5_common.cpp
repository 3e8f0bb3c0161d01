// HDF5 helpers shared by snapshots, checkpoints and series.h5: handles, collective error
// agreement, files, attributes and row-block datasets written and read with one collective call
// per dataset (see hdf5_common.hpp).
#include "io/hdf5_common.hpp"

#include "io/disk_room.hpp"
#include "io/root_status.hpp"
#include "core/build_info.hpp"

#include "core/keyed_random.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace wetdem::io::h5 {

namespace {

hid_t memory_type(Type t)
{
    switch (t) {
    case Type::Float64: return H5T_NATIVE_DOUBLE;
    case Type::Int64: return H5T_NATIVE_INT64;
    case Type::UInt64: return H5T_NATIVE_UINT64;
    case Type::Int32: return H5T_NATIVE_INT32;
    case Type::UInt8: return H5T_NATIVE_UINT8;
    }
    return H5T_NATIVE_DOUBLE;
}

/// The type stored in the file: little-endian standard types, whatever the machine.
hid_t file_type(Type t)
{
    switch (t) {
    case Type::Float64: return H5T_IEEE_F64LE;
    case Type::Int64: return H5T_STD_I64LE;
    case Type::UInt64: return H5T_STD_U64LE;
    case Type::Int32: return H5T_STD_I32LE;
    case Type::UInt8: return H5T_STD_U8LE;
    }
    return H5T_IEEE_F64LE;
}

std::size_t type_size(Type t)
{
    switch (t) {
    case Type::Float64:
    case Type::Int64:
    case Type::UInt64: return 8;
    case Type::Int32: return 4;
    case Type::UInt8: return 1;
    }
    return 8;
}

const char* type_name(Type t)
{
    switch (t) {
    case Type::Float64: return "64-bit float";
    case Type::Int64: return "64-bit integer";
    case Type::UInt64: return "64-bit unsigned integer";
    case Type::Int32: return "32-bit integer";
    case Type::UInt8: return "8-bit unsigned integer";
    }
    return "?";
}

std::string shape_text(const std::vector<hsize_t>& shape)
{
    std::string s = "(";
    for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
    return s + ")";
}

std::uint64_t sum_over_ranks(std::uint64_t value, MPI_Comm comm)
{
    if (comm == MPI_COMM_NULL) return value;
    return parallel::allreduce(static_cast<unsigned long long>(value), parallel::Op::Sum, comm);
}

/// Collective AND of a flag (local when comm is null).
bool all_ranks(bool flag, MPI_Comm comm)
{
    if (comm == MPI_COMM_NULL) return flag;
    return parallel::allreduce(flag ? 1 : 0, parallel::Op::Min, comm) == 1;
}

Handle make_dxpl(MPI_Comm comm, H5Status& status)
{
    Handle dxpl(status.check_id(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate(dataset transfer)"), H5Pclose);
    if (comm != MPI_COMM_NULL && dxpl.valid()) status.check(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
    return dxpl;
}

/// File and memory selections of this rank's rows; memory is a flat array of count x width.
struct Selection {
    Handle file, memory;
};

Selection select_rows(hid_t dataset, const RowBlock& rows, const std::vector<hsize_t>& row_shape, H5Status& status)
{
    Selection s;
    s.file = Handle(status.check_id(H5Dget_space(dataset), "H5Dget_space"), H5Sclose);
    const hsize_t width = std::accumulate(row_shape.begin(), row_shape.end(), hsize_t{1}, std::multiplies<>());
    const hsize_t flat[1] = {std::max<hsize_t>(rows.count * width, 1)};
    s.memory = Handle(status.check_id(H5Screate_simple(1, flat, nullptr), "H5Screate_simple"), H5Sclose);
    if (!s.file.valid() || !s.memory.valid()) return s;
    if (rows.count == 0) {
        status.check(H5Sselect_none(s.file.get()), "H5Sselect_none");
        status.check(H5Sselect_none(s.memory.get()), "H5Sselect_none");
        return s;
    }
    std::vector<hsize_t> start(row_shape.size() + 1, 0), count(row_shape.size() + 1);
    start[0] = rows.offset;
    count[0] = rows.count;
    std::copy(row_shape.begin(), row_shape.end(), count.begin() + 1);
    status.check(H5Sselect_hyperslab(s.file.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
                 "H5Sselect_hyperslab");
    return s;
}

}  // namespace

namespace {
bool g_last_write_collective = false;
}

bool last_write_was_collective() noexcept { return g_last_write_collective; }

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle& Handle::operator=(Handle&& o) noexcept
{
    if (this != &o) {
        close();
        id_ = o.id_;
        closer_ = o.closer_;
        o.id_ = H5I_INVALID_HID;
    }
    return *this;
}

herr_t Handle::close() noexcept
{
    herr_t rc = 0;
    if (id_ >= 0 && closer_ != nullptr) rc = closer_(id_);
    id_ = H5I_INVALID_HID;
    return rc;
}

bool H5Status::check(herr_t rc, const std::string& what)
{
    if (rc < 0) fail(what + " failed");
    return rc >= 0;
}

hid_t H5Status::check_id(hid_t id, const std::string& what)
{
    if (id < 0) fail(what + " failed");
    return id;
}

void H5Status::fail(const std::string& message)
{
    if (error_.empty()) error_ = message;
}

bool H5Status::any_failed(MPI_Comm comm, std::string& message) const
{
    if (comm == MPI_COMM_NULL) {
        message = error_;
        return !ok();
    }
    message = lowest_rank_error(comm, error_);
    return !message.empty();
}

void H5Status::agree(MPI_Comm comm, const std::string& context) const
{
    std::string message;
    if (any_failed(comm, message)) throw OutputError(context + ": " + message);
}

void H5Status::agree_input(MPI_Comm comm, const std::string& context) const
{
    std::string message;
    if (any_failed(comm, message)) throw CaseError(context + ": " + message);
}

Handle create_parallel_file(const std::string& path, std::uint64_t size_bound, MPI_Comm comm, H5Status& status)
{
    silence_errors();
    // a parallel file that fills the disk half way hangs HDF5's collective close: refuse first
    const std::string no_room = why_no_room_for(path, size_bound);
    if (!no_room.empty()) {
        status.fail(no_room);
        return {};
    }
    Handle fapl(status.check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate(file access)"), H5Pclose);
    if (!fapl.valid()) return {};
    status.check(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
    // the 1.8 format: readable by HDF5 >= 1.8, and attributes longer than 64 KiB are allowed
    status.check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "H5Pset_libver_bounds");
    // every rank makes the same metadata changes: let them be written collectively
    status.check(H5Pset_coll_metadata_write(fapl.get(), true), "H5Pset_coll_metadata_write");
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
    if (f < 0) status.fail("cannot create the file (is the directory writable?)");
    return Handle(f, H5Fclose);
}

Handle open_parallel_file(const std::string& path, MPI_Comm comm, H5Status& status)
{
    silence_errors();
    Handle fapl(status.check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate(file access)"), H5Pclose);
    if (!fapl.valid()) return {};
    status.check(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (f < 0) status.fail("cannot open the file for reading");
    return Handle(f, H5Fclose);
}

Handle create_serial_file(const std::string& path, H5Status& status)
{
    silence_errors();
    Handle fapl(status.check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate(file access)"), H5Pclose);
    if (!fapl.valid()) return {};
    status.check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "H5Pset_libver_bounds");
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
    if (f < 0) status.fail("cannot create the file (is the directory writable?)");
    return Handle(f, H5Fclose);
}

Handle open_serial_file(const std::string& path, bool writable, H5Status& status)
{
    silence_errors();
    const hid_t f = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) status.fail("cannot open the file");
    return Handle(f, H5Fclose);
}

Handle create_group(hid_t loc, const std::string& name, H5Status& status)
{
    return Handle(status.check_id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                  "H5Gcreate2(" + name + ")"),
                  H5Gclose);
}

Handle open_group(hid_t loc, const std::string& name, H5Status& status)
{
    if (!exists(loc, name)) {
        status.fail("no group '" + name + "'");
        return {};
    }
    return Handle(status.check_id(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), "H5Gopen2(" + name + ")"), H5Gclose);
}

bool exists(hid_t loc, const std::string& name)
{
    if (loc < 0) return false;
    // H5Lexists needs every group on a path to exist: test each prefix in turn
    std::size_t from = 0;
    while (true) {
        const std::size_t slash = name.find('/', from);
        const std::string prefix = name.substr(0, slash);
        if (!prefix.empty() && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
        if (slash == std::string::npos) return true;
        from = slash + 1;
    }
}

// ---------------------------------------------------------------------------------------------
// attributes
// ---------------------------------------------------------------------------------------------

namespace {

void write_scalar_attribute(hid_t obj, const std::string& name, hid_t file_t, hid_t mem_t, const void* value,
                            const std::vector<hsize_t>& dims, H5Status& status)
{
    if (obj < 0) return;
    if (H5Aexists(obj, name.c_str()) > 0) status.check(H5Adelete(obj, name.c_str()), "H5Adelete(" + name + ")");
    Handle space(status.check_id(dims.empty() ? H5Screate(H5S_SCALAR)
                                              : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                                 "H5Screate"),
                 H5Sclose);
    if (!space.valid()) return;
    Handle attr(status.check_id(H5Acreate2(obj, name.c_str(), file_t, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                "H5Acreate2(" + name + ")"),
                H5Aclose);
    if (attr.valid()) status.check(H5Awrite(attr.get(), mem_t, value), "H5Awrite(" + name + ")");
}

/// The attribute if it exists and its type is of class `cls`.
Handle open_attribute(hid_t obj, const std::string& name, H5T_class_t cls)
{
    if (obj < 0 || H5Aexists(obj, name.c_str()) <= 0) return {};
    Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) return {};
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != cls) return {};
    Handle space(H5Aget_space(attr.get()), H5Sclose);
    if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) return {};
    return attr;
}

}  // namespace

void write_attribute(hid_t obj, const std::string& name, double value, H5Status& status)
{
    write_scalar_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, {}, status);
}

void write_attribute(hid_t obj, const std::string& name, std::int64_t value, H5Status& status)
{
    write_scalar_attribute(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, {}, status);
}

void write_attribute(hid_t obj, const std::string& name, std::uint64_t value, H5Status& status)
{
    write_scalar_attribute(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, {}, status);
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value, H5Status& status)
{
    if (value.empty()) return;
    write_scalar_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value.data(), {value.size()}, status);
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value, H5Status& status)
{
    Handle type(status.check_id(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
    if (!type.valid()) return;
    status.check(H5Tset_size(type.get(), value.size() + 1), "H5Tset_size");
    status.check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "H5Tset_strpad");
    status.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset");
    write_scalar_attribute(obj, name, type.get(), type.get(), value.c_str(), {}, status);
}

void write_provenance_attributes(hid_t obj, H5Status& status)
{
    write_attribute(obj, "wetdem_version", std::string(build_info().version), status);
    write_attribute(obj, "git_commit", build_commit_label(), status);
}

std::optional<double> read_double_attribute(hid_t obj, const std::string& name)
{
    Handle attr = open_attribute(obj, name, H5T_FLOAT);
    if (!attr.valid()) attr = open_attribute(obj, name, H5T_INTEGER);
    double value = 0.0;
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
    return value;
}

std::optional<std::int64_t> read_int_attribute(hid_t obj, const std::string& name)
{
    Handle attr = open_attribute(obj, name, H5T_INTEGER);
    std::int64_t value = 0;
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0) return std::nullopt;
    return value;
}

std::optional<std::uint64_t> read_uint_attribute(hid_t obj, const std::string& name)
{
    Handle attr = open_attribute(obj, name, H5T_INTEGER);
    std::uint64_t value = 0;
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_UINT64, &value) < 0) return std::nullopt;
    return value;
}

std::optional<std::string> read_string_attribute(hid_t obj, const std::string& name)
{
    Handle attr = open_attribute(obj, name, H5T_STRING);
    if (!attr.valid()) return std::nullopt;
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (!type.valid() || H5Tis_variable_str(type.get()) != 0) return std::nullopt;
    const std::size_t size = H5Tget_size(type.get());
    std::vector<char> buf(size + 1, '\0');
    if (size == 0 || H5Aread(attr.get(), type.get(), buf.data()) < 0) return std::nullopt;
    return std::string(buf.data(), std::strlen(buf.data()));
}

std::vector<hsize_t> dataset_shape(hid_t loc, const std::string& name)
{
    if (!exists(loc, name)) return {};
    Handle dset(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dset.valid()) return {};
    Handle space(H5Dget_space(dset.get()), H5Sclose);
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (rank <= 0) return {};
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}

// ---------------------------------------------------------------------------------------------
// row blocks
// ---------------------------------------------------------------------------------------------

RowBlock even_rows(std::uint64_t total, MPI_Comm comm)
{
    const auto me = static_cast<std::uint64_t>(parallel::rank(comm));
    const auto n = static_cast<std::uint64_t>(parallel::size(comm));
    const std::uint64_t base = total / n, extra = total % n;
    RowBlock rows;
    rows.total = total;
    rows.offset = me * base + std::min(me, extra);
    rows.count = base + (me < extra ? 1 : 0);
    return rows;
}

std::uint64_t checksum_of(const void* data, std::size_t elements, std::size_t bytes_per_element, std::uint64_t first_index)
{
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::uint64_t sum = 0;
    for (std::size_t k = 0; k < elements; ++k) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, bytes + k * bytes_per_element, std::min<std::size_t>(bytes_per_element, 8));
        sum += mix64(bits ^ mix64(first_index + k));
    }
    return sum;
}

void write_rows(hid_t loc, const std::string& name, Type type, const RowBlock& rows, const std::vector<hsize_t>& row_shape,
                const void* data, const std::string& units, MPI_Comm comm, H5Status& status)
{
    if (loc < 0) return;
    std::vector<hsize_t> dims{rows.total};
    dims.insert(dims.end(), row_shape.begin(), row_shape.end());
    Handle space(status.check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "H5Screate_simple"),
                 H5Sclose);
    Handle dcpl(status.check_id(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate(dataset create)"), H5Pclose);
    if (dcpl.valid()) status.check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "H5Pset_fill_time");  // no zeros first
    Handle dset(status.check_id(H5Dcreate2(loc, name.c_str(), file_type(type), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                "H5Dcreate2(" + name + ")"),
                H5Dclose);
    const hsize_t width = std::accumulate(row_shape.begin(), row_shape.end(), hsize_t{1}, std::multiplies<>());
    if (rows.total > 0 && width > 0) {
        Selection sel = select_rows(dset.get(), rows, row_shape, status);
        Handle dxpl = make_dxpl(comm, status);
        const unsigned char dummy[8] = {};
        status.check(H5Dwrite(dset.get(), memory_type(type), sel.memory.get(), sel.file.get(), dxpl.get(),
                              rows.count > 0 && data != nullptr ? data : dummy),
                     "H5Dwrite(" + name + ")");
        H5D_mpio_actual_io_mode_t mode = H5D_MPIO_NO_COLLECTIVE;
        g_last_write_collective = comm != MPI_COMM_NULL && H5Pget_mpio_actual_io_mode(dxpl.get(), &mode) >= 0 &&
                                  mode != H5D_MPIO_NO_COLLECTIVE;
    }
    const std::uint64_t local =
        rows.count > 0 && data != nullptr ? checksum_of(data, rows.count * width, type_size(type), rows.offset * width) : 0;
    write_attribute(dset.get(), "checksum", sum_over_ranks(local, comm), status);
    if (!units.empty()) write_attribute(dset.get(), "units", units, status);
}

namespace {
/// "group/name" of the link `name` of `loc` (without the leading "/").
std::string path_in_file(hid_t loc, const std::string& name)
{
    char group[256] = {};
    const ssize_t n = H5Iget_name(loc, group, sizeof group);
    std::string path = n > 0 ? std::string(group, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof group - 1)) : "";
    if (!path.empty() && path.back() != '/') path += '/';
    path += name;
    return path.size() > 1 && path.front() == '/' ? path.substr(1) : path;
}
}  // namespace

void read_rows(hid_t loc, const std::string& name, Type type, const RowBlock& rows, const std::vector<hsize_t>& row_shape,
               void* data, MPI_Comm comm, H5Status& status)
{
    const std::string where = path_in_file(loc, name);  // e.g. contacts/flags, not just flags
    std::vector<hsize_t> want{rows.total};
    want.insert(want.end(), row_shape.begin(), row_shape.end());
    // 1. shape and type, the same verdict on every rank (they all read the same file)
    std::string problem;
    Handle dset;
    if (!exists(loc, name)) {
        problem = "no dataset '" + where + "'";
    } else {
        dset = Handle(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
        const std::vector<hsize_t> shape = dataset_shape(loc, name);
        Handle dtype(dset.valid() ? H5Dget_type(dset.get()) : H5I_INVALID_HID, H5Tclose);
        if (!dset.valid()) problem = "cannot open dataset '" + where + "'";
        else if (shape != want)
            problem = "dataset '" + where + "' has shape " + shape_text(shape) + ", expected " + shape_text(want);
        else if (!dtype.valid() || H5Tequal(dtype.get(), file_type(type)) <= 0)
            problem = "dataset '" + where + "' is not of " + type_name(type) + "s";
    }
    if (!problem.empty()) status.fail(problem);
    if (!all_ranks(problem.empty(), comm)) {
        if (problem.empty()) status.fail("dataset '" + where + "' is damaged");
        return;
    }
    // 2. this rank's rows
    const hsize_t width = std::accumulate(row_shape.begin(), row_shape.end(), hsize_t{1}, std::multiplies<>());
    bool read_ok = true;
    if (rows.total > 0 && width > 0) {
        Selection sel = select_rows(dset.get(), rows, row_shape, status);
        Handle dxpl = make_dxpl(comm, status);
        unsigned char dummy[8] = {};
        read_ok = status.check(H5Dread(dset.get(), memory_type(type), sel.memory.get(), sel.file.get(), dxpl.get(),
                                       rows.count > 0 && data != nullptr ? data : dummy),
                               "reading dataset '" + where + "'");
    }
    // 3. the checksum of what all ranks read against the one written
    const std::uint64_t local =
        read_ok && rows.count > 0 && data != nullptr ? checksum_of(data, rows.count * width, type_size(type), rows.offset * width) : 0;
    const std::uint64_t sum = sum_over_ranks(local, comm);
    const std::optional<std::uint64_t> expected = read_uint_attribute(dset.get(), "checksum");
    if (all_ranks(read_ok, comm) && expected && *expected != sum)
        status.fail("dataset '" + where + "' does not match its checksum (the file is damaged)");
}

}  // namespace wetdem::io::h5
