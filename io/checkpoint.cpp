// Checkpoint files: collective write in id order through a temporary name, validation on rank 0
// with one shared verdict, collective read in even slabs, the case of a checkpoint, and the
// rotation that keeps the newest checkpoints of a run (see checkpoint.hpp).
#include "io/checkpoint.hpp"

#include "io/case_file.hpp"
#include "io/disk_room.hpp"
#include "io/hdf5_common.hpp"
#include "io/particle_columns.hpp"
#include "io/root_status.hpp"
#include "io/snapshot_order.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace wetdem::io {

namespace {

namespace fs = std::filesystem;
using h5::RowBlock;

constexpr const char* k_units = "SI: m, s, kg, N, N m, kg m^2; liquid volumes m^3; angles rad";
constexpr const char* k_random_state =
    "none: every random number is a pure function of (init.seed, particle id, stream), see core/keyed_random.hpp";

// ---- contact histories as the datasets store them ----

/// The bytes of one history in a file (the size bound of a new file).
struct PlainHistory {
    double tangential[3];
    double rolling[3];
    double share_first;
    double share_second;
    std::uint8_t flags;
};

/// The flags dataset's bits of a history: 1 touching, 2 wet, 4 formed_dry.
std::uint8_t flag_bits(const ContactHistory& h)
{
    return static_cast<std::uint8_t>((h.touching ? 1 : 0) | (h.wet ? 2 : 0) | (h.formed_dry ? 4 : 0));
}

/// The history members of histories read from a file, as the datasets store them.
struct HistoryColumns {
    std::vector<double> tangential, rolling, share_first, share_second;
    std::vector<std::uint8_t> flags;
    void resize(std::size_t histories)
    {
        tangential.resize(3 * histories);
        rolling.resize(3 * histories);
        share_first.resize(histories);
        share_second.resize(histories);
        flags.resize(histories);
    }
    [[nodiscard]] ContactHistory get(std::size_t k) const
    {
        ContactHistory h;
        h.tangential_spring = Vec3(tangential[3 * k], tangential[3 * k + 1], tangential[3 * k + 2]);
        h.rolling_spring = Vec3(rolling[3 * k], rolling[3 * k + 1], rolling[3 * k + 2]);
        h.share_first = share_first[k];
        h.share_second = share_second[k];
        h.touching = (flags[k] & 1) != 0;
        h.wet = (flags[k] & 2) != 0;
        h.formed_dry = (flags[k] & 4) != 0;
        return h;
    }
};

/// All `total` rows on rank 0, none elsewhere (data that rank 0 holds for the whole run).
RowBlock rows_on_root(std::uint64_t total, MPI_Comm comm)
{
    const bool root_rank = parallel::rank(comm) == 0;
    return RowBlock{root_rank ? 0 : total, root_rank ? total : 0, total};
}

/// Writes the five history datasets of group g in the order of `order`, one member at a time: a
/// member's values are made, put in order, written and freed before the next is made, so the
/// histories are never all copied at once. `count` histories of this rank, `per_record` of them
/// per record of `order` (walls: one per wall); for_each(fn) calls fn(k, history) for the
/// histories to write, k their index; the others are written clear (zeros). Collective.
template <class ForEach>
void write_ordered_histories(hid_t g, const KeyOrder& order, const std::vector<hsize_t>& shape, std::size_t count,
                             std::size_t per_record, ForEach&& for_each, MPI_Comm comm, h5::H5Status& status)
{
    const auto member = [&](std::size_t width, auto value_of) {
        using T = decltype(value_of(ContactHistory{}, 0));
        std::vector<T> local(count * width, T{});
        for_each([&](std::size_t k, const ContactHistory& h) {
            for (std::size_t c = 0; c < width; ++c) local[k * width + c] = value_of(h, c);
        });
        return order.apply(local, per_record * width);
    };
    const RowBlock& rows = order.block();
    std::vector<hsize_t> vec = shape;
    vec.push_back(3);
    h5::write_rows(g, "tangential_spring", rows, vec,
                   member(3, [](const ContactHistory& h, std::size_t c) { return h.tangential_spring[c]; }).data(), "m", comm, status);
    h5::write_rows(g, "rolling_spring", rows, vec,
                   member(3, [](const ContactHistory& h, std::size_t c) { return h.rolling_spring[c]; }).data(), "rad", comm, status);
    h5::write_rows(g, "share_first", rows, shape,
                   member(1, [](const ContactHistory& h, std::size_t) { return h.share_first; }).data(), "m^3", comm, status);
    h5::write_rows(g, "share_second", rows, shape,
                   member(1, [](const ContactHistory& h, std::size_t) { return h.share_second; }).data(), "m^3", comm, status);
    h5::write_rows(g, "flags", rows, shape, member(1, [](const ContactHistory& h, std::size_t) { return flag_bits(h); }).data(),
                   "bit 0 touching, bit 1 wet, bit 2 formed_dry", comm, status);
}

void read_histories(hid_t g, const RowBlock& rows, const std::vector<hsize_t>& shape, HistoryColumns& c, MPI_Comm comm,
                    h5::H5Status& status)
{
    std::vector<hsize_t> vec = shape;
    vec.push_back(3);
    h5::read_rows(g, "tangential_spring", rows, vec, c.tangential.data(), comm, status);
    h5::read_rows(g, "rolling_spring", rows, vec, c.rolling.data(), comm, status);
    h5::read_rows(g, "share_first", rows, shape, c.share_first.data(), comm, status);
    h5::read_rows(g, "share_second", rows, shape, c.share_second.data(), comm, status);
    h5::read_rows(g, "flags", rows, shape, c.flags.data(), comm, status);
}

/// Group `name` of keyed histories (contacts, mesh contacts) in the order of `order`: ids
/// (rows x width) uint64, which make_ids() returns in row order (freed before the histories are
/// made), then the `count` histories of for_each (write_ordered_histories). Collective.
template <class MakeIds, class ForEach>
void write_keyed_histories(hid_t root, const char* name, const KeyOrder& order, hsize_t width, MakeIds&& make_ids,
                           std::size_t count, ForEach&& for_each, const char* id_units, MPI_Comm comm, h5::H5Status& status)
{
    h5::Handle g = h5::create_group(root, name, status);
    h5::write_rows(g.get(), "ids", order.block(), {width}, make_ids().data(), id_units, comm, status);
    write_ordered_histories(g.get(), order, {}, count, 1, for_each, comm, status);
}

/// fn(lower id, higher id, history) for each contact to write: the live ones, else state.contacts.
template <class Fn>
void for_each_contact(const CheckpointState& state, Fn&& fn)
{
    if (state.live_contacts != nullptr)
        state.live_contacts->for_each_engaged_owned(*state.live_particles, *state.live_list,
                                                    [&fn](const PairKey& key, const ContactHistory& h) { fn(key.first, key.second, h); });
    else
        for (const ContactRecord& r : state.contacts) fn(r.first, r.second, r.history);
}

HistoryColumns read_keyed_histories(hid_t root, const char* name, const RowBlock& rows, hsize_t width,
                                    std::vector<std::uint64_t>& ids, MPI_Comm comm, h5::H5Status& status)
{
    h5::Handle g = h5::open_group(root, name, status);
    ids.assign(width * rows.count, 0);
    h5::read_rows(g.get(), "ids", rows, {width}, ids.data(), comm, status);
    HistoryColumns hist;
    hist.resize(rows.count);
    read_histories(g.get(), rows, {}, hist, comm, status);
    return hist;
}

// ---- the wall histories: /particles/wall_history, W histories per particle row ----

constexpr const char* k_wall_history_group = "wall_history";

/// The datasets of the wall histories, relative to /particles, with their trailing shapes.
std::vector<std::pair<std::string, std::vector<hsize_t>>> wall_history_datasets(hsize_t walls)
{
    const std::string g = std::string(k_wall_history_group) + "/";
    return {{g + "tangential_spring", {walls, 3}}, {g + "rolling_spring", {walls, 3}}, {g + "share_first", {walls}},
            {g + "share_second", {walls}}, {g + "flags", {walls}}};
}

/// Writes the history of every owned particle of `particles` with each of the `walls` walls (a
/// pair of `engaged` takes its history, every other one the clear history of a pair that has
/// never touched: zeros) as the wall_history datasets of group g, in the id order of `order`.
/// Collective.
void write_wall_histories(hid_t g, const ParticleStore& particles, const std::vector<WallHistoryRecord>& engaged,
                          std::size_t walls, const KeyOrder& order, MPI_Comm comm, h5::H5Status& status)
{
    // the local index of each engaged contact's particle (a map of those particles' ids only)
    const std::size_t owned = particles.num_owned();
    std::unordered_map<GlobalId, std::size_t> index_of;
    for (const WallHistoryRecord& r : engaged) index_of.emplace(r.particle, owned);  // owned: not found
    for (std::size_t i = 0; i < owned && !index_of.empty(); ++i)
        if (const auto it = index_of.find(particles.gid[i]); it != index_of.end()) it->second = i;
    for (const WallHistoryRecord& r : engaged)
        if (index_of.at(r.particle) == owned || r.wall >= walls)
            status.fail("the wall contact of particle " + std::to_string(r.particle) + " with wall " + std::to_string(r.wall) +
                        " names no owned particle or no wall of the case");
    h5::Handle w = h5::create_group(g, k_wall_history_group, status);
    write_ordered_histories(
        w.get(), order, {walls}, owned * walls, walls,
        [&](auto&& fn) {
            for (const WallHistoryRecord& r : engaged)
                if (const std::size_t i = index_of.at(r.particle); i != owned && r.wall < walls) fn(i * walls + r.wall, r.history);
        },
        comm, status);
}

/// This rank's rows (block `rows`) of the wall_history datasets of group g: `walls` histories per
/// particle, in row order. Collective.
HistoryColumns read_wall_histories(hid_t g, const RowBlock& rows, std::size_t walls, MPI_Comm comm, h5::H5Status& status)
{
    h5::Handle w = h5::open_group(g, k_wall_history_group, status);
    HistoryColumns history;
    history.resize(rows.count * walls);
    read_histories(w.get(), rows, {walls}, history, comm, status);
    return history;
}

/// The engaged histories (ContactHistory::engaged) of dense wall histories read for the particles
/// `ids` (row order), by particle then wall; the others are clear in a checkpoint wetdem wrote.
std::vector<WallHistoryRecord> engaged_wall_histories(const std::vector<GlobalId>& ids, const HistoryColumns& history,
                                                      std::size_t walls)
{
    std::vector<WallHistoryRecord> out;
    for (std::size_t i = 0; i < ids.size(); ++i)
        for (std::size_t w = 0; w < walls; ++w)
            if (const WallHistory h = history.get(i * walls + w); h.engaged())
                out.push_back({ids[i], static_cast<std::uint32_t>(w), h});
    return out;
}

// ---- one particle field as a dataset (core/particle_fields.hpp) ----

/// Writes one field of this rank's owned particles (the first `owned` of `column`, in slot order)
/// as its dataset, in the id order of `order`; only one field's copies exist at a time. Collective.
template <class T>
void write_ordered_field(hid_t g, const FieldInfo& f, const std::vector<T>& column, std::size_t owned, const KeyOrder& order,
                         MPI_Comm comm, h5::H5Status& status)
{
    h5::write_rows(g, f.name, order.block(), row_shape(column), ordered_values(order, column, owned).data(), f.unit, comm, status);
}

/// Reads one field's rows of this rank (block `rows`, column already sized) from group g. Collective.
template <class T>
void read_field(hid_t g, const FieldInfo& f, std::vector<T>& column, const RowBlock& rows, MPI_Comm comm, h5::H5Status& status)
{
    if constexpr (std::is_same_v<T, Vec3>) {
        std::vector<double> values(3 * column.size());
        h5::read_rows(g, f.name, rows, row_shape(column), values.data(), comm, status);
        for (std::size_t i = 0; i < column.size(); ++i) column[i] = Vec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
    } else {
        h5::read_rows(g, f.name, rows, row_shape(column), column.data(), comm, status);
    }
}

std::string join_lines(const std::vector<std::string>& lines)
{
    std::string out;
    for (const std::string& l : lines) {
        std::string one = l;
        std::replace(one.begin(), one.end(), '\n', ' ');
        out += one + "\n";
    }
    return out;
}

std::vector<std::string> split_lines(const std::string& text)
{
    std::vector<std::string> out;
    std::size_t from = 0;
    while (from < text.size()) {
        const std::size_t nl = text.find('\n', from);
        out.push_back(text.substr(from, nl - from));
        if (nl == std::string::npos) break;
        from = nl + 1;
    }
    return out;
}

/// Names, trailing shapes of the per-particle and per-contact datasets (for validation).
struct Expected {
    std::string name;
    std::vector<hsize_t> tail;
    bool per_contact;
    bool optional = false;  ///< a with_species_only field: absent in a run of one species
};

std::vector<Expected> expected_datasets(hsize_t walls)
{
    std::vector<Expected> out;
    const ParticleStore no_particles;
    no_particles.for_each_field(in_checkpoint, [&](const FieldInfo& f, const auto& column) {
        out.push_back({std::string("particles/") + f.name, row_shape(column), false, (f.policies & with_species_only) != 0});
    });
    for (auto& [name, tail] : wall_history_datasets(walls)) out.push_back({"particles/" + name, tail, false});
    for (auto [name, tail] : {std::pair<const char*, std::vector<hsize_t>>{"ids", {2}}, {"tangential_spring", {3}},
                              {"rolling_spring", {3}}, {"share_first", {}}, {"share_second", {}}, {"flags", {}}})
        out.push_back({std::string("contacts/") + name, tail, true});
    return out;
}

/// Rank 0's verdict on a file given to --restart: "" when it may be read.
std::string validate(const std::string& path)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return "no such file";
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe) return "cannot be read";
    }
    h5::silence_errors();
    const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
    if (is_hdf5 <= 0) return "not an HDF5 file (expected a checkpoint_*.h5 written by wetdem)";
    h5::H5Status status;
    h5::Handle file = h5::open_serial_file(path, false, status);
    if (!file.valid()) return "the HDF5 file is truncated or damaged (HDF5 cannot open it)";
    const hid_t root = file.get();
    const auto creator = h5::read_string_attribute(root, "creator");
    if (!creator || *creator != "wetdem") return "an HDF5 file, but not one written by wetdem (no creator = \"wetdem\")";
    const auto kind = h5::read_string_attribute(root, "kind");
    if (!kind || *kind != "checkpoint") return "a wetdem " + (kind ? *kind : std::string("HDF5")) + " file, not a checkpoint";
    const auto version = h5::read_int_attribute(root, "format_version");
    if (!version) return "no format_version attribute";
    if (*version != k_checkpoint_format_version)
        return "checkpoint format version " + std::to_string(*version) + "; this wetdem reads version " +
               std::to_string(k_checkpoint_format_version);
    for (const char* name : {"step", "ranks", "walls"})
        if (!h5::read_int_attribute(root, name)) return std::string("attribute '") + name + "' is missing";
    for (const char* name : {"time", "dt", "liquid_initial", "wall_angle"})
        if (!h5::read_double_attribute(root, name)) return std::string("attribute '") + name + "' is missing";
    for (const char* name : {"case_text", "case_dir", "case_overrides"})
        if (!h5::read_string_attribute(root, name)) return std::string("attribute '") + name + "' is missing";
    const auto n = h5::read_uint_attribute(root, "particles");
    const auto m = h5::read_uint_attribute(root, "contacts");
    if (!n || !m) return "attribute 'particles' or 'contacts' is missing";
    if (*n == 0) return "holds no particles";
    const std::int64_t walls = *h5::read_int_attribute(root, "walls");
    if (walls < 0) return "attribute 'walls' is out of range";
    if (const auto meshes = h5::read_int_attribute(root, "meshes")) {
        const auto k = h5::read_uint_attribute(root, "mesh_contacts");
        if (*meshes < 0 || !k) return "attribute 'meshes' is out of range or 'mesh_contacts' is missing";
        for (auto [name, tail] : {std::pair<const char*, std::vector<hsize_t>>{"ids", {4}}, {"tangential_spring", {3}},
                                  {"rolling_spring", {3}}, {"share_first", {}}, {"share_second", {}}, {"flags", {}}}) {
            std::vector<hsize_t> want{*k};
            want.insert(want.end(), tail.begin(), tail.end());
            if (h5::dataset_shape(root, std::string("mesh_contacts/") + name) != want)
                return std::string("dataset 'mesh_contacts/") + name + "' is missing or has the wrong shape";
        }
    }
    for (const Expected& e : expected_datasets(static_cast<hsize_t>(walls))) {
        std::vector<hsize_t> want{e.per_contact ? *m : *n};
        want.insert(want.end(), e.tail.begin(), e.tail.end());
        if (e.optional && !h5::exists(root, e.name)) continue;
        const std::vector<hsize_t> shape = h5::dataset_shape(root, e.name);
        if (shape.empty()) return "dataset '" + e.name + "' is missing or unreadable";
        if (shape != want) return "dataset '" + e.name + "' has the wrong shape";
    }
    return "";
}

