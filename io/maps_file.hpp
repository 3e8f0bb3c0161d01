#pragma once
// maps.h5: the window-averaged cross-section maps of a drum run (drivers/observer.hpp), written
// by rank 0. Layout (SI units; every dataset has a "units" attribute):
//   /maps                   attributes: creator = "wetdem", kind = "maps", window_start,
//                           window_end (s), samples, bin (m), drum_radius (m),
//                           angle_of_repose_deg (of the averaged solid-fraction map),
//                           wetdem_version, git_commit (provenance, core/build_info.hpp)
//   /maps/<field>  (nz, nx) float64, one per field (physics/cross_section_maps.hpp), NaN where a
//                           bin held no particle
//   /maps/x (nx), /maps/z (nz)          bin centres, m
//   /maps/surface_x, /maps/surface_z    free-surface points of the averaged bed, m
//   /maps/solid_fraction_species_<k>    (nz, nx), species k's part of solid_fraction, and the
//                           attribute species (names, one a line): only with [[species]] tables
#include "io/errors.hpp"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

struct MapField {
    std::string name, units;
    std::vector<double> values;  ///< nz x nx, row-major
};

struct MapsFile {
    int nx = 0, nz = 0;
    std::vector<double> x, z;                    ///< bin centres, m
    std::vector<MapField> fields;
    std::vector<double> surface_x, surface_z;    ///< m
    double window_start = 0.0, window_end = 0.0; ///< s
    std::int64_t samples = 0;
    double bin = 0.0, drum_radius = 0.0;         ///< m
    double angle_of_repose_deg = 0.0;
    /// With several species: their names, in index order; field solid_fraction_species_<k> is
    /// species k's solid fraction (attribute "species" of /maps, one name a line).
    std::vector<std::string> species_names;
};

/// Rank 0 writes `maps` to `path`. Collective. \throws OutputError on every rank.
void write_maps_file(MPI_Comm comm, const std::string& path, const MapsFile& maps);

}  // namespace wetdem::io
