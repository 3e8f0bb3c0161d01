#include "io/maps_file.hpp"

#include "io/hdf5_common.hpp"
#include "io/root_status.hpp"
#include "parallel/comm.hpp"

namespace wetdem::io {

namespace {

void write_vector(hid_t group, const std::string& name, const std::vector<double>& values, const std::string& units,
                  h5::H5Status& status)
{
    const h5::RowBlock rows{0, values.size(), values.size()};
    h5::write_rows(group, name, rows, {}, values.data(), units, MPI_COMM_NULL, status);
}

std::string write_on_root(const std::string& path, const MapsFile& maps)
{
    h5::H5Status status;
    h5::Handle file = h5::create_serial_file(path, status);
    if (!status.ok()) return status.error();
    h5::Handle g = h5::create_group(file.get(), "maps", status);
    h5::write_attribute(g.get(), "creator", std::string("wetdem"), status);
    h5::write_attribute(g.get(), "kind", std::string("maps"), status);
    h5::write_provenance_attributes(g.get(), status);
    h5::write_attribute(g.get(), "window_start", maps.window_start, status);
    h5::write_attribute(g.get(), "window_end", maps.window_end, status);
    h5::write_attribute(g.get(), "samples", maps.samples, status);
    h5::write_attribute(g.get(), "bin", maps.bin, status);
    h5::write_attribute(g.get(), "drum_radius", maps.drum_radius, status);
    h5::write_attribute(g.get(), "angle_of_repose_deg", maps.angle_of_repose_deg, status);
    if (!maps.species_names.empty()) {
        std::string names;
        for (const std::string& n : maps.species_names) names += n + "\n";
        h5::write_attribute(g.get(), "species", names, status);
    }
    const auto nz = static_cast<std::uint64_t>(maps.nz);
    for (const MapField& f : maps.fields) {
        if (f.values.size() != nz * static_cast<std::uint64_t>(maps.nx)) {
            status.fail("map '" + f.name + "' has the wrong size");
            break;
        }
        h5::write_rows(g.get(), f.name, h5::RowBlock{0, nz, nz}, {static_cast<hsize_t>(maps.nx)}, f.values.data(), f.units,
                       MPI_COMM_NULL, status);
    }
    write_vector(g.get(), "x", maps.x, "m", status);
    write_vector(g.get(), "z", maps.z, "m", status);
    write_vector(g.get(), "surface_x", maps.surface_x, "m", status);
    write_vector(g.get(), "surface_z", maps.surface_z, "m", status);
    g.close();
    status.check(file.close(), "closing the file");
    return status.ok() ? std::string() : status.error();
}

}  // namespace

void write_maps_file(MPI_Comm comm, const std::string& path, const MapsFile& maps)
{
    std::string error;
    if (parallel::rank(comm) == 0) {
        error = write_on_root(path, maps);
        if (!error.empty()) error = "maps '" + path + "': " + error;
    }
    broadcast_root_error(comm, error);
}

}  // namespace wetdem::io
