// Collective snapshot files in global id order and the XDMF series beside them (see snapshot.hpp).
#include "io/snapshot.hpp"

#include "io/disk_room.hpp"
#include "io/root_status.hpp"
#include "io/snapshot_order.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace wetdem::io {

namespace {

constexpr const char* k_units =
    "SI: m, s, kg, N, N m; velocity m/s, angular velocity rad/s, liquid volumes m^3, angles rad";

/// Column `member` (n_components doubles at byte offset `at`) of sorted rows.
template <class Row>
std::vector<double> column(const std::vector<Row>& rows, std::size_t at, int n_components)
{
    std::vector<double> out(rows.size() * static_cast<std::size_t>(n_components));
    for (std::size_t k = 0; k < rows.size(); ++k)
        std::memcpy(&out[k * static_cast<std::size_t>(n_components)], reinterpret_cast<const char*>(&rows[k]) + at,
                    sizeof(double) * static_cast<std::size_t>(n_components));
    return out;
}

}  // namespace

SnapshotCounts write_snapshot(const std::string& path, const std::vector<SnapshotParticle>& particles,
                              const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info, MPI_Comm comm)
{
    // 1. global id order: rank r holds a contiguous piece (snapshot_order.hpp)
    h5::RowBlock prow, crow;
    const auto p = order_by_key(particles, [](const SnapshotParticle& r) { return OrderKey{r.id, 0}; }, prow, comm);
    const auto c = order_by_key(contacts, [](const SnapshotContact& r) { return OrderKey{r.first, r.second}; }, crow, comm);

    // 2. one file, every rank writes its rows of every dataset with one collective call
    h5::H5Status status;
    const std::uint64_t size_bound = prow.total * (sizeof(SnapshotParticle) + 2 * sizeof(std::int64_t)) +
                                     crow.total * (sizeof(SnapshotContact) + 2 * sizeof(std::int64_t)) +
                                     info.case_text.size() + k_hdf5_metadata_allowance;
    h5::Handle file = h5::create_parallel_file(path, size_bound, comm, status);
    status.agree(comm, "snapshot '" + path + "'");  // e.g. an unwritable directory: every rank stops here

    const hid_t root = file.get();
    h5::write_attribute(root, "creator", std::string("wetdem"), status);
    h5::write_attribute(root, "kind", std::string("snapshot"), status);
    h5::write_attribute(root, "format_version", k_snapshot_format_version, status);
    h5::write_provenance_attributes(root, status);
    h5::write_attribute(root, "time", info.time, status);
    h5::write_attribute(root, "step", info.step, status);
    h5::write_attribute(root, "dt", info.dt, status);
    h5::write_attribute(root, "wall_angle", info.wall_angle, status);
    h5::write_attribute(root, "units", std::string(k_units), status);
    h5::write_attribute(root, "case_text", info.case_text, status);
    h5::write_attribute(root, "particles", static_cast<std::uint64_t>(prow.total), status);
    h5::write_attribute(root, "contacts", static_cast<std::uint64_t>(crow.total), status);
    h5::write_attribute(root, "ranks", static_cast<std::int64_t>(parallel::size(comm)), status);

    {
        h5::Handle g = h5::create_group(root, "particles", status);
        std::vector<std::int64_t> ids(p.size()), vertex(p.size());
        for (std::size_t k = 0; k < p.size(); ++k) {
            ids[k] = static_cast<std::int64_t>(p[k].id);
            vertex[k] = static_cast<std::int64_t>(prow.offset + k);
        }
        h5::write_rows(g.get(), "id", prow, {}, ids.data(), "", comm, status);
        const std::vector<hsize_t> vec{3};
        h5::write_rows(g.get(), "position", prow, vec, column(p, offsetof(SnapshotParticle, position), 3).data(), "m", comm, status);
        h5::write_rows(g.get(), "velocity", prow, vec, column(p, offsetof(SnapshotParticle, velocity), 3).data(), "m/s", comm, status);
        h5::write_rows(g.get(), "angular_velocity", prow, vec, column(p, offsetof(SnapshotParticle, angular_velocity), 3).data(),
                       "rad/s", comm, status);
        h5::write_rows(g.get(), "force", prow, vec, column(p, offsetof(SnapshotParticle, force), 3).data(), "N", comm, status);
        h5::write_rows(g.get(), "radius", prow, {}, column(p, offsetof(SnapshotParticle, radius), 1).data(), "m", comm, status);
        h5::write_rows(g.get(), "film", prow, {}, column(p, offsetof(SnapshotParticle, film), 1).data(), "m^3", comm, status);
        h5::write_rows(g.get(), "liquid", prow, {}, column(p, offsetof(SnapshotParticle, liquid), 1).data(), "m^3", comm, status);
        h5::write_rows(g.get(), "flow_velocity", prow, vec, column(p, offsetof(SnapshotParticle, flow_velocity), 3).data(),
                       "m/s", comm, status);
        h5::write_rows(g.get(), "flow_speed", prow, {}, column(p, offsetof(SnapshotParticle, flow_speed), 1).data(), "m/s",
                       comm, status);
        h5::write_rows(g.get(), "granular_temperature", prow, {},
                       column(p, offsetof(SnapshotParticle, granular_temperature), 1).data(), "m^2/s^2", comm, status);
        std::vector<std::int64_t> bridges(p.size());
        for (std::size_t k = 0; k < p.size(); ++k) bridges[k] = p[k].bridges;
        h5::write_rows(g.get(), "bridges", prow, {}, bridges.data(), "", comm, status);
        h5::write_rows(g.get(), "vertex", prow, {}, vertex.data(), "", comm, status);
    }
    {
        h5::Handle g = h5::create_group(root, "contacts", status);
        std::vector<std::int64_t> ids(2 * c.size());
        for (std::size_t k = 0; k < c.size(); ++k) {
            ids[2 * k] = static_cast<std::int64_t>(c[k].first);
            ids[2 * k + 1] = static_cast<std::int64_t>(c[k].second);
        }
        h5::write_rows(g.get(), "ids", crow, {2}, ids.data(), "", comm, status);
        h5::write_rows(g.get(), "overlap", crow, {}, column(c, offsetof(SnapshotContact, overlap), 1).data(), "m", comm, status);
        h5::write_rows(g.get(), "normal_force", crow, {}, column(c, offsetof(SnapshotContact, normal_force), 1).data(), "N",
                       comm, status);
        h5::write_rows(g.get(), "bridge_volume", crow, {}, column(c, offsetof(SnapshotContact, bridge_volume), 1).data(),
                       "m^3", comm, status);
    }
    status.check(file.close(), "closing the file");
    status.agree(comm, "snapshot '" + path + "'");
    return {prow.total, crow.total};
}

