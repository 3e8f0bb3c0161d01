// final.csv: the owned particles of every rank in id order (io/snapshot_order.hpp's KeyOrder
// puts the r-th piece of that order on rank r), written by the ranks in turn into one file.
#include "io/final_csv.hpp"

#include "io/particle_columns.hpp"
#include "io/root_status.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace wetdem::io {
namespace {

/// Numbers per particle after its id: one per column of the header but the first.
int doubles_per_particle(bool with_species)
{
    const std::string header = final_csv_header(with_species);
    return static_cast<int>(std::count(header.begin(), header.end(), ','));
}

/// Appends rows [0, ids.size()) to f: id, then `per_row` values of row k at values[k * per_row].
/// \return whether every write succeeded
bool append_rows(std::FILE* f, const std::vector<std::uint64_t>& ids, const std::vector<double>& values, int per_row)
{
    bool ok = true;
    for (std::size_t k = 0; k < ids.size() && ok; ++k) {
        ok = std::fprintf(f, "%" PRIu64, ids[k]) > 0;
        const double* d = &values[k * static_cast<std::size_t>(per_row)];
        for (int c = 0; c < per_row && ok; ++c) ok = std::fprintf(f, ",%.17g", d[c]) > 0;
        ok = ok && std::fputc('\n', f) != EOF;
    }
    return ok;
}

/// This rank's turn: open `tmp` (rank 0 creates it and writes the header, the others append),
/// write its rows, close. \return "" or the error
std::string write_turn(const std::string& tmp, bool first, const std::string& header, const std::vector<std::uint64_t>& ids,
                       const std::vector<double>& values, int per_row)
{
    std::FILE* f = std::fopen(tmp.c_str(), first ? "w" : "a");
    if (f == nullptr) return "cannot write '" + tmp + "': " + std::strerror(errno);
    bool ok = !first || std::fprintf(f, "%s\n", header.c_str()) > 0;
    ok = ok && append_rows(f, ids, values, per_row);
    const int write_errno = ok ? 0 : errno;
    const bool closed = std::fclose(f) == 0;
    if (ok && closed) return "";
    return "error writing '" + tmp + "': " + std::strerror(ok ? errno : write_errno);
}

}  // namespace

std::string final_csv_header(bool with_species)
{
    std::string header;
    ParticleStore{}.for_each_field(0, [&header, with_species](const FieldInfo& f, const auto&) {
        if ((f.policies & with_species_only) != 0 && !with_species) return;
        if (*f.csv != '\0') header += std::string(header.empty() ? "" : ",") + f.csv;
    });
    return header + ",liquid";
}

void write_final_csv(const ParticleStore& store, const std::vector<double>& liquid, MPI_Comm comm,
                     const std::string& path, bool with_species)
{
    const int per_row = doubles_per_particle(with_species);
    int rank = 0;
    int size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    const std::size_t n = store.num_owned();
    if (!liquid.empty() && liquid.size() != n) throw std::invalid_argument("write_final_csv: one liquid value per owned particle");

    // 1. the id order over the ranks (io/snapshot_order.hpp): rank r holds the r-th piece of it;
    //    the columns move one at a time, then interleave into this rank's rows
    const KeyOrder order = id_order(store, comm);
    const std::size_t rows = order.block().count;
    const std::vector<std::uint64_t> ids = ordered_values(order, store.gid, n);
    std::vector<double> values(rows * static_cast<std::size_t>(per_row));
    int at = 0;  // the column of the row being filled
    const auto add_column = [&](const std::vector<double>& sorted, int width) {
        for (std::size_t k = 0; k < rows; ++k)
            for (int c = 0; c < width; ++c)
                values[k * static_cast<std::size_t>(per_row) + static_cast<std::size_t>(at + c)] =
                    sorted[k * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)];
        at += width;
    };
    store.for_each_field(0, [&](const FieldInfo& f, const auto& column) {
        using T = typename std::decay_t<decltype(column)>::value_type;
        if (*f.csv == '\0' || ((f.policies & with_species_only) != 0 && !with_species)) return;
        if constexpr (std::is_same_v<T, Vec3>) {
            add_column(ordered_values(order, column, n), 3);
        } else if constexpr (std::is_same_v<T, double>) {
            add_column(ordered_values(order, column, n), 1);
        } else if constexpr (std::is_same_v<T, std::uint8_t>) {
            add_column(order.apply(std::vector<double>(column.begin(), column.begin() + static_cast<std::ptrdiff_t>(n))), 1);
        }
    });
    add_column(order.apply(liquid.empty() ? store.film.data() : liquid.data(), n, 1), 1);

    // 2. the ranks write their pieces in turn into one file (rank 0 first, with the header); a
    //    rank that finds an earlier one failed writes nothing; then rank 0 gives it its name
    const std::string tmp = path + ".tmp";
    int earlier_ok = 1;
    if (rank > 0) MPI_Recv(&earlier_ok, 1, MPI_INT, rank - 1, 7101, comm, MPI_STATUS_IGNORE);
    std::string error;
    if (earlier_ok) error = write_turn(tmp, rank == 0, final_csv_header(with_species), ids, values, per_row);
    const int ok = earlier_ok && error.empty() ? 1 : 0;
    if (rank + 1 < size) MPI_Send(&ok, 1, MPI_INT, rank + 1, 7101, comm);
    error = lowest_rank_error(comm, error);
    if (error.empty() && rank == 0 && std::rename(tmp.c_str(), path.c_str()) != 0)
        error = "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
    if (!error.empty() && rank == 0) std::remove(tmp.c_str());
    broadcast_root_error(comm, error);  // every rank has the writers' error; rank 0 adds the rename's
}

}  // namespace wetdem::io
