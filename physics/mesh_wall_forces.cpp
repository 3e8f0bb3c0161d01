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
    offsets_.assign(1, 0);
    cand_mesh_.clear();
    cand_triangle_.clear();
    cand_distance_.clear();
    binned_point_.clear();
    block_of_.assign(s.num_owned(), k_free_slot);
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const std::size_t before = cand_triangle_.size();
        for (std::uint32_t m = 0; m < meshes.size(); ++m) {
            const double reach = s.radius[i] + margin + meshes[m].bridge_reach;
            const Vec3 p = binned_at_[m].to_body(s.x[i]);
            binned_point_.push_back(p);
            const std::uint32_t *first, *last;
            meshes[m].grid.near(p, first, last);
            const TriangleMesh& mesh = meshes[m].mesh;
            for (const std::uint32_t* tri = first; tri != last; ++tri) {
                const ClosestPoint q = closest_point_on_triangle(p, mesh.corner(*tri, 0), mesh.corner(*tri, 1),
                                                                 mesh.corner(*tri, 2));
                const double d2 = (p - q.point).squaredNorm();
                if (d2 < reach * reach) {
                    cand_mesh_.push_back(m);
                    cand_triangle_.push_back(*tri);
                    cand_distance_.push_back(std::sqrt(d2));
                }
            }
        }
        auto first = std::lower_bound(carried.begin(), carried.end(), s.gid[i],
                                      [](const MeshSlotRecord& r, GlobalId id) { return r.particle < id; });
        auto last = first;
        while (last != carried.end() && last->particle == s.gid[i]) ++last;
        if (cand_triangle_.size() == before && first == last) {
            binned_point_.resize(binned_point_.size() - meshes.size());
            continue;
        }
        block_of_[i] = static_cast<std::uint32_t>(particle_.size());
        particle_.push_back(static_cast<std::uint32_t>(i));
        MeshSlots& slots = slots_.emplace_back();
        for (; first != last; ++first) slots.push_back(first->slot);
        offsets_.push_back(static_cast<std::uint32_t>(cand_triangle_.size()));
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
    // this particle's candidates on mesh m: a run of the (mesh, triangle) rows
    const std::uint32_t* mesh_of = cand_mesh_.data();
    std::uint32_t first = offsets_[n], last = offsets_[n + 1];
    while (first < last && mesh_of[first] < m) ++first;
    std::uint32_t end = first;
    while (end < last && mesh_of[end] == m) ++end;
    // of those, the ones the distance bound (see the header) leaves in reach, in their order
    const Vec3 p = pose.to_body(x);
    const double moved = (p - binned_point_[n * binned_at_.size() + m]).norm();
    const double bound = r + mesh.bridge_reach + moved + k_distance_bound_slack * (p.norm() + r + mesh.bridge_reach);
    within_.clear();
    for (std::uint32_t k = first; k < end; ++k)
        if (cand_distance_[k] < bound) within_.push_back(cand_triangle_[k]);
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
