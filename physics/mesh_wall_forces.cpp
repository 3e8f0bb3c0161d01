#include "physics/mesh_wall_forces.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wetdem::physics {
namespace {

/// Relative slack of the candidates' distance bound (see the header), of the body point's
/// distance from the origin plus the reach: far above the rounding of either distance, far
/// below any skin.
constexpr double k_distance_bound_slack = 1e-9;

bool share_a_vertex(const TriangleMesh& mesh, std::uint32_t a, std::uint32_t b) noexcept
{
    for (const std::uint32_t va : mesh.corners[a])
        for (const std::uint32_t vb : mesh.corners[b])
            if (va == vb) return true;
    return false;
}

}  // namespace

MeshWall::MeshWall(TriangleMesh surface, const MeshMotion& how, double reach, double bridge_reach_)
    : mesh(std::move(surface)), grid(mesh, reach + bridge_reach_), motion(how), bridge_reach(bridge_reach_)
{
    for (const Vec3& v : mesh.vertices) extent = std::max(extent, (v - motion.centre).norm());
}

void MeshContacts::bin(const ParticleStore& s, const std::vector<MeshWall>& meshes, double margin, double t,
                       std::vector<MeshSlotRecord> carried)
{
    std::sort(carried.begin(), carried.end(), [](const MeshSlotRecord& a, const MeshSlotRecord& b) {
        return a.particle != b.particle ? a.particle < b.particle : a.index < b.index;
    });
    margin_ = margin;
    binned_at_.clear();
    for (const MeshWall& m : meshes) binned_at_.push_back(mesh_pose(m.motion, t));
    particle_.clear();
    slots_.clear();
    runs_.clear();
    candidates_.clear();
    block_of_.assign(s.num_owned(), k_free_slot);
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const std::size_t before = candidates_.size();
        for (std::uint32_t m = 0; m < meshes.size(); ++m) {
            const double reach = s.radius[i] + margin + meshes[m].bridge_reach;
            const Vec3 p = binned_at_[m].to_body(s.x[i]);
            const auto first_candidate = static_cast<std::uint32_t>(candidates_.size());
            const std::uint32_t *first, *last;
            meshes[m].grid.near(p, first, last);
            const TriangleMesh& mesh = meshes[m].mesh;
            for (const std::uint32_t* tri = first; tri != last; ++tri) {
                const ClosestPoint q = closest_point_on_triangle(p, mesh.corner(*tri, 0), mesh.corner(*tri, 1),
                                                                 mesh.corner(*tri, 2));
                const double d2 = (p - q.point).squaredNorm();
                if (d2 < reach * reach) candidates_.push_back({std::sqrt(d2), *tri});
            }
            std::sort(candidates_.begin() + first_candidate, candidates_.end(), [](const Candidate& a, const Candidate& b) {
                return a.distance != b.distance ? a.distance < b.distance : a.triangle < b.triangle;
            });
            runs_.push_back({p, first_candidate, static_cast<std::uint32_t>(candidates_.size())});
        }
        auto first = std::lower_bound(carried.begin(), carried.end(), s.gid[i],
                                      [](const MeshSlotRecord& r, GlobalId id) { return r.particle < id; });
        auto last = first;
        while (last != carried.end() && last->particle == s.gid[i]) ++last;
        if (candidates_.size() == before && first == last) {  // near no mesh: its runs (all empty) go
            runs_.resize(runs_.size() - meshes.size());
            continue;
        }
        block_of_[i] = static_cast<std::uint32_t>(particle_.size());
        particle_.push_back(static_cast<std::uint32_t>(i));
        MeshSlots& slots = slots_.emplace_back();
        for (; first != last; ++first) slots.push_back(first->slot);
    }
}

bool MeshContacts::needs_binning(const std::vector<MeshWall>& meshes, double displacement, double t) const
{
    if (binned_at_.size() != meshes.size()) return true;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const MeshPose now = mesh_pose(meshes[m].motion, t);
        const double reach = meshes[m].extent + margin_ + displacement;
        if (displacement + body_frame_drift(binned_at_[m], now, reach) >= margin_) return true;
    }
    return false;
}

const MeshSlots* MeshContacts::slots_of(std::size_t i) const noexcept
{
    if (i >= block_of_.size() || block_of_[i] == k_free_slot) return nullptr;
    return &slots_[block_of_[i]];
}

