// XDMF 3 text of a snapshot series and its atomic rewrite (see xdmf.hpp), and the scan of the
// snapshots already present in an output directory (after a restart). The attributes are the
// in_snapshot fields of the particle registry (core/particle_fields.hpp) and the derived values.
#include "io/xdmf.hpp"

#include "core/particle_store.hpp"
#include "io/hdf5_common.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <regex>
#include <type_traits>
#include <vector>

namespace wetdem::io {

namespace {

constexpr const char* k_geometry = "position";  ///< the in_snapshot field that places the points

struct FieldEntry {
    const char* name;      ///< attribute name shown in ParaView, and its dataset under /particles
    const char* type;      ///< XDMF AttributeType
    int components;
    const char* number;    ///< XDMF NumberType
    int precision = 8;     ///< bytes per number
    bool species_only = false;  ///< written by runs with [[species]] tables only (with_species_only)
};

/// The snapshot's values that are not store fields (io/snapshot.hpp, SnapshotDerived).
constexpr FieldEntry k_derived_fields[] = {
    {"liquid", "Scalar", 1, "Float"},
    {"bridges", "Scalar", 1, "Int"},
    {"flow_velocity", "Vector", 3, "Float"},
    {"flow_speed", "Scalar", 1, "Float"},
    {"granular_temperature", "Scalar", 1, "Float"},
};

/// The attribute of a store field, by its type: vectors, ids, numbers.
template <class T>
FieldEntry stored_field(const FieldInfo& f, const std::vector<T>&)
{
    const bool species_only = (f.policies & with_species_only) != 0;
    if constexpr (std::is_same_v<T, Vec3>) return {f.name, "Vector", 3, "Float", 8, species_only};
    else if constexpr (std::is_same_v<T, GlobalId>) return {f.name, "Scalar", 1, "Int", 8, species_only};
    else if constexpr (std::is_same_v<T, std::uint8_t>) return {f.name, "Scalar", 1, "UChar", 1, species_only};
    else return {f.name, "Scalar", 1, "Float", 8, species_only};
}

/// The attributes of every frame: the in_snapshot fields of the particle registry but the
/// geometry, in registry order, then the derived values.
std::vector<FieldEntry> attribute_fields()
{
    std::vector<FieldEntry> out;
    const ParticleStore no_particles;
    no_particles.for_each_field(in_snapshot, [&out](const FieldInfo& f, const auto& column) {
        if (std::strcmp(f.name, k_geometry) != 0) out.push_back(stored_field(f, column));
    });
    out.insert(out.end(), std::begin(k_derived_fields), std::end(k_derived_fields));
    return out;
}

std::string dims(std::uint64_t n, int components)
{
    return components == 1 ? std::to_string(n) : std::to_string(n) + " " + std::to_string(components);
}

std::string data_item(const std::string& file, const char* path, std::uint64_t rows, int components,
                      const char* number, int precision = 8)
{
    return std::string("<DataItem Dimensions=\"") + dims(rows, components) + "\" NumberType=\"" + number +
           "\" Precision=\"" + std::to_string(precision) + "\" Format=\"HDF\">" + file + ":" + path + "</DataItem>";
}

std::string data_item(const XdmfFrame& f, const char* dataset, int components, const char* number, int precision = 8)
{
    return data_item(f.file, (std::string("/particles/") + dataset).c_str(), f.particles, components, number,
                     precision);
}

std::string text_to_file(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (f == nullptr) return "cannot write '" + tmp + "': " + std::strerror(errno);
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::remove(tmp.c_str());
        return "cannot write '" + tmp + "': " + std::strerror(written ? errno : write_errno);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) return "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
    return "";
}

std::string number_text(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

/// An XDMF 3 document of one temporal collection `name` holding `grids` (the grids' text).
std::string temporal_document(const char* comment, const char* name, const std::string& grids)
{
    std::string x;
    x += "<?xml version=\"1.0\" ?>\n";
    x += std::string("<!-- ") + comment + " -->\n";
    x += "<Xdmf Version=\"3.0\">\n";
    x += "  <Domain>\n";
    x += std::string("    <Grid Name=\"") + name + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    x += grids;
    x += "    </Grid>\n";
    x += "  </Domain>\n";
    x += "</Xdmf>\n";
    return x;
}

/// One Attribute element around a DataItem.
std::string attribute(const char* name, const char* type, const char* center, const std::string& item)
{
    return std::string("        <Attribute Name=\"") + name + "\" AttributeType=\"" + type + "\" Center=\"" + center +
           "\">\n          " + item + "\n        </Attribute>\n";
}

/// One Uniform grid of a temporal collection: its time, topology (attributes text and
/// connectivity item), geometry item and attributes.
std::string uniform_grid(const std::string& name, double time, const std::string& topology,
                         const std::string& connectivity, const std::string& geometry, const std::string& attributes)
{
    std::string x;
    x += "      <Grid Name=\"" + name + "\" GridType=\"Uniform\">\n";
    x += "        <Time Value=\"" + number_text(time) + "\"/>\n";
    x += "        <Topology " + topology + ">\n";
    x += "          " + connectivity + "\n";
    x += "        </Topology>\n";
    x += "        <Geometry GeometryType=\"XYZ\">\n";
    x += "          " + geometry + "\n";
    x += "        </Geometry>\n";
    x += attributes;
    x += "      </Grid>\n";
    return x;
}

}  // namespace

std::string xdmf_text(const std::vector<XdmfFrame>& frames)
{
    const std::vector<FieldEntry> attributes = attribute_fields();
    std::string grids;
    for (const XdmfFrame& f : frames) {
        std::string fields;
        for (const FieldEntry& e : attributes)
            if (!e.species_only || f.species)
                fields += attribute(e.name, e.type, "Node", data_item(f, e.name, e.components, e.number, e.precision));
        grids += uniform_grid("step_" + std::to_string(f.step), f.time,
                              "TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(f.particles) +
                                  "\" NodesPerElement=\"1\"",
                              data_item(f, "vertex", 1, "Int"), data_item(f, k_geometry, 3, "Float"), fields);
    }
    return temporal_document("wetdem snapshot series: open this file in ParaView (Xdmf3 reader); data in the .h5 files beside it",
                             "particles", grids);
}

std::string walls_xdmf_text(const std::vector<XdmfFrame>& frames)
{
    std::string grids;
    for (const XdmfFrame& f : frames) {
        if (f.wall_triangles == 0) continue;
        const std::string vertices = data_item(f.file, "/walls/vertices", f.wall_vertices, 3, "Float");
        grids += uniform_grid("walls_" + std::to_string(f.step), f.time,
                              "TopologyType=\"Triangle\" NumberOfElements=\"" + std::to_string(f.wall_triangles) + "\"",
                              data_item(f.file, "/walls/triangles", f.wall_triangles, 3, "Int"), vertices,
                              attribute("wall", "Scalar", "Cell", data_item(f.file, "/walls/wall", f.wall_triangles, 1, "Int")) +
                                  attribute("position", "Vector", "Node", vertices));
    }
    return temporal_document("wetdem walls over time: open this file in ParaView (Xdmf3 reader) together with snapshots.xmf",
                             "walls", grids);
}

std::string write_xdmf(const std::string& path, const std::vector<XdmfFrame>& frames)
{
    return text_to_file(path, xdmf_text(frames));
}

std::string write_walls_xdmf(const std::string& path, const std::vector<XdmfFrame>& frames)
{
    return text_to_file(path, walls_xdmf_text(frames));
}

std::vector<XdmfFrame> scan_snapshot_frames(const std::string& dir, std::int64_t max_step)
{
    namespace fs = std::filesystem;
    std::vector<XdmfFrame> frames;
    std::error_code ec;
    const std::regex pattern("snapshot_[0-9]+\\.h5");
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!std::regex_match(name, pattern)) continue;
        h5::H5Status status;
        h5::Handle file = h5::open_serial_file(it->path().string(), false, status);
        if (!file.valid()) continue;
        const auto step = h5::read_int_attribute(file.get(), "step");
        const auto time = h5::read_double_attribute(file.get(), "time");
        const auto n = h5::read_uint_attribute(file.get(), "particles");
        const auto creator = h5::read_string_attribute(file.get(), "creator");
        if (!step || !time || !n || !creator || *creator != "wetdem" || *step > max_step) continue;
        // snapshots before format 3 have no wall grid
        const auto wall_vertices = h5::read_uint_attribute(file.get(), "wall_vertices");
        const auto wall_triangles = h5::read_uint_attribute(file.get(), "wall_triangles");
        frames.push_back({name, *step, *time, *n, h5::exists(file.get(), "particles/species"), wall_vertices.value_or(0),
                          wall_triangles.value_or(0)});
    }
    std::sort(frames.begin(), frames.end(), [](const XdmfFrame& a, const XdmfFrame& b) { return a.step < b.step; });
    return frames;
}

}  // namespace wetdem::io
