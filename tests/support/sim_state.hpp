#pragma once
// Test support: the whole state of a run gathered on rank 0, ordered by id, so runs on
// different numbers of ranks can be compared with ==.
#include "drivers/simulation.hpp"
#include "io/case_spec.hpp"

#include <mpi.h>

#include <vector>

namespace wetdem::testing {

struct ParticleState {
    GlobalId gid;
    Vec3 x, v, omega;
    double film;
    WallHistorySet walls;
};

struct ContactState {
    GlobalId first, second;
    ContactHistory history;
};

struct RunState {
    std::vector<ParticleState> particles;  ///< sorted by gid (rank 0 only)
    std::vector<ContactState> contacts;    ///< live contacts of owned particles, each once, sorted (rank 0 only)
};

/// Collective over sim.comm(); the result is filled on rank 0 of that communicator.
RunState gather_state(const drivers::Simulation& sim);

/// Index of the first particle whose state differs in any bit, or -1; also -1 for contacts.
long first_particle_difference(const RunState& a, const RunState& b);
long first_contact_difference(const RunState& a, const RunState& b);

/// Runs `steps` steps on `comm` and returns the gathered state (tests of decomposition invariance).
RunState run_and_gather(const io::SimulationSpec& spec, MPI_Comm comm, long steps, long rebalance_at_step = -1);

/// A closed (or partly periodic) box of glass beads of the paper's material on a lattice:
/// n_target particles, lattice filled bottom-up.
io::SimulationSpec glass_box_spec(long n_target, Vec3 box_size, std::array<bool, 3> periodic);

}  // namespace wetdem::testing
