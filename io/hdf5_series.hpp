#pragma once
// Time series in HDF5 (series.h5, beside series.csv): each table is a group holding one
// growing 1-D dataset per column (e.g. /series/kinetic_energy, /series/time), with the column
// order in the group's "columns" attribute. Rank 0 writes; the file is opened, extended and
// closed for every row, so a run that is killed leaves a complete, readable file.
#include "io/errors.hpp"

#include <mpi.h>

#include <limits>
#include <string>
#include <vector>

namespace wetdem::io {

class Hdf5Table {
public:
    enum class Mode {
        NewFile,   ///< create (truncate) the file, then the table
        AddTable,  ///< the file exists (or is created): add the table, replacing one of the same name
        Resume,    ///< after a restart: keep an existing table with the same columns, dropping its
                   ///< rows with time > resume_time (left by a run that went on past the checkpoint)
    };

    /// `columns[0]` must be the time. Collective. \throws OutputError on every rank when rank 0
    /// cannot create or open the file.
    Hdf5Table(MPI_Comm comm, std::string path, std::string group, std::vector<std::string> columns, Mode mode,
              double resume_time = std::numeric_limits<double>::infinity());

    /// Appends one row. Collective (rank 0 writes, the outcome reaches every rank).
    /// \throws std::invalid_argument on a wrong number of values; OutputError when rank 0 fails.
    void write_row(const std::vector<double>& values);

    [[nodiscard]] std::size_t rows() const noexcept { return rows_; }

private:
    MPI_Comm comm_;
    std::string path_, group_;
    std::vector<std::string> columns_;
    std::size_t rows_ = 0;  // rank 0
};

}  // namespace wetdem::io
