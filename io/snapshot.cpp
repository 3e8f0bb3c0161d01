// Collective snapshot files in global id order and the XDMF series beside them (see snapshot.hpp):
// the in_snapshot fields of the particle registry, generically, then the derived values.
#include "io/snapshot.hpp"

#include "io/disk_room.hpp"
#include "io/particle_columns.hpp"
#include "io/root_status.hpp"
#include "io/snapshot_order.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace wetdem::io {

namespace {

using h5::RowBlock;

constexpr const char* k_units =
    "SI: m, s, kg, N, N m; velocity m/s, angular velocity rad/s, liquid volumes m^3, angles rad";

// every snapshot field of the registry is one dataset of rows (a wall history would be a group)
#define WETDEM_CHECK_SNAPSHOT_FIELD(type, member, name, unit, policies, csv, check)                    \
    static_assert((static_cast<std::uint32_t>(policies) & in_snapshot) == 0 || is_plain_field<type>, \
                  "snapshot field '" name "' is not an id, a number or a vector");
WETDEM_PARTICLE_FIELDS(WETDEM_CHECK_SNAPSHOT_FIELD)
#undef WETDEM_CHECK_SNAPSHOT_FIELD

/// \throws std::invalid_argument unless `d` holds one value per owned particle of `particles`.
void check_derived(const ParticleStore& particles, const SnapshotDerived& d)
{
    const std::size_t n = particles.num_owned();
    if (d.liquid.size() != n || d.flow_velocity.size() != n || d.granular_temperature.size() != n || d.bridges.size() != n)
        throw std::invalid_argument("write_snapshot: the derived values are not one per owned particle (" + std::to_string(n) +
                                    ")");
}

/// /particles: the in_snapshot store fields (ids as int64, as the XDMF Int attribute reads them),
/// the derived values and the Polyvertex connectivity, field by field in the id order. Collective.
void write_particles(hid_t root, const ParticleStore& particles, const SnapshotDerived& d, const KeyOrder& order,
                     bool with_species, MPI_Comm comm, h5::H5Status& status)
{
    const RowBlock& rows = order.block();
    const std::size_t owned = particles.num_owned();
    h5::Handle g = h5::create_group(root, "particles", status);
    particles.for_each_field(in_snapshot, [&](const FieldInfo& f, const auto& column) {
        if ((f.policies & with_species_only) != 0 && !with_species) return;
        using T = typename std::decay_t<decltype(column)>::value_type;
        if constexpr (std::is_same_v<T, GlobalId>) {
            const std::vector<GlobalId> sorted = ordered_values(order, column, owned);
            const std::vector<std::int64_t> ids(sorted.begin(), sorted.end());
            h5::write_rows(g.get(), f.name, rows, row_shape(column), ids.data(), f.unit, comm, status);
        } else if constexpr (is_plain_field<T>) {
            h5::write_rows(g.get(), f.name, rows, row_shape(column), ordered_values(order, column, owned).data(), f.unit, comm,
                           status);
        }  // no other type is in_snapshot (checked above)
    });
    std::vector<double> speed(owned);
    for (std::size_t i = 0; i < owned; ++i) speed[i] = d.flow_velocity[i].norm();
    h5::write_rows(g.get(), "liquid", rows, {}, order.apply(d.liquid).data(), "m^3", comm, status);
    h5::write_rows(g.get(), "flow_velocity", rows, {3}, ordered_values(order, d.flow_velocity, owned).data(), "m/s", comm, status);
    h5::write_rows(g.get(), "flow_speed", rows, {}, order.apply(speed).data(), "m/s", comm, status);
    h5::write_rows(g.get(), "granular_temperature", rows, {}, order.apply(d.granular_temperature).data(), "m^2/s^2", comm,
                   status);
    h5::write_rows(g.get(), "bridges", rows, {}, order.apply(d.bridges).data(), "", comm, status);
    std::vector<std::int64_t> vertex(rows.count);
    for (std::size_t k = 0; k < vertex.size(); ++k) vertex[k] = static_cast<std::int64_t>(rows.offset + k);
    h5::write_rows(g.get(), "vertex", rows, {}, vertex.data(), "", comm, status);
}

/// A member of every contact, in the contacts' order. Collective.
template <class Member>
std::vector<double> contact_column(const KeyOrder& order, const std::vector<SnapshotContact>& c, Member member)
{
    std::vector<double> local(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) local[k] = c[k].*member;
    return order.apply(local);
}

/// /contacts in the key order of `order`. Collective.
void write_contacts(hid_t root, const std::vector<SnapshotContact>& c, const KeyOrder& order, MPI_Comm comm, h5::H5Status& status)
{
    const RowBlock& rows = order.block();
    h5::Handle g = h5::create_group(root, "contacts", status);
    std::vector<std::int64_t> ids(2 * c.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
        ids[2 * k] = static_cast<std::int64_t>(c[k].first);
        ids[2 * k + 1] = static_cast<std::int64_t>(c[k].second);
    }
    h5::write_rows(g.get(), "ids", rows, {2}, order.apply(ids, 2).data(), "", comm, status);
    h5::write_rows(g.get(), "overlap", rows, {}, contact_column(order, c, &SnapshotContact::overlap).data(), "m", comm, status);
    h5::write_rows(g.get(), "normal_force", rows, {}, contact_column(order, c, &SnapshotContact::normal_force).data(), "N", comm,
                   status);
    h5::write_rows(g.get(), "bridge_volume", rows, {}, contact_column(order, c, &SnapshotContact::bridge_volume).data(), "m^3",
                   comm, status);
}

/// /walls, written by rank 0 (the other ranks take part with no rows). Collective.
void write_walls(hid_t root, const SnapshotWalls& w, MPI_Comm comm, h5::H5Status& status)
{
    const bool writer = parallel::rank(comm) == 0;
    const RowBlock vertex_rows{0, writer ? w.vertices.size() : 0, w.vertices.size()};
    const RowBlock triangle_rows{0, writer ? w.triangles.size() : 0, w.triangles.size()};
    h5::Handle g = h5::create_group(root, "walls", status);
    std::vector<double> xyz(3 * w.vertices.size());
    for (std::size_t k = 0; k < w.vertices.size(); ++k)
        for (int d = 0; d < 3; ++d) xyz[3 * k + d] = w.vertices[k][d];
    std::vector<std::int64_t> corners(3 * w.triangles.size());
    for (std::size_t k = 0; k < w.triangles.size(); ++k)
        for (int d = 0; d < 3; ++d) corners[3 * k + d] = w.triangles[k][d];
    h5::write_rows(g.get(), "vertices", vertex_rows, {3}, xyz.data(), "m", comm, status);
    h5::write_rows(g.get(), "triangles", triangle_rows, {3}, corners.data(), "", comm, status);
    h5::write_rows(g.get(), "wall", triangle_rows, {}, w.wall.data(), "", comm, status);
}

void write_root_attributes(hid_t root, const SnapshotInfo& info, const RowBlock& prow, const RowBlock& crow, MPI_Comm comm,
                           h5::H5Status& status)
{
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
    h5::write_attribute(root, "wall_vertices", static_cast<std::uint64_t>(info.walls.vertices.size()), status);
    h5::write_attribute(root, "wall_triangles", static_cast<std::uint64_t>(info.walls.triangles.size()), status);
}

}  // namespace