SnapshotSeries::SnapshotSeries(MPI_Comm comm, std::string dir, std::int64_t resume_step) : comm_(comm), dir_(std::move(dir))
{
    if (resume_step >= 0 && parallel::rank(comm_) == 0) frames_ = scan_snapshot_frames(dir_, resume_step);
}

std::string SnapshotSeries::file_name(std::int64_t index)
{
    char name[48];
    std::snprintf(name, sizeof name, "snapshot_%06lld.h5", static_cast<long long>(index));
    return name;
}

void SnapshotSeries::write(std::int64_t index, const std::vector<SnapshotParticle>& particles,
                           const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info)
{
    const std::string name = file_name(index);
    const SnapshotCounts counts = write_snapshot(dir_ + "/" + name, particles, contacts, info, comm_);
    std::string error;
    if (parallel::rank(comm_) == 0) {
        // a rewritten snapshot (same step after a restart) replaces its old entry
        while (!frames_.empty() && frames_.back().step >= info.step) frames_.pop_back();
        // and an older frame whose file this one replaces (a restart with another interval)
        frames_.erase(std::remove_if(frames_.begin(), frames_.end(), [&name](const XdmfFrame& f) { return f.file == name; }),
                      frames_.end());
        frames_.push_back({name, info.step, info.time, counts.particles});
        error = write_xdmf(xdmf_path(), frames_);
    }
    broadcast_root_error(comm_, error);
}

}  // namespace wetdem::io
