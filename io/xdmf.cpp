// XDMF 3 text of a snapshot series and its atomic rewrite (see xdmf.hpp), and the scan of the
// snapshots already present in an output directory (after a restart).
#include "io/xdmf.hpp"

#include "io/hdf5_common.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>

namespace wetdem::io {

namespace {

struct FieldEntry {
    const char* name;      ///< attribute name shown in ParaView
    const char* dataset;   ///< dataset under /particles
    const char* type;      ///< XDMF AttributeType
    int components;
    const char* number;    ///< XDMF NumberType
};

constexpr FieldEntry k_fields[] = {
    {"id", "id", "Scalar", 1, "Int"},
    {"velocity", "velocity", "Vector", 3, "Float"},
    {"angular_velocity", "angular_velocity", "Vector", 3, "Float"},
    {"force", "force", "Vector", 3, "Float"},
    {"radius", "radius", "Scalar", 1, "Float"},
    {"film", "film", "Scalar", 1, "Float"},
    {"liquid", "liquid", "Scalar", 1, "Float"},
    {"bridges", "bridges", "Scalar", 1, "Int"},
    {"flow_velocity", "flow_velocity", "Vector", 3, "Float"},
    {"flow_speed", "flow_speed", "Scalar", 1, "Float"},
    {"granular_temperature", "granular_temperature", "Scalar", 1, "Float"},
};

std::string dims(std::uint64_t n, int components)
{
    return components == 1 ? std::to_string(n) : std::to_string(n) + " " + std::to_string(components);
}

std::string data_item(const XdmfFrame& f, const char* dataset, int components, const char* number)
{
    return std::string("<DataItem Dimensions=\"") + dims(f.particles, components) + "\" NumberType=\"" + number +
           "\" Precision=\"8\" Format=\"HDF\">" + f.file + ":/particles/" + dataset + "</DataItem>";
}

std::string number_text(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace

std::string xdmf_text(const std::vector<XdmfFrame>& frames)
{
    std::string x;
    x += "<?xml version=\"1.0\" ?>\n";
    x += "<!-- wetdem snapshot series: open this file in ParaView (Xdmf3 reader); data in the .h5 files beside it -->\n";
    x += "<Xdmf Version=\"3.0\">\n";
    x += "  <Domain>\n";
    x += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfFrame& f : frames) {
        x += "      <Grid Name=\"step_" + std::to_string(f.step) + "\" GridType=\"Uniform\">\n";
        x += "        <Time Value=\"" + number_text(f.time) + "\"/>\n";
        x += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(f.particles) +
             "\" NodesPerElement=\"1\">\n";
        x += "          " + data_item(f, "vertex", 1, "Int") + "\n";
        x += "        </Topology>\n";
        x += "        <Geometry GeometryType=\"XYZ\">\n";
        x += "          " + data_item(f, "position", 3, "Float") + "\n";
        x += "        </Geometry>\n";
        for (const FieldEntry& e : k_fields) {
            x += std::string("        <Attribute Name=\"") + e.name + "\" AttributeType=\"" + e.type + "\" Center=\"Node\">\n";
            x += "          " + data_item(f, e.dataset, e.components, e.number) + "\n";
            x += "        </Attribute>\n";
        }
        x += "      </Grid>\n";
    }
    x += "    </Grid>\n";
    x += "  </Domain>\n";
    x += "</Xdmf>\n";
    return x;
}

std::string write_xdmf(const std::string& path, const std::vector<XdmfFrame>& frames)
{
    const std::string text = xdmf_text(frames);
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
        frames.push_back({name, *step, *time, *n});
    }
    std::sort(frames.begin(), frames.end(), [](const XdmfFrame& a, const XdmfFrame& b) { return a.step < b.step; });
    return frames;
}

}  // namespace wetdem::io