SnapshotCounts write_snapshot(const std::string& path, const ParticleStore& particles, const SnapshotDerived& derived,
                              const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info, MPI_Comm comm)
{
    // 1. global id order: rank r holds a contiguous piece (snapshot_order.hpp)
    check_derived(particles, derived);
    const KeyOrder p = id_order(particles, comm);
    std::vector<OrderKey> keys(contacts.size());
    for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = {contacts[k].first, contacts[k].second};
    const KeyOrder c(keys, comm);
    std::vector<OrderKey>().swap(keys);
    const RowBlock& prow = p.block();
    const RowBlock& crow = c.block();

    // 2. one file, every rank writes its rows of every dataset with one collective call
    h5::H5Status status;
    const std::uint64_t size_bound = prow.total * (sizeof(std::uint64_t) + ParticleStore::bytes_per_particle(in_snapshot) +
                                                   7 * sizeof(double) + 3 * sizeof(std::int64_t)) +
                                     crow.total * (sizeof(SnapshotContact) + 2 * sizeof(std::int64_t)) +
                                     info.case_text.size() + info.walls.vertices.size() * sizeof(Vec3) +
                                     info.walls.triangles.size() * 4 * sizeof(std::int64_t) + k_hdf5_metadata_allowance;
    h5::Handle file = h5::create_parallel_file(path, size_bound, comm, status);
    status.agree(comm, "snapshot '" + path + "'");  // e.g. an unwritable directory: every rank stops here

    write_root_attributes(file.get(), info, prow, crow, comm, status);
    write_particles(file.get(), particles, derived, p, info.with_species, comm, status);
    write_contacts(file.get(), contacts, c, comm, status);
    if (!info.walls.triangles.empty()) write_walls(file.get(), info.walls, comm, status);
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

void SnapshotSeries::write(std::int64_t index, const ParticleStore& particles, const SnapshotDerived& derived,
                           const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info)
{
    const std::string name = file_name(index);
    const SnapshotCounts counts = write_snapshot(dir_ + "/" + name, particles, derived, contacts, info, comm_);
    std::string error;
    if (parallel::rank(comm_) == 0) {
        // a rewritten snapshot (same step after a restart) replaces its old entry
        while (!frames_.empty() && frames_.back().step >= info.step) frames_.pop_back();
        // and an older frame whose file this one replaces (a restart with another interval)
        frames_.erase(std::remove_if(frames_.begin(), frames_.end(), [&name](const XdmfFrame& f) { return f.file == name; }),
                      frames_.end());
        frames_.push_back({name, info.step, info.time, counts.particles, info.with_species, info.walls.vertices.size(),
                           info.walls.triangles.size()});
        error = write_xdmf(xdmf_path(), frames_);
        if (error.empty() && !info.walls.triangles.empty()) error = write_walls_xdmf(walls_xdmf_path(), frames_);
    }
    broadcast_root_error(comm_, error);
}

}  // namespace wetdem::io
