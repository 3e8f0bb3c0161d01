#pragma once
// Reading initial particles from a CSV file (init.source = "csv", or a restart from final.csv).
//
// The first line is a header; it must name the columns id,x,y,z,vx,vy,vz,wx,wy,wz,radius in any
// order, may add a `film` column (liquid film volume, m^3) and a `liquid` column (all the liquid
// of the particle, film and bridge shares, as final.csv writes it, m^3), and may add other
// columns, which are ignored. With a `liquid` column that is the particle's starting film (the
// `film` column is then ignored), so that a run continued from a final.csv keeps the liquid that
// sat in bridges; older final.csv files (film only) read as before. Blank lines and lines
// starting with '#' are skipped. A file without particles is refused. Units: SI.
#include "core/vec3.hpp"
#include "io/errors.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

struct ParticleRecord {
    GlobalId id = 0;
    Vec3 x = Vec3::Zero();      ///< position, m
    Vec3 v = Vec3::Zero();      ///< velocity, m/s
    Vec3 omega = Vec3::Zero();  ///< angular velocity, rad/s
    double radius = 0.0;        ///< m, > 0
    double film = 0.0;          ///< starting film volume, m^3: the liquid column, else the film column, else 0
    bool has_film = false;      ///< the file has a film or a liquid column
    std::uint8_t species = 0;   ///< index of the particle's [[species]] table: the `species` column, else 0
};

/// Reads every particle, in file order. Numbers are read exactly (a value written with 17
/// significant digits reads back bit for bit).
/// \throws CaseError, one line naming the file, line and column: file not readable, missing or
/// duplicate header column, wrong number of fields, a field that is not a finite number, a
/// negative or non-integer id, a duplicate id, radius <= 0, film or liquid < 0, no particle rows.
std::vector<ParticleRecord> read_particle_csv(const std::string& path);

}  // namespace wetdem::io
