// Growing per-column datasets of a time series in series.h5, written by rank 0 (see hdf5_series.hpp).
#include "io/hdf5_series.hpp"

#include "io/hdf5_common.hpp"
#include "io/root_status.hpp"
#include "parallel/comm.hpp"

#include <filesystem>
#include <stdexcept>

namespace wetdem::io {

namespace {

constexpr hsize_t k_chunk_rows = 256;

std::string joined(const std::vector<std::string>& columns)
{
    std::string s;
    for (const std::string& c : columns) s += (s.empty() ? "" : ",") + c;
    return s;
}

/// Number of rows of the table's datasets (the time column), 0 when unreadable.
hsize_t table_rows(hid_t group, const std::string& time_column)
{
    const std::vector<hsize_t> shape = h5::dataset_shape(group, time_column);
    return shape.size() == 1 ? shape[0] : 0;
}

void create_columns(hid_t file, const std::string& group, const std::vector<std::string>& columns, h5::H5Status& status)
{
    h5::Handle g = h5::create_group(file, group, status);
    h5::write_attribute(g.get(), "columns", joined(columns), status);
    const hsize_t zero[1] = {0}, unlimited[1] = {H5S_UNLIMITED}, chunk[1] = {k_chunk_rows};
    for (const std::string& c : columns) {
        h5::Handle space(status.check_id(H5Screate_simple(1, zero, unlimited), "H5Screate_simple"), H5Sclose);
        h5::Handle dcpl(status.check_id(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
        if (dcpl.valid()) status.check(H5Pset_chunk(dcpl.get(), 1, chunk), "H5Pset_chunk");
        h5::Handle d(status.check_id(H5Dcreate2(g.get(), c.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                     "H5Dcreate2(" + c + ")"),
                     H5Dclose);
    }
}

}  // namespace

Hdf5Table::Hdf5Table(MPI_Comm comm, std::string path, std::string group, std::vector<std::string> columns, Mode mode,
                     double resume_time)
    : comm_(comm), path_(std::move(path)), group_(std::move(group)), columns_(std::move(columns))
{
    if (columns_.empty()) throw std::invalid_argument("Hdf5Table: no columns for '" + path_ + "'");
    std::string error;
    if (parallel::rank(comm_) == 0) {
        h5::H5Status status;
        std::error_code ec;
        const bool exists = std::filesystem::exists(path_, ec);
        h5::Handle file = mode == Mode::NewFile || !exists ? h5::create_serial_file(path_, status)
                                                           : h5::open_serial_file(path_, true, status);
        if (file.valid()) {
            const hid_t f = file.get();
            bool keep = false;
            if (mode == Mode::Resume && h5::exists(f, group_)) {
                h5::Handle g = h5::open_group(f, group_, status);
                keep = h5::read_string_attribute(g.get(), "columns").value_or("") == joined(columns_);
                if (keep) {
                    // rows up to the resume time stay; the time column is ascending
                    const hsize_t n = table_rows(g.get(), columns_[0]);
                    std::vector<double> time(n);
                    h5::Handle d(H5Dopen2(g.get(), columns_[0].c_str(), H5P_DEFAULT), H5Dclose);
                    if (n > 0) status.check(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, time.data()), "H5Dread");
                    hsize_t kept = 0;
                    while (kept < n && time[kept] <= resume_time) ++kept;
                    for (const std::string& c : columns_) {
                        h5::Handle dc(status.check_id(H5Dopen2(g.get(), c.c_str(), H5P_DEFAULT), "H5Dopen2(" + c + ")"), H5Dclose);
                        if (dc.valid()) status.check(H5Dset_extent(dc.get(), &kept), "H5Dset_extent");
                    }
                    rows_ = kept;
                }
            }
            if (!keep) {
                if (h5::exists(f, group_)) status.check(H5Ldelete(f, group_.c_str(), H5P_DEFAULT), "H5Ldelete(" + group_ + ")");
                create_columns(f, group_, columns_, status);
            }
            status.check(file.close(), "closing the file");
        }
        if (!status.ok()) error = "'" + path_ + "': " + status.error();
    }
    broadcast_root_error(comm_, error);
}

void Hdf5Table::write_row(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
        throw std::invalid_argument("Hdf5Table: row of " + std::to_string(values.size()) + " values for " +
                                    std::to_string(columns_.size()) + " columns in '" + path_ + "'");
    std::string error;
    if (parallel::rank(comm_) == 0) {
        h5::H5Status status;
        h5::Handle file = h5::open_serial_file(path_, true, status);
        h5::Handle g = file.valid() ? h5::open_group(file.get(), group_, status) : h5::Handle();
        const hsize_t at[1] = {rows_}, one[1] = {1}, grown[1] = {rows_ + 1};
        for (std::size_t k = 0; k < columns_.size() && status.ok(); ++k) {
            h5::Handle d(status.check_id(H5Dopen2(g.get(), columns_[k].c_str(), H5P_DEFAULT), "H5Dopen2(" + columns_[k] + ")"),
                         H5Dclose);
            status.check(H5Dset_extent(d.get(), grown), "H5Dset_extent");
            h5::Handle fs(status.check_id(H5Dget_space(d.get()), "H5Dget_space"), H5Sclose);
            h5::Handle ms(status.check_id(H5Screate_simple(1, one, nullptr), "H5Screate_simple"), H5Sclose);
            status.check(H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, at, nullptr, one, nullptr), "H5Sselect_hyperslab");
            status.check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, &values[k]), "H5Dwrite");
        }
        g.close();
        status.check(file.close(), "closing the file");
        if (status.ok()) ++rows_;
        else error = "cannot write a row to '" + path_ + "': " + status.error();
    }
    broadcast_root_error(comm_, error);
}

}  // namespace wetdem::io
