#pragma once
// The final state of a run as one CSV file, readable again by read_particle_csv().
#include "core/particle_store.hpp"

#include <mpi.h>

#include <string>

namespace wetdem::io {

/// Header of the file write_final_csv() writes.
inline constexpr const char* k_final_csv_header = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film";

/// Gathers the owned particles of every rank to rank 0, which writes them sorted by id, every value
/// with 17 significant digits (so that reading the file back gives the same doubles, bit for bit).
/// The file is written as `path`.tmp and renamed, so a partly written file never has the final name.
/// \pre collective over comm; ghosts, if any, are ignored.
/// \post on return (on every rank) the complete file exists under `path`.
/// \throws OutputError on every rank when rank 0 cannot write the file.
void write_final_csv(const ParticleStore& store, MPI_Comm comm, const std::string& path);

}  // namespace wetdem::io