void MeshContacts::contacts_of(std::size_t n, std::uint32_t m, const MeshWall& mesh, const MeshPose& pose,
                               const Vec3& x, double r)
{
    // this particle's candidates on mesh m that the distance bound (see the header) leaves in
    // reach: the nearest ones, then in ascending triangle order
    const CandidateRun& run = runs_[n * binned_at_.size() + m];
    const Vec3 p = pose.to_body(x);
    const double moved = (p - run.point).norm();
    const double bound = r + mesh.bridge_reach + moved + k_distance_bound_slack * (p.norm() + r + mesh.bridge_reach);
    within_.clear();
    for (std::uint32_t k = run.first; k < run.end && candidates_[k].distance < bound; ++k)
        within_.push_back(candidates_[k].triangle);
    std::sort(within_.begin(), within_.end());
    MeshSlots& slots = slots_[n];
    if (within_.empty() && slots.empty()) {  // nothing found, nothing to release
        found_.clear();
        claimed_.clear();
        return;
    }
    sphere_mesh_contacts(mesh.mesh, p, r, mesh.bridge_reach, within_.data(), within_.size(), found_, work_);
    if (keep_their_slots(slots, m)) {  // each contact claims its own slot, k; nothing else changes
        claimed_.resize(found_.size());
        for (std::uint32_t k = 0; k < claimed_.size(); ++k) claimed_[k] = k;
        return;
    }

    const auto count = static_cast<std::uint32_t>(slots.size());
    taken_.assign(count, 0);
    claimed_.assign(found_.size(), k_free_slot);
    // a touching contact claims any slot of this mesh; a near one (apart) only a bridged slot
    const auto may_claim = [&](std::size_t k, std::uint32_t q) {
        return !taken_[q] && slots[q].mesh == m && slots[q].triangle != k_lost_triangle &&
               (found_[k].overlap > 0.0 || slots[q].history.wet);
    };
    // 1. the slot on the contact's own triangle
    for (std::size_t k = 0; k < found_.size(); ++k)
        for (std::uint32_t q = 0; q < count; ++q)
            if (may_claim(k, q) && slots[q].triangle == found_[k].triangle) {
                claimed_[k] = q;
                taken_[q] = 1;
                break;
            }
    // 2. a slot on a neighbouring triangle (the contact slid over an edge or a vertex)
    for (std::size_t k = 0; k < found_.size(); ++k) {
        if (claimed_[k] != k_free_slot) continue;
        for (std::uint32_t q = 0; q < count; ++q)
            if (may_claim(k, q) && share_a_vertex(mesh.mesh, slots[q].triangle, found_[k].triangle)) {
                claimed_[k] = q;
                taken_[q] = 1;
                slots[q].triangle = found_[k].triangle;
                break;
            }
    }
    // 3. this mesh's slots no contact claimed open: they go, the others keep their order; a
    //    bridged one stays, lost, for the bridge pass to rupture
    renumber_.assign(count, k_free_slot);
    std::uint32_t kept = 0;
    for (std::uint32_t q = 0; q < count; ++q) {
        if (!taken_[q] && slots[q].mesh == m) {
            if (!slots[q].history.wet) continue;
            slots[q].triangle = k_lost_triangle;
        }
        renumber_[q] = kept;
        slots[kept++] = slots[q];
    }
    slots.resize(kept);
    //    near contacts (apart) that claimed no bridged slot are nothing
    std::size_t used = 0;
    for (std::size_t k = 0; k < found_.size(); ++k) {
        if (claimed_[k] == k_free_slot && !(found_[k].overlap > 0.0)) continue;
        found_[used] = found_[k];
        claimed_[used++] = claimed_[k] == k_free_slot ? k_free_slot : renumber_[claimed_[k]];
    }
    found_.resize(used);
    claimed_.resize(used);
    // 4. new contacts take new slots, at the end
    for (std::size_t k = 0; k < found_.size(); ++k) {
        if (claimed_[k] != k_free_slot) continue;
        claimed_[k] = static_cast<std::uint32_t>(slots.size());
        MeshSlot& fresh = slots.emplace_back();
        fresh.mesh = m;
        fresh.triangle = found_[k].triangle;
    }
}

bool MeshContacts::keep_their_slots(const MeshSlots& slots, std::uint32_t m) const noexcept
{
    if (slots.size() != found_.size()) return false;
    for (std::size_t k = 0; k < found_.size(); ++k)
        if (slots[k].mesh != m || slots[k].triangle != found_[k].triangle ||
            !(found_[k].overlap > 0.0 || slots[k].history.wet))
            return false;
    return true;
}

std::vector<MeshSlotRecord> MeshContacts::slot_records(const ParticleStore& s) const
{
    std::vector<MeshSlotRecord> out;
    for (std::size_t n = 0; n < particle_.size(); ++n)
        for (std::uint32_t q = 0; q < slots_[n].size(); ++q) out.push_back({s.gid[particle_[n]], q, slots_[n][q]});
    return out;
}

}  // namespace wetdem::physics