/// The first bad value of a contact history ("" when it is fine): springs finite, shares finite and >= 0.
std::string bad_history(const ContactHistory& h)
{
    if (!h.tangential_spring.allFinite()) return "a non-finite tangential spring";
    if (!h.rolling_spring.allFinite()) return "a non-finite rolling spring";
    if (!(std::isfinite(h.share_first) && h.share_first >= 0.0 && std::isfinite(h.share_second) && h.share_second >= 0.0))
        return "a bridge share that is negative or not finite";
    return "";
}

/// The first problem of one field value of a particle ("" when it is fine): FieldInfo::check.
std::string bad_value(const FieldInfo&, GlobalId) { return ""; }  // ids: checked for order
std::string bad_value(const FieldInfo&, std::uint8_t) { return ""; }  // species: checked against the case

std::string bad_value(const FieldInfo& f, const Vec3& value)
{
    return value.allFinite() ? "" : std::string("a non-finite ") + f.name;
}

std::string bad_value(const FieldInfo& f, double value)
{
    char text[96];
    if (!std::isfinite(value)) std::snprintf(text, sizeof text, "a non-finite %s", f.name);
    else if (f.check == FieldCheck::positive && !(value > 0.0)) std::snprintf(text, sizeof text, "%s = %.9g, not > 0", f.name, value);
    else if (f.check == FieldCheck::non_negative && !(value >= 0.0)) std::snprintf(text, sizeof text, "%s = %.9g, not >= 0", f.name, value);
    else return "";
    return text;
}

