#include "io/series.hpp"

#include "io/root_status.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace wetdem::io {
namespace {

std::string join(const std::vector<std::string>& columns)
{
    std::string line;
    for (const std::string& c : columns) line += (line.empty() ? "" : ",") + c;
    return line;
}

/// The first line of an existing, non-empty file, or false when there is none.
bool existing_header(const std::string& path, std::string& header)
{
    std::ifstream in(path);
    return in && std::getline(in, header) && !header.empty();
}

}  // namespace

SeriesWriter::SeriesWriter(MPI_Comm comm, const std::string& path, std::vector<std::string> columns, Mode mode)
    : columns_(std::move(columns)), path_(path)
{
    if (columns_.empty()) throw std::invalid_argument("SeriesWriter: no columns for '" + path + "'");
    for (const std::string& c : columns_)
        if (c.empty() || c.find_first_of(",\n\r") != std::string::npos)
            throw std::invalid_argument("SeriesWriter: bad column name '" + c + "' for '" + path + "'");

    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    std::string error;
    if (rank == 0) {
        const std::string header = join(columns_);
        std::string old_header;
        const bool append = mode == Mode::Append && existing_header(path, old_header);
        if (append && old_header != header) {
            error = path + ": cannot append, its header '" + old_header + "' differs from '" + header + "'";
        } else {
            file_ = std::fopen(path.c_str(), append ? "a" : "w");
            if (file_ == nullptr) error = "cannot open '" + path + "' for writing: " + std::strerror(errno);
            else if (!append && (std::fprintf(file_, "%s\n", header.c_str()) < 0 || std::fflush(file_) != 0))
                error = "cannot write '" + path + "': " + std::strerror(errno);
        }
    }
    try {
        broadcast_root_error(comm, error);
    } catch (...) {
        if (file_ != nullptr) std::fclose(file_);
        file_ = nullptr;
        throw;
    }
}

SeriesWriter::~SeriesWriter()
{
    if (file_ != nullptr) std::fclose(file_);
}

void SeriesWriter::write_row(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
        throw std::invalid_argument("SeriesWriter: row of " + std::to_string(values.size()) + " values for " +
                                    std::to_string(columns_.size()) + " columns in '" + path_ + "'");
    if (file_ == nullptr) return;
    bool ok = true;
    for (std::size_t k = 0; k < values.size() && ok; ++k) ok = std::fprintf(file_, k == 0 ? "%.17g" : ",%.17g", values[k]) > 0;
    ok = ok && std::fputc('\n', file_) != EOF && std::fflush(file_) == 0;
    if (!ok) throw OutputError("cannot write a row to '" + path_ + "': " + std::strerror(errno));
}

}  // namespace wetdem::io
