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
};

/// An engaged contact of a particle with a wall (every other one is clear).
struct WallContactState {
    GlobalId particle;
    std::uint32_t wall;
    ContactHistory history;
};

struct ContactState {
    GlobalId first, second;
    ContactHistory history;
};

struct RunState {
    std::vector<ParticleState> particles;  ///< sorted by gid (rank 0 only)
    std::vector<ContactState> contacts;    ///< live contacts of owned particles, each once, sorted (rank 0 only)
    std::vector<WallContactState> wall_contacts;  ///< engaged wall contacts, sorted by particle then wall (rank 0 only)
};

/// Collective over sim.comm(); the result is filled on rank 0 of that communicator.
RunState gather_state(const drivers::Simulation& sim);

/// Index of the first particle whose state (its wall contacts included) differs in any bit, or
/// -1; also -1 for contacts.
long first_particle_difference(const RunState& a, const RunState& b);
long first_contact_difference(const RunState& a, const RunState& b);

/// The first differing particle and contact of `a` and `b` as compared on rank 0 of comm
/// (where gather_state fills them), broadcast so every rank can check them; -1 = none.
struct Differences {
    long particle = -1, contact = -1;
};
Differences differences_on_root(const RunState& a, const RunState& b, MPI_Comm comm);

/// Runs `steps` steps on `comm` and returns the gathered state (tests of decomposition invariance).
RunState run_and_gather(const io::SimulationSpec& spec, MPI_Comm comm, long steps, long rebalance_at_step = -1);

/// `spec` run for `steps` steps on rank 0 alone and on the whole world (re-balanced at step
/// rebalance_at when >= 0): the first differing particle and contact (-1 = none) and the live
/// contacts compared, as seen on rank 0 and broadcast so every rank checks the same values.
struct OneRankComparison {
    long particle = -1, contact = -1, contacts = 0;
};
OneRankComparison compare_with_one_rank(const io::SimulationSpec& spec, long steps, long rebalance_at = -1);

/// A closed (or partly periodic) box of glass beads of the paper's material on a lattice:
/// n_target particles, lattice filled bottom-up.
io::SimulationSpec glass_box_spec(long n_target, Vec3 box_size, std::array<bool, 3> periodic);

/// A closed 20 mm box without gravity, liquid on (beta 0.6, theta 20 deg, C_D given), for
/// hand-placed particles.
io::SimulationSpec wet_box_spec(double distribution_coefficient);

/// A particle record of the paper's bead at x with velocity v and film volume `film`.
io::ParticleRecord bead(GlobalId id, const Vec3& x, const Vec3& v, double film);

/// Volume of the bridge between a and b, from whichever rank lists the pair; -1 when no rank
/// lists it, 0 when listed without a bridge. Collective.
double bridge_volume(const drivers::Simulation& sim, GlobalId a, GlobalId b);

/// Film of particle `id` from its owner. Collective.
double film_of(const drivers::Simulation& sim, GlobalId id);

/// Sets the film (and optionally the velocity) of particle `id` on its owner (test set-ups).
void set_film(drivers::Simulation& sim, GlobalId id, double film);
void set_velocity(drivers::Simulation& sim, GlobalId id, const Vec3& v);
/// Puts particle `id` at x with velocity v and no force (its owner), and asks for a rebuild at
/// the next step so that the move is not refused. Call it on every rank.
void move_particle(drivers::Simulation& sim, GlobalId id, const Vec3& x, const Vec3& v);

/// 560 beads between two walls moving at -+3 m/s in x (periodic in x and y, no gravity): a
/// shear flow that carries particles across rank boundaries; with liquid on if `wet`.
io::SimulationSpec sheared_box_spec(bool wet);
/// Its particles, with a linear shear profile v_x = u (2 z / H - 1) added to the jitter.
std::vector<io::ParticleRecord> sheared_particles(const io::SimulationSpec& spec);

/// Volume of one bead of the paper, m^3.
constexpr double k_bead_volume = 4.0 / 3.0 * k_pi * 1.25e-3 * 1.25e-3 * 1.25e-3;

}  // namespace wetdem::testing
