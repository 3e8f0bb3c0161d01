#pragma once
// The final state of a run as one CSV file, readable again by read_particle_csv().
#include "core/particle_store.hpp"

#include <mpi.h>

#include <string>
#include <vector>

namespace wetdem::io {

/// Header of the file write_final_csv() writes: the csv columns of the fields of
/// core/particle_fields.hpp, in their order, then `liquid`. `film` is the particle's film alone; `liquid` is
/// all of its liquid: film + its own share of each bridge + its wall bridges (the particle's
/// liquid of DESIGN.md §3, physics::ParticleLiquid::own). Summed over the file, `liquid` is the
/// run's total liquid; read_particle_csv() puts it back as film, so that a run started from the
/// file begins with every drop (its bridges form again at the first step, from the films).
/// `species` (the particle's species index) only with_species (a case with [[species]] tables).
[[nodiscard]] std::string final_csv_header(bool with_species = false);

/// Writes the owned particles of every rank sorted by id, every value with 17 significant digits
/// (so that reading the file back gives the same doubles, bit for bit). Nothing is gathered on one
/// rank: each rank gets its piece of the id order (io/snapshot_order.hpp) and the ranks append
/// their pieces in rank order, so a rank holds O(N / P) rows and there is no limit on N.
/// `liquid` holds the `liquid` column of each owned particle, in store order (empty: the films,
/// as in a dry run, where both are 0).
/// The file is written as `path`.tmp and renamed, so a partly written file never has the final name.
/// \pre collective over comm; ghosts, if any, are ignored.
/// \post on return (on every rank) the complete file exists under `path`.
/// \throws OutputError on every rank when a rank cannot write its piece (the first such error in
/// rank order) or the file cannot be renamed.
void write_final_csv(const ParticleStore& store, const std::vector<double>& liquid, MPI_Comm comm,
                     const std::string& path, bool with_species = false);

}  // namespace wetdem::io
