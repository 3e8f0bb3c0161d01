#include "io/final_csv.hpp"

#include "io/root_status.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <climits>
#include <cstdio>
#include <cstring>
#include <numeric>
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

std::string write_sorted(const std::string& path, const std::vector<std::uint64_t>& gids,
                         const std::vector<double>& values, bool with_species)
{
    const int k_doubles_per_particle = doubles_per_particle(with_species);
    std::vector<std::size_t> order(gids.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gids[a] < gids[b]; });

    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (f == nullptr) return "cannot write '" + tmp + "': " + std::strerror(errno);
    bool ok = std::fprintf(f, "%s\n", final_csv_header(with_species).c_str()) > 0;
    for (const std::size_t p : order) {
        if (!ok) break;
        ok = std::fprintf(f, "%" PRIu64, gids[p]) > 0;
        const double* d = &values[p * static_cast<std::size_t>(k_doubles_per_particle)];
        for (int k = 0; k < k_doubles_per_particle && ok; ++k) ok = std::fprintf(f, ",%.17g", d[k]) > 0;
        ok = ok && std::fputc('\n', f) != EOF;
    }
    const int write_errno = ok ? 0 : errno;
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
        const int e = ok ? errno : write_errno;
        std::remove(tmp.c_str());
        return "error writing '" + tmp + "': " + std::strerror(e);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) return "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
    return "";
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
    const int k_doubles_per_particle = doubles_per_particle(with_species);
    int rank = 0;
    int size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);

    // 1. pack the owned particles
    const std::size_t n = store.num_owned();
    if (!liquid.empty() && liquid.size() != n) throw std::invalid_argument("write_final_csv: one liquid value per owned particle");
    std::vector<std::uint64_t> gids(store.gid.begin(), store.gid.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<double> values;
    values.reserve(n * static_cast<std::size_t>(k_doubles_per_particle));
    for (std::size_t i = 0; i < n; ++i) {
        store.for_each_field(0, [&values, i, with_species](const FieldInfo& f, const auto& column) {
            using T = typename std::decay_t<decltype(column)>::value_type;
            if (*f.csv == '\0' || ((f.policies & with_species_only) != 0 && !with_species)) return;
            if constexpr (std::is_same_v<T, Vec3>) values.insert(values.end(), column[i].data(), column[i].data() + 3);
            else if constexpr (std::is_same_v<T, double>) values.push_back(column[i]);
            else if constexpr (std::is_same_v<T, std::uint8_t>) values.push_back(static_cast<double>(column[i]));
        });
        values.push_back(liquid.empty() ? store.film[i] : liquid[i]);
    }

    // 2. every rank checks that the gathered doubles fit MPI's int counts
    long long local = static_cast<long long>(n);
    long long total = 0;
    MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
    if (total * k_doubles_per_particle > INT_MAX)
        throw OutputError("write_final_csv: " + std::to_string(total) + " particles are too many for one gather");

    // 3. counts, then ids and values to rank 0
    const int my_count = static_cast<int>(n);
    std::vector<int> counts(rank == 0 ? size : 0);
    MPI_Gather(&my_count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
    std::vector<int> displs(counts.size(), 0);
    std::vector<int> value_counts(counts.size(), 0);
    std::vector<int> value_displs(counts.size(), 0);
    for (std::size_t r = 0; r < counts.size(); ++r) {
        value_counts[r] = counts[r] * k_doubles_per_particle;
        if (r > 0) {
            displs[r] = displs[r - 1] + counts[r - 1];
            value_displs[r] = value_displs[r - 1] + value_counts[r - 1];
        }
    }
    const std::size_t all = rank == 0 ? static_cast<std::size_t>(total) : 0;
    std::vector<std::uint64_t> all_gids(all);
    std::vector<double> all_values(all * static_cast<std::size_t>(k_doubles_per_particle));
    MPI_Gatherv(gids.data(), my_count, MPI_UINT64_T, all_gids.data(), counts.data(), displs.data(), MPI_UINT64_T, 0, comm);
    MPI_Gatherv(values.data(), my_count * k_doubles_per_particle, MPI_DOUBLE, all_values.data(), value_counts.data(),
                value_displs.data(), MPI_DOUBLE, 0, comm);

    // 4. rank 0 writes; the outcome reaches every rank
    const std::string error = rank == 0 ? write_sorted(path, all_gids, all_values, with_species) : std::string();
    broadcast_root_error(comm, error);
}

}  // namespace wetdem::io
