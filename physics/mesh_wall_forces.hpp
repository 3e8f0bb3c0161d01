#pragma once
// Contact forces between particles and mesh walls (triangulated surfaces in rigid motion), for
// any contact law, with the same laws as the analytic walls (physics/wall_forces.hpp).
//
// Per step, for every owned particle i near a mesh m (its candidates, below), in mesh order:
//   p = the centre moved into m's body frame (physics/mesh_motion.hpp)
//   -> one contact per touched face, edge or vertex (physics/mesh_contacts.hpp), in triangle order
//   -> back in the lab: point q, normal n (from the surface to i), overlap delta, R* = r_i
//   -> PairState (physics/surface_contact.hpp, as the analytic walls): b_i = r_i - delta, b_j = 0,
//      m* = m_i, v_contact = v_i + omega_i x (-b_i n) - u_m(q),  omega_rel = omega_i - Omega_m
//   -> the law with the springs of the contact's slot and the parameters of i's species against
//      m; force and torque added to i in that order.
// A mesh that takes wall bridges (bridge_reach > 0, physics/mesh_wall_bridges.hpp) also finds
// the near contacts within r_i + bridge_reach: one claims a slot only when that slot holds a
// bridge (it stays, with its springs cleared and touching = false, and no contact force); a
// bridged slot no contact claims is marked lost (its triangle k_lost_triangle) for the bridge
// pass to rupture. Without bridges every contact found touches, as before.
// History: each particle near a mesh has slots, each holding one contact's history (springs,
// flags) and the triangle it was last on. A contact takes the slot on its own triangle, else an
// unclaimed slot on a triangle sharing a vertex with it (the contact slid onto a neighbouring
// face: its springs go on), else a new slot appended to the particle's; slots left unclaimed
// open and are removed (the others keep their order). So a particle's slots are its touching
// contacts in an order that depends on its own contact events only, never on when the binning
// ran: they travel as MeshSlotRecords (keyed by global id, in slot order) when the particle
// migrates or is checkpointed, and bin() takes them back.
// All of it depends on the particle's own state only, so the forces are the same on any number
// of ranks.
// Candidates: at each binning, the triangles of m within r_i + bridge_reach + margin of p (TriangleGrid); they
// stay valid while the particle's lab displacement plus the mesh's body-frame drift since the
// binning stays below margin (MeshContacts::needs_binning). Each candidate keeps its distance
// d_0 from the body point p_0 of the binning; at a step the triangle is at least d_0 - |p - p_0|
// from p (triangle inequality), so only the candidates with d_0 < r_i + bridge_reach + |p - p_0|
// (+ a slack far above rounding) can be near and go to the exact test: the others are skipped
// with the same contacts found. A particle's candidates on a mesh are kept nearest first, so
// the ones in reach are a prefix of them (tested in ascending triangle order). A particle riding
// on a turning wall barely moves in its body frame, so it tests little more than the triangles
// it touches. Units: SI.
#include "core/contact_history.hpp"
#include "core/particle_store.hpp"
#include "physics/contact_batch.hpp"
#include "physics/mesh_contacts.hpp"
#include "physics/mesh_motion.hpp"
#include "physics/species_pairs.hpp"
#include "physics/surface_contact.hpp"
#include "physics/triangle_grid.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace wetdem::physics {

/// One mesh wall: its surface in the body frame, the grid over it and its motion.
struct MeshWall {
    TriangleMesh mesh;
    TriangleGrid grid;
    MeshMotion motion;
    double extent = 0.0;  ///< largest distance of a vertex from motion.centre, m
    /// > 0: the mesh takes wall bridges, and this is the rupture distance of the largest one, m
    double bridge_reach = 0.0;

    /// \pre reach > 0: the largest particle radius plus the binning margin; bridge_reach >= 0
    MeshWall(TriangleMesh surface, const MeshMotion& how, double reach, double bridge_reach = 0.0);
};

