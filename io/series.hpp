#pragma once
// A time series as CSV (series.csv): a header of column names, then one row of numbers per call.
#include "io/errors.hpp"

#include <mpi.h>

#include <cstdio>
#include <string>
#include <vector>

namespace wetdem::io {

/// Rank 0 writes the file; on other ranks every call is a no-op, so all ranks may call the same code.
/// Each row is flushed at once, so a run that is killed keeps the rows written so far.
class SeriesWriter {
public:
    enum class Mode {
        Truncate,  ///< start a new file
        Append,    ///< keep an existing file whose header matches (after a restart); else start a new one
    };

    /// Opens (or creates) `path` and writes the header line `columns` joined by commas.
    /// \pre collective over comm; columns non-empty and free of commas and newlines.
    /// \throws OutputError on every rank if rank 0 cannot open the file, or (Append) the existing
    ///         header differs from `columns`.
    SeriesWriter(MPI_Comm comm, const std::string& path, std::vector<std::string> columns, Mode mode = Mode::Truncate);
    ~SeriesWriter();
    SeriesWriter(const SeriesWriter&) = delete;
    SeriesWriter& operator=(const SeriesWriter&) = delete;

    /// Writes one row, every value with 17 significant digits (nan/inf as printf writes them).
    /// Not collective. \throws std::invalid_argument if values.size() != number of columns (all ranks).
    /// \throws OutputError (rank 0) if the row cannot be written.
    void write_row(const std::vector<double>& values);

    [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }

private:
    std::vector<std::string> columns_;
    std::string path_;
    std::FILE* file_ = nullptr;  // open on rank 0 only
};

}  // namespace wetdem::io