/// The values read by this rank (its slabs pb, cb of the id order; `wall_histories` the slab's
/// rows of the wall histories): particle ids strictly ascending across all ranks, finite vectors,
/// physical sizes, canonical contacts in ascending order, sane histories. The first problem of
/// this rank goes to `status`. Collective.
void check_values(const CheckpointState& state, const HistoryColumns& wall_histories, const RowBlock& pb, const RowBlock& cb,
                  MPI_Comm comm, h5::H5Status& status)
{
    const auto walls = static_cast<std::size_t>(state.walls);
    const CheckpointParticles& s = state.particles;
    const std::size_t n = s.size(), m = state.contacts.size();
    const auto particle = [&](std::size_t i) { return "particle " + std::to_string(s.gid[i]) + " (row " + std::to_string(i + pb.offset) + ")"; };
    for (std::size_t i = 0; i < n && status.ok(); ++i) {
        if (i > 0 && !(s.gid[i - 1] < s.gid[i])) status.fail("particle ids are not strictly ascending at row " + std::to_string(i + pb.offset));
        s.for_each_field(in_checkpoint, [&](const FieldInfo& f, const auto& column) {
            if (!status.ok()) return;
            if (const std::string bad = bad_value(f, column[i]); !bad.empty()) status.fail(particle(i) + " has " + bad);
        });
        for (std::size_t w = 0; w < walls && status.ok(); ++w)
            if (const std::string bad = bad_history(wall_histories.get(i * walls + w)); !bad.empty())
                status.fail(particle(i) + " has " + bad + " with wall " + std::to_string(w));
    }
    for (std::size_t k = 0; k < m && status.ok(); ++k) {
        const ContactRecord& c = state.contacts[k];
        const std::string contact = "contact " + std::to_string(k + cb.offset) + " (particles " + std::to_string(c.first) + ", " +
                                    std::to_string(c.second) + ")";
        if (!(c.first < c.second)) status.fail(contact + " is not in canonical order (lower id first)");
        else if (k > 0 && !(std::pair(state.contacts[k - 1].first, state.contacts[k - 1].second) < std::pair(c.first, c.second)))
            status.fail(contact + " is not in ascending order (or repeats the one before)");
        else if (const std::string bad = bad_history(c.history); !bad.empty()) status.fail(contact + " has " + bad);
    }
    for (std::size_t k = 0; k < state.mesh_contacts.size() && status.ok(); ++k) {
        const MeshContactRecord& c = state.mesh_contacts[k];
        if (c.mesh >= static_cast<std::uint32_t>(state.meshes))
            status.fail("mesh contact of particle " + std::to_string(c.particle) + " names mesh " + std::to_string(c.mesh) +
                        " of " + std::to_string(state.meshes));
        else if (const std::string bad = bad_history(c.history); !bad.empty())
            status.fail("mesh contact of particle " + std::to_string(c.particle) + " has " + bad);
    }
    // the order across the slabs: the last key of each rank's slab below the first of the next non-empty one
    const auto ranks = static_cast<std::size_t>(parallel::size(comm)), me = static_cast<std::size_t>(parallel::rank(comm));
    constexpr std::size_t k_slot = 8;  // per rank: has rows, first id, last id; has contacts, first pair, last pair
    std::vector<unsigned long long> keys(k_slot * ranks, 0);
    unsigned long long* mine = &keys[k_slot * me];
    if (n > 0) mine[0] = 1, mine[1] = s.gid.front(), mine[2] = s.gid.back();
    if (m > 0) {
        mine[3] = 1;
        mine[4] = state.contacts.front().first, mine[5] = state.contacts.front().second;
        mine[6] = state.contacts.back().first, mine[7] = state.contacts.back().second;
    }
    parallel::allreduce(keys, parallel::Op::Max, comm);  // each slot is set by one rank only
    for (std::size_t r = me + 1; r < ranks && n > 0; ++r)
        if (const unsigned long long* next = &keys[k_slot * r]; next[0] == 1) {
            if (!(s.gid.back() < next[1]) && status.ok())
                status.fail("particle ids are not strictly ascending at row " + std::to_string(pb.offset + n));
            break;
        }
    for (std::size_t r = me + 1; r < ranks && m > 0; ++r)
        if (const unsigned long long* next = &keys[k_slot * r]; next[3] == 1) {
            if (!(std::pair<unsigned long long, unsigned long long>(mine[6], mine[7]) < std::pair(next[4], next[5])) && status.ok())
                status.fail("contacts are not in ascending order at row " + std::to_string(cb.offset + m));
            break;
        }
}

