#pragma once
// Reading initial particles from a CSV file (init.source = "csv", or a restart from final.csv).
//
// The first line is a header; it must name the columns id,x,y,z,vx,vy,vz,wx,wy,wz,radius in any
// order, may add a `film` column (liquid film volume, m^3) and may add other columns, which are
// ignored. Blank lines and lines starting with '#' are skipped. Units: SI.
#include "core/vec3.hpp"
#include "io/errors.hpp"

#include <string>
#include <vector>

namespace wetdem::io {

struct ParticleRecord {
    GlobalId id = 0;
    Vec3 x = Vec3::Zero();      ///< position, m
    Vec3 v = Vec3::Zero();      ///< velocity, m/s
    Vec3 omega = Vec3::Zero();  ///< angular velocity, rad/s
    double radius = 0.0;        ///< m, > 0
    double film = 0.0;          ///< liquid film volume, m^3 (0 when the file has no film column)
    bool has_film = false;      ///< the file has a film column
};

/// Reads every particle, in file order. Numbers are read exactly (a value written with 17
/// significant digits reads back bit for bit).
/// \throws CaseError, one line naming the file, line and column: file not readable, missing or
/// duplicate header column, wrong number of fields, a field that is not a finite number, a
/// negative or non-integer id, a duplicate id, radius <= 0, film < 0.
std::vector<ParticleRecord> read_particle_csv(const std::string& path);

}  // namespace wetdem::io