inline constexpr std::uint32_t k_free_slot = 0xffffffffu;
/// MeshSlot::triangle of a bridged slot whose contact went out of reach this step (see the header).
inline constexpr std::uint32_t k_lost_triangle = 0xffffffffu;

/// The history of one particle-mesh contact.
struct MeshSlot {
    std::uint32_t mesh = k_free_slot;  ///< which mesh, or k_free_slot
    std::uint32_t triangle = 0;        ///< the triangle the contact was on at the last step
    ContactHistory history;
};
using MeshSlots = std::vector<MeshSlot>;

/// Slot `index` of particle `particle`, as it travels between ranks and into checkpoints.
struct MeshSlotRecord {
    GlobalId particle = 0;
    std::uint32_t index = 0;  ///< its place among the particle's slots
    MeshSlot slot;
};

/// The candidates and contact slots of the particles near mesh walls.
class MeshContacts {
public:
    /// Lists, for every owned particle, the triangles of each mesh within r_i + margin of it at
    /// time t; a particle's slots are those of `carried` with its global id (in index order).
    void bin(const ParticleStore& s, const std::vector<MeshWall>& meshes, double margin, double t,
             std::vector<MeshSlotRecord> carried);
    /// bin() keeping the slots of the owned particles, \pre the store's owned particles are those
    /// (in that order) of the last bin().
    void bin(const ParticleStore& s, const std::vector<MeshWall>& meshes, double margin, double t)
    {
        bin(s, meshes, margin, t, slot_records(s));
    }
    /// Every slot of every owned particle, by particle (in the order of the last bin()), then slot.
    /// \pre the store's owned particles are those of the last bin().
    [[nodiscard]] std::vector<MeshSlotRecord> slot_records(const ParticleStore& s) const;
    /// Whether a particle that moved at most `displacement` (lab) since the last bin() may have
    /// come within reach of a triangle it does not list, at time t.
    [[nodiscard]] bool needs_binning(const std::vector<MeshWall>& meshes, double displacement, double t) const;

    [[nodiscard]] std::size_t num_near() const noexcept { return particle_.size(); }
    /// The owned index of near particle n (n < num_near(), in the order of the last bin()).
    [[nodiscard]] std::uint32_t near_particle(std::size_t n) const noexcept { return particle_[n]; }
    /// The slots of near particle n.
    [[nodiscard]] MeshSlots& near_slots(std::size_t n) noexcept { return slots_[n]; }
    [[nodiscard]] const MeshSlots& near_slots(std::size_t n) const noexcept { return slots_[n]; }
    /// The slots of particle i (owned index), or nullptr when it is near no mesh.
    [[nodiscard]] const MeshSlots* slots_of(std::size_t i) const noexcept;

    template <class Law>
    friend void add_mesh_wall_forces(ParticleStore& s, const std::vector<MeshWall>& meshes, MeshContacts& c,
                                     const std::vector<std::vector<typename Law::Params>>& params, double t, double dt);

private:
    struct Staged {
        std::uint32_t near;  // index into particle_
        std::uint32_t slot;  // into slots_[near]
    };
    /// Finds particle n's contacts with mesh m at time t and gives each its slot (see the header).
    void contacts_of(std::size_t n, std::uint32_t m, const MeshWall& mesh, const MeshPose& pose, const Vec3& x,
                     double r);
    /// Whether the contacts found (found_, on mesh m) are the particle's slots one to one, in
    /// order: slot k on mesh m and on contact k's triangle, which it may claim. Then the claims
    /// of contacts_of give each contact its own slot and change nothing else (no other slot has
    /// that triangle, since the contacts' triangles differ), the particle's steady state.
    [[nodiscard]] bool keep_their_slots(const MeshSlots& slots, std::uint32_t m) const noexcept;

    struct Candidate {
        double distance;         // of the triangle from the binned point, m
        std::uint32_t triangle;
    };
    /// One near particle's candidates on one mesh.
    struct CandidateRun {
        Vec3 point;              // the particle's body point at the binning, m
        std::uint32_t first, end;  // its candidates, candidates_[first, end): nearest first
    };