std::string replace_all(std::string text, const std::string& from, const std::string& to)
{
    if (from.empty()) return text;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// write
// ---------------------------------------------------------------------------------------------

CheckpointState detached(CheckpointState state)
{
    if (state.live_contacts) {
        state.contacts.clear();
        for_each_contact(state, [&state](GlobalId a, GlobalId b, const ContactHistory& h) { state.contacts.push_back({a, b, h}); });
        state.live_contacts = nullptr;
        state.live_list = nullptr;
    }
    if (state.live_particles) {
        state.particles = *state.live_particles;
        state.particles.clear_ghosts();
        state.live_particles = nullptr;
    }
    return state;
}

void write_checkpoint(const std::string& path, const CheckpointState& state, MPI_Comm comm)
{
    if (state.walls < 0)
        throw std::invalid_argument("write_checkpoint: walls = " + std::to_string(state.walls) + " is out of range");
    const auto walls = static_cast<std::size_t>(state.walls);
    const ParticleStore& particles = state.live_particles ? *state.live_particles : state.particles;
    const std::size_t owned = particles.num_owned();
    const KeyOrder p = id_order(particles, comm);
    std::vector<OrderKey> keys;
    for_each_contact(state, [&keys](GlobalId a, GlobalId b, const ContactHistory&) { keys.push_back({a, b}); });
    const std::size_t n_contacts = keys.size();
    const KeyOrder c(keys, comm);
    std::optional<KeyOrder> mc;  // only with meshes (the same on every rank): no collective otherwise
    if (state.meshes > 0) {
        keys.resize(state.mesh_contacts.size());
        for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = {state.mesh_contacts[k].particle, state.mesh_contacts[k].index};
        mc.emplace(keys, comm);
    }
    std::vector<OrderKey>().swap(keys);
    const RowBlock& pb = p.block();
    const RowBlock& cb = c.block();
    const RowBlock mb = mc ? mc->block() : RowBlock{};

    const std::string tmp = path + ".tmp";
    const std::string context = "checkpoint '" + path + "'";
    h5::H5Status status;
    const std::uint64_t size_bound =
        pb.total * (sizeof(std::uint64_t) + ParticleStore::bytes_per_particle(in_checkpoint) + walls * sizeof(WallHistory)) +
        cb.total * (2 * sizeof(std::uint64_t) + sizeof(PlainHistory)) + mb.total * (4 * sizeof(std::uint64_t) + sizeof(PlainHistory)) +
        (state.map_sums.size() + state.angle_series.size()) * sizeof(double) + state.case_text.size() +
        state.case_dir.size() + join_lines(state.overrides).size() + join_lines(state.run_commits).size() +
        k_hdf5_metadata_allowance;
    h5::Handle file = h5::create_parallel_file(tmp, size_bound, comm, status);
    status.agree(comm, context);
    const hid_t root = file.get();
    h5::write_attribute(root, "creator", std::string("wetdem"), status);
    h5::write_attribute(root, "kind", std::string("checkpoint"), status);
    h5::write_attribute(root, "format_version", k_checkpoint_format_version, status);
    h5::write_provenance_attributes(root, status);
    h5::write_attribute(root, "run_commits", join_lines(state.run_commits), status);
    h5::write_attribute(root, "step", state.step, status);
    h5::write_attribute(root, "time", state.time, status);
    h5::write_attribute(root, "dt", state.dt, status);
    h5::write_attribute(root, "liquid_initial", state.liquid_initial, status);
    h5::write_attribute(root, "wall_angle", state.wall_angle, status);
    h5::write_attribute(root, "wall_angular_velocity",
                        std::vector<double>{state.wall_angular_velocity[0], state.wall_angular_velocity[1],
                                            state.wall_angular_velocity[2]},
                        status);
    h5::write_attribute(root, "case_text", state.case_text, status);
    h5::write_attribute(root, "case_dir", state.case_dir, status);
    h5::write_attribute(root, "case_overrides", join_lines(state.overrides), status);
    h5::write_attribute(root, "particles", static_cast<std::uint64_t>(pb.total), status);
    h5::write_attribute(root, "contacts", static_cast<std::uint64_t>(cb.total), status);
    h5::write_attribute(root, "ranks", static_cast<std::int64_t>(parallel::size(comm)), status);
    h5::write_attribute(root, "walls", static_cast<std::int64_t>(walls), status);
    h5::write_attribute(root, "random_state", std::string(k_random_state), status);
    h5::write_attribute(root, "units", std::string(k_units), status);
    h5::write_attribute(root, "migrations", state.migrations, status);
    h5::write_attribute(root, "rebalance_migrations", state.rebalance_migrations, status);
    h5::write_attribute(root, "audits_passed", state.audits_passed, status);
    h5::write_attribute(root, "initial_particles", state.initial_particles, status);
    h5::write_attribute(root, "initial_id_checksum", state.initial_id_checksum, status);
    {
        h5::Handle g = h5::create_group(root, "particles", status);
        particles.for_each_field(in_checkpoint, [&](const FieldInfo& f, const auto& column) {
            if ((f.policies & with_species_only) != 0 && !state.with_species) return;
            write_ordered_field(g.get(), f, column, owned, p, comm, status);
        });
        write_wall_histories(g.get(), particles, state.wall_contacts, walls, p, comm, status);
    }
    write_keyed_histories(
        root, "contacts", c, 2,
        [&] {
            std::vector<std::uint64_t> ids;
            ids.reserve(2 * n_contacts);
            for_each_contact(state, [&ids](GlobalId a, GlobalId b, const ContactHistory&) { ids.insert(ids.end(), {a, b}); });
            return c.apply(ids, 2);
        },
        n_contacts,
        [&](auto&& fn) {
            std::size_t k = 0;
            for_each_contact(state, [&](GlobalId, GlobalId, const ContactHistory& h) { fn(k++, h); });
        },
        "", comm, status);
    if (mc) {
        h5::write_attribute(root, "meshes", static_cast<std::int64_t>(state.meshes), status);
        h5::write_attribute(root, "mesh_contacts", static_cast<std::uint64_t>(mb.total), status);
        const std::vector<MeshContactRecord>& records = state.mesh_contacts;
        write_keyed_histories(
            root, "mesh_contacts", *mc, 4,
            [&] {
                std::vector<std::uint64_t> ids(4 * records.size());
                for (std::size_t k = 0; k < records.size(); ++k) {
                    ids[4 * k] = records[k].particle;
                    ids[4 * k + 1] = records[k].index;
                    ids[4 * k + 2] = records[k].mesh;
                    ids[4 * k + 3] = records[k].triangle;
                }
                return mc->apply(ids, 4);
            },
            records.size(),
            [&](auto&& fn) {
                for (std::size_t k = 0; k < records.size(); ++k) fn(k, records[k].history);
            },
            "particle id, slot index, mesh, triangle", comm, status);
    }
    {
        h5::Handle g = h5::create_group(root, "observables", status);
        if (!state.map_sums.empty()) {
            h5::write_attribute(g.get(), "samples", state.map_samples, status);
            h5::write_rows(g.get(), "map_sums", rows_on_root(state.map_sums.size(), comm), {}, state.map_sums.data(), "", comm,
                           status);
        }
        h5::write_rows(g.get(), "angle_of_repose", rows_on_root(state.angle_series.size() / 2, comm), {2},
                       state.angle_series.data(), "s, deg", comm, status);
    }
    status.check(file.close(), "closing the file");
    std::string error;
    if (status.any_failed(comm, error)) {
        // a half-written file is no checkpoint: take it away (it may fill the disk)
        if (parallel::rank(comm) == 0) std::remove(tmp.c_str());
        throw OutputError(context + ": " + error);
    }
    // on the disk before it takes the checkpoint's name, so that a crash of the machine right
    // after the rename cannot leave a checkpoint_*.h5 with missing blocks
    if (parallel::rank(comm) == 0) {
        const int fd = ::open(tmp.c_str(), O_RDONLY);
        if (fd < 0 || ::fsync(fd) != 0) error = "cannot flush '" + tmp + "' to the disk: " + std::strerror(errno);
        if (fd >= 0) ::close(fd);
        if (error.empty() && std::rename(tmp.c_str(), path.c_str()) != 0)
            error = "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
    }
    broadcast_root_error(comm, error);
}

// ---------------------------------------------------------------------------------------------
// read
// ---------------------------------------------------------------------------------------------

CheckpointState read_checkpoint(const std::string& path, MPI_Comm comm)
{
    const std::string context = "checkpoint '" + path + "'";
    std::string verdict = parallel::rank(comm) == 0 ? validate(path) : std::string();
    parallel::broadcast(verdict, 0, comm);
    if (!verdict.empty()) throw CaseError(context + ": " + verdict);

    h5::H5Status status;
    h5::Handle file = h5::open_parallel_file(path, comm, status);
    status.agree_input(comm, context);
    const hid_t root = file.get();

    CheckpointState state;
    state.step = h5::read_int_attribute(root, "step").value_or(0);
    state.written_by_ranks = h5::read_int_attribute(root, "ranks").value_or(0);
    state.walls = static_cast<int>(h5::read_int_attribute(root, "walls").value_or(0));
    state.time = h5::read_double_attribute(root, "time").value_or(0.0);
    state.dt = h5::read_double_attribute(root, "dt").value_or(0.0);
    state.liquid_initial = h5::read_double_attribute(root, "liquid_initial").value_or(0.0);
    state.wall_angle = h5::read_double_attribute(root, "wall_angle").value_or(0.0);
    state.case_text = h5::read_string_attribute(root, "case_text").value_or("");
    state.case_dir = h5::read_string_attribute(root, "case_dir").value_or("");
    state.overrides = split_lines(h5::read_string_attribute(root, "case_overrides").value_or(""));
    state.run_commits = split_lines(h5::read_string_attribute(root, "run_commits").value_or(""));  // optional
    state.total_particles = h5::read_uint_attribute(root, "particles").value_or(0);
    state.total_contacts = h5::read_uint_attribute(root, "contacts").value_or(0);
    state.migrations = h5::read_int_attribute(root, "migrations").value_or(0);  // these five: optional
    state.rebalance_migrations = h5::read_int_attribute(root, "rebalance_migrations").value_or(0);
    state.audits_passed = h5::read_int_attribute(root, "audits_passed").value_or(0);
    state.initial_particles = h5::read_int_attribute(root, "initial_particles").value_or(0);
    state.initial_id_checksum = h5::read_uint_attribute(root, "initial_id_checksum").value_or(0);

    const RowBlock pb = h5::even_rows(state.total_particles, comm);
    const RowBlock cb = h5::even_rows(state.total_contacts, comm);
    const auto n = static_cast<std::size_t>(pb.count);
    const auto m = static_cast<std::size_t>(cb.count);
    CheckpointParticles& s = state.particles;
    s.resize_owned(n);
    const auto walls = static_cast<std::size_t>(state.walls);
    HistoryColumns wall_histories;  // dense, the slab's rows: checked, then only the engaged ones kept
    {
        h5::Handle g = h5::open_group(root, "particles", status);
        s.for_each_field(in_checkpoint, [&](const FieldInfo& f, auto& column) {
            if ((f.policies & with_species_only) != 0) {
                state.with_species = h5::exists(g.get(), f.name);
                if (!state.with_species) return;  // zeros: species 0
            }
            read_field(g.get(), f, column, pb, comm, status);
        });
        wall_histories = read_wall_histories(g.get(), pb, walls, comm, status);
    }
    {
        std::vector<std::uint64_t> ids;
        const HistoryColumns hist = read_keyed_histories(root, "contacts", cb, 2, ids, comm, status);
        state.contacts.resize(m);
        for (std::size_t k = 0; k < m; ++k) state.contacts[k] = {ids[2 * k], ids[2 * k + 1], hist.get(k)};
    }
    state.meshes = static_cast<int>(h5::read_int_attribute(root, "meshes").value_or(0));  // only with meshes
    if (state.meshes > 0) {
        state.total_mesh_contacts = h5::read_uint_attribute(root, "mesh_contacts").value_or(0);
        const RowBlock mb = h5::even_rows(state.total_mesh_contacts, comm);
        const auto k = static_cast<std::size_t>(mb.count);
        std::vector<std::uint64_t> ids;
        const HistoryColumns hist = read_keyed_histories(root, "mesh_contacts", mb, 4, ids, comm, status);
        state.mesh_contacts.resize(k);
        for (std::size_t j = 0; j < k; ++j)
            state.mesh_contacts[j] = {ids[4 * j], static_cast<std::uint32_t>(ids[4 * j + 1]), static_cast<std::uint32_t>(ids[4 * j + 2]),
                                      static_cast<std::uint32_t>(ids[4 * j + 3]), hist.get(j)};
    }
    if (h5::exists(root, "observables")) {
        h5::Handle g = h5::open_group(root, "observables", status);
        if (h5::exists(g.get(), "map_sums")) {
            const std::vector<hsize_t> shape = h5::dataset_shape(g.get(), "map_sums");
            state.map_samples = h5::read_int_attribute(g.get(), "samples").value_or(0);
            const std::uint64_t k = shape.size() == 1 ? shape[0] : 0;
            state.map_sums.assign(k, 0);
            h5::read_rows(g.get(), "map_sums", rows_on_root(k, comm), {}, state.map_sums.data(), comm, status);
        }
        if (h5::exists(g.get(), "angle_of_repose")) {
            const std::vector<hsize_t> shape = h5::dataset_shape(g.get(), "angle_of_repose");
            const std::uint64_t rows = shape.size() == 2 ? shape[0] : 0;
            state.angle_series.assign(2 * rows, 0.0);
            const RowBlock block = rows_on_root(rows, comm);
            h5::read_rows(g.get(), "angle_of_repose", block, {2}, state.angle_series.data(), comm, status);
            state.angle_series.resize(2 * block.count);
        }
    }
    status.check(file.close(), "closing the file");

    check_values(state, wall_histories, pb, cb, comm, status);  // collective: on every rank, whatever its status
    status.agree_input(comm, context);
    state.wall_contacts = engaged_wall_histories(s.gid, wall_histories, walls);
    if (!(state.dt > 0.0 && std::isfinite(state.dt))) throw CaseError(context + ": time step dt must be a finite number > 0");
    if (state.step < 0) throw CaseError(context + ": attribute 'step' is negative (" + std::to_string(state.step) + ")");
    if (!(std::isfinite(state.liquid_initial) && state.liquid_initial >= 0.0))
        throw CaseError(context + ": attribute 'liquid_initial' must be a finite number >= 0");
    if (!std::isfinite(state.wall_angle)) throw CaseError(context + ": attribute 'wall_angle' is not finite");
    if (state.map_samples < 0 || state.map_samples > state.step + 1)
        throw CaseError(context + ": attribute 'observables/samples' = " + std::to_string(state.map_samples) +
                        " is not in [0, step + 1]");
    return state;
}

// ---------------------------------------------------------------------------------------------
// the case of a checkpoint
// ---------------------------------------------------------------------------------------------

const std::vector<std::string>& restart_safe_keys()
{
    static const std::vector<std::string> keys{
        "time.end_time",
        "time.output_interval",         // series rows (and the snapshot / map sampling interval left at its default)
        "output.progress_interval",
        "output.snapshot_interval",     // a snapshot of another interval replaces its XDMF entry (io/snapshot.hpp)
        "output.checkpoint_interval",
        "observables.map_interval",     // the maps are means over their samples, whatever their spacing
        "observables.angle_window",     // every angle row travels in the checkpoint; the window is applied at the end
        "parallel.audit_interval",
        "parallel.rebalance_threshold",  // the state is the same on any decomposition
        "parallel.force_rebalance_step",
    };
    return keys;
}

SimulationSpec case_from_checkpoint(const CheckpointState& state, const std::string& path,
                                    const std::vector<std::string>& extra_overrides)
{
    // load_case() reads files: give it the case text in a file of this process alone
    std::random_device entropy;
    const fs::path tmp = fs::temp_directory_path() /
                         ("wetdem-restart-case-" + std::to_string(::getpid()) + "-" + std::to_string(entropy()) + ".toml");
    {
        std::ofstream out(tmp, std::ios::binary);
        out << state.case_text;
        out.flush();
        if (!out) throw CaseError("checkpoint '" + path + "': cannot write its case text to '" + tmp.string() + "'");
    }
    std::vector<std::string> overrides = state.overrides;
    overrides.insert(overrides.end(), extra_overrides.begin(), extra_overrides.end());
    // the particles come from the checkpoint: an initial CSV file need not exist any more
    overrides.emplace_back("init.source=lattice");
    SimulationSpec spec;
    try {
        spec = load_case(tmp.string(), overrides);
    } catch (const CaseError& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw CaseError(replace_all(e.what(), tmp.string(), "checkpoint '" + path + "' (its case text)"));
    }
    std::error_code ec;
    fs::remove(tmp, ec);
    // each override is a valid key and value (load_case): is it one that may change now?
    const std::vector<std::string>& safe = restart_safe_keys();
    for (const std::string& o : extra_overrides) {
        const std::string key = override_key(o);
        if (std::find(safe.begin(), safe.end(), key) != safe.end()) continue;
        std::string list;
        for (const std::string& k : safe) list += (list.empty() ? "" : ", ") + k;
        throw CaseError("--restart " + path + ": --set " + key + " cannot change at a restart: the saved state was made "
                        "with the checkpoint's value (keys that can change: " + list + ")");
    }
    spec.case_text = state.case_text;
    for (const std::string& o : extra_overrides) {
        std::string one = o;
        std::replace(one.begin(), one.end(), '\n', ' ');
        spec.case_text += "# --set " + one + "\n";
    }
    spec.case_dir = state.case_dir;
    return spec;
}

// ---------------------------------------------------------------------------------------------
// rotation
// ---------------------------------------------------------------------------------------------

CheckpointSeries::CheckpointSeries(MPI_Comm comm, std::string dir, int keep, std::int64_t resume_step)
    : comm_(comm), dir_(std::move(dir)), keep_(std::max(keep, 1))
{
    if (resume_step < 0 || parallel::rank(comm_) != 0) return;
    std::vector<std::pair<long long, std::string>> found;
    const std::regex pattern("checkpoint_([0-9]+)\\.h5");
    std::error_code ec;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
        std::smatch match;
        const std::string name = it->path().filename().string();
        if (!std::regex_match(name, match, pattern)) continue;
        const long long step = std::stoll(match[1].str());
        if (step <= resume_step) found.emplace_back(step, it->path().string());
    }
    std::sort(found.begin(), found.end());
    for (const auto& f : found) written_.push_back(f.second);
}

std::string CheckpointSeries::file_name(std::int64_t step)
{
    char name[48];
    std::snprintf(name, sizeof name, "checkpoint_%010lld.h5", static_cast<long long>(step));
    return name;
}

std::string CheckpointSeries::write(const CheckpointState& state)
{
    const std::string path = dir_ + "/" + file_name(state.step);
    write_checkpoint(path, state, comm_);
    if (parallel::rank(comm_) == 0) {
        written_.erase(std::remove(written_.begin(), written_.end(), path), written_.end());
        written_.push_back(path);
        while (written_.size() > static_cast<std::size_t>(keep_)) {
            std::error_code ec;
            fs::remove(written_.front(), ec);  // the newer ones are complete: losing this one is safe
            written_.erase(written_.begin());
        }
    }
    return path;
}

}  // namespace wetdem::io