    std::vector<std::uint32_t> particle_;    // owned index of each near particle
    std::vector<MeshSlots> slots_;           // per near particle
    std::vector<CandidateRun> runs_;         // per near particle and mesh: n * meshes + m
    std::vector<Candidate> candidates_;
    std::vector<std::uint32_t> block_of_;    // owned index -> near particle, or k_free_slot
    std::vector<MeshPose> binned_at_;
    double margin_ = 0.0;
    // scratch of one step
    std::vector<std::uint32_t> within_;   // the candidates that may be within reach this step
    std::vector<MeshContact> found_, work_;
    std::vector<std::uint32_t> claimed_;  // per found contact: its slot
    std::vector<unsigned char> taken_;    // per slot of the particle: claimed this step
    std::vector<std::uint32_t> renumber_; // per slot of the particle: its index once the open ones are gone
    StateBatch batch_;
    std::vector<PairRow> rows_;           // per staged contact: its particle's species
    std::vector<Staged> staged_;
};

/// The mesh wall contacts of every particle near a mesh at time t, added to s.force and
/// s.torque. params[m]: the law's parameters of mesh m, one set (every particle the same) or one
/// per species (drivers/contact_model.hpp, as the analytic walls take them). \pre c.bin() was
/// called with these meshes and the store's current owned particles.
template <class Law>
void add_mesh_wall_forces(ParticleStore& s, const std::vector<MeshWall>& meshes, MeshContacts& c,
                          const std::vector<std::vector<typename Law::Params>>& params, double t, double dt)
{
    using Params = typename Law::Params;
    constexpr std::size_t k_block = 256;
    c.rows_.resize(2 * k_block);  // a particle adds fewer than k_block contacts to a block
    for (std::uint32_t m = 0; m < meshes.size(); ++m) {
        const MeshPose pose = mesh_pose(meshes[m].motion, t);
        const bool one_species = params[m].size() == 1;
        c.batch_.clear(2 * k_block);
        c.staged_.clear();
        const auto flush = [&]() {
            if (one_species) evaluate_states<Law>(c.batch_, SameParams<Params>{params[m].front()}, dt);
            else evaluate_states<Law>(c.batch_, TabledParams<Params>{params[m].data(), c.rows_.data()}, dt);
            for (std::size_t k = 0; k < c.batch_.size(); ++k) {
                const auto& st = c.staged_[k];
                apply_surface_contact(s, c.particle_[st.near], c.batch_, k, c.slots_[st.near][st.slot].history);
            }
            c.batch_.clear(2 * k_block);
            c.staged_.clear();
        };
        for (std::size_t n = 0; n < c.particle_.size(); ++n) {
            const std::uint32_t i = c.particle_[n];
            c.contacts_of(n, m, meshes[m], pose, s.x[i], s.radius[i]);
            for (std::size_t k = 0; k < c.found_.size(); ++k) {
                const MeshContact& f = c.found_[k];
                const std::uint32_t slot = c.claimed_[k];
                if (!(f.overlap > 0.0)) {  // a bridged slot, apart: no contact force, springs cleared
                    ContactHistory& apart = c.slots_[n][slot].history;
                    apart.tangential_spring = apart.rolling_spring = Vec3::Zero();
                    apart.touching = false;
                    continue;
                }
                const Vec3 normal = pose.direction_to_lab(f.normal);
                const PairState state = surface_contact_state(s, i, normal, f.overlap, s.radius[i],
                                                              pose.surface_velocity(pose.to_lab(f.point)),
                                                              pose.angular_velocity);
                const ContactHistory& h = c.slots_[n][slot].history;
                c.rows_[c.batch_.size()] = s.species[i];
                c.batch_.add(static_cast<std::uint32_t>(c.staged_.size()), state, to_lane(h.tangential_spring),
                             to_lane(h.rolling_spring));
                c.staged_.push_back({static_cast<std::uint32_t>(n), slot});
            }
            if (c.batch_.size() >= k_block) flush();
        }
        flush();
    }
}

}  // namespace wetdem::physics
