#include "drivers/scenario.hpp"

#include "core/keyed_random.hpp"
#include "drivers/mesh_walls.hpp"
#include "io/case_file.hpp"
#include "io/errors.hpp"
#include "io/size_distribution.hpp"
#include "io/species_mixture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <tuple>

namespace wetdem::drivers {

namespace {



/// N = fill x V_container x packing / E[V], E[V] the mean bead volume of the radius distribution
/// (from its moments, not from the drawn beads), or init.count when it is > 0.
std::int64_t particle_count(const io::SimulationSpec& spec, double mean_volume)
{
    if (spec.init.count > 0) return spec.init.count;
    const double solid = spec.scenario == io::Scenario::Drum
                             ? spec.init.fill_fraction * k_pi * spec.drum.radius * spec.drum.radius * spec.drum.width
                             : spec.init.fill_fraction * (spec.box.hi - spec.box.lo).prod();
    return std::llround(solid * spec.init.packing_fraction / mean_volume);
}

/// Sites spaced s along [lo, hi), `pad` from each end: how many, and the first one. A periodic
/// direction takes pad = s/2, so that the seam leaves one spacing between the last site and the
/// first one's image (n = floor(L / s) sites).
std::pair<int, double> sites_along(double lo, double hi, double s, double pad)
{
    return {std::max(0, static_cast<int>(std::floor((hi - lo - 2.0 * pad) / s + 1e-9)) + 1), lo + pad};
}

/// Lattice sites inside the container for beads of radius up to r (the largest radius of the
/// distribution), spaced 2 r + gap, sorted bottom-up (then x, then y).
std::vector<Vec3> lattice_sites(const io::SimulationSpec& spec, double r)
{
    const double s = 2.0 * r + spec.init.lattice_gap, jit = spec.init.jitter;
    const double margin = spec.init.lattice_gap + jit;
    std::vector<std::tuple<double, double, double>> sites;  // (z, x, y)
    if (spec.scenario == io::Scenario::Drum) {
        const double R = spec.drum.radius, half_w = 0.5 * spec.drum.width;
        std::vector<double> ys;  // end plates: layers symmetric about y = 0; periodic: s/2 from the seam
        if (spec.drum.periodic_axis) {
            const auto [n, first] = sites_along(-half_w, half_w, s, 0.5 * s);
            for (int iy = 0; iy < n; ++iy) ys.push_back(first + iy * s);
        } else {
            const int ny = static_cast<int>(std::floor((half_w - r - margin) / s));
            for (int iy = -ny; iy <= ny; ++iy) ys.push_back(iy * s);
        }
        const int nx = static_cast<int>(R / s) + 1;
        for (int iz = -nx; iz <= nx; ++iz)
            for (int ix = -nx; ix <= nx; ++ix) {
                const double x = ix * s, z = iz * s;
                if (std::hypot(x, z) >= R - r - margin) continue;
                for (const double y : ys) sites.emplace_back(z, x, y);
            }
    } else {
        const Vec3 lo = spec.box.lo, hi = spec.box.hi;
        std::array<int, 3> n{};
        std::array<double, 3> first{};
        for (int k = 0; k < 3; ++k)
            std::tie(n[k], first[k]) = sites_along(lo[k], hi[k], s, spec.box.periodic[k] ? 0.5 * s : r + margin);
        for (int iz = 0; iz < n[2]; ++iz)
            for (int ix = 0; ix < n[0]; ++ix)
                for (int iy = 0; iy < n[1]; ++iy)
                    sites.emplace_back(first[2] + iz * s, first[0] + ix * s, first[1] + iy * s);
    }
    std::sort(sites.begin(), sites.end());
    std::vector<Vec3> out;
    out.reserve(sites.size());
    for (const auto& [z, x, y] : sites) out.emplace_back(x, y, z);
    return out;
}

/// Refuses a particle whose centre is outside the container or that starts deep in a wall.
void check_inside(const io::SimulationSpec& spec, const io::ParticleRecord& p)
{
    const double tol = k_max_initial_wall_overlap * p.radius;
    bool outside = false;
    if (spec.scenario == io::Scenario::Drum) {
        const double half_w = 0.5 * spec.drum.width;
        outside = std::hypot(p.x.x(), p.x.z()) + p.radius > spec.drum.radius + tol ||
                  (spec.drum.periodic_axis ? p.x.y() < -half_w || p.x.y() >= half_w
                                           : std::abs(p.x.y()) + p.radius > half_w + tol);
    } else {
        for (int k = 0; k < 3; ++k) {
            const double pad = spec.box.periodic[k] ? 0.0 : p.radius - tol;
            outside = outside || p.x[k] < spec.box.lo[k] + pad || p.x[k] >= spec.box.hi[k] - pad;
        }
    }
    if (outside) {
        std::ostringstream msg;
        msg.precision(6);
        msg << "particle " << p.id << " at (" << p.x.x() << ", " << p.x.y() << ", " << p.x.z() << ") m with radius "
            << p.radius << " m lies outside the walls";
        if (spec.scenario == io::Scenario::Drum && spec.drum.periodic_axis)
            msg << " or the period [-drum.width/2, drum.width/2) of the periodic axis";
        throw io::CaseError(msg.str());
    }
}

/// Refuses a particle (of a CSV file) of a species the case has not, or with liquid in a species
/// that takes no part in bridges.
void check_species(const io::SimulationSpec& spec, const io::ParticleRecord& p)
{
    const std::size_t n = io::species_count(spec);
    if (p.species >= n)
        throw io::CaseError("particle " + std::to_string(p.id) + " is of species " + std::to_string(p.species) +
                            ", but the case has " + std::to_string(n) + " species (species 0 to " + std::to_string(n - 1) +
                            ", the [[species]] tables in order)");
    if (!spec.species.empty() && !spec.species[p.species].bridges && p.has_film && p.film > 0.0)
        throw io::CaseError("particle " + std::to_string(p.id) + " of species '" + spec.species[p.species].name +
                            "' (bridges = false) holds liquid (" + std::to_string(p.film) +
                            " m^3) in the CSV file: a species without bridges holds none");
}

/// Refuses two beads that overlap by more than k_max_initial_overlap of the smaller radius,
/// naming the deepest pair (the same on every rank: every rank checks the whole list).
void check_overlaps(const io::SimulationSpec& spec, const std::vector<io::ParticleRecord>& particles)
{
    const std::size_t n = particles.size();
    if (n < 2) return;
    const Domain domain = make_domain(spec);
    const CellGrid grid = make_grid(spec, domain, 2.0 * max_radius(particles), max_radius(particles));
    std::vector<Vec3> x(n);
    std::vector<int> cell(n);
    std::vector<std::size_t> start(static_cast<std::size_t>(grid.num_cells()) + 1, 0), items(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = grid.wrap(particles[i].x);
        cell[i] = grid.cell_of(x[i]);
        ++start[static_cast<std::size_t>(cell[i]) + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items[fill[static_cast<std::size_t>(cell[i])]++] = i;

    double worst = 0.0, worst_overlap = 0.0;  // fraction of the smaller radius, and in m
    std::size_t worst_a = 0, worst_b = 0;
    std::array<int, 27> around{};
    for (std::size_t i = 0; i < n; ++i) {
        const int m = grid.neighbor_cells(cell[i], around);
        for (int k = 0; k < m; ++k) {
            const auto c = static_cast<std::size_t>(around[static_cast<std::size_t>(k)]);
            for (std::size_t q = start[c]; q < start[c + 1]; ++q) {
                const std::size_t j = items[q];
                if (j <= i) continue;
                const double overlap = particles[i].radius + particles[j].radius - grid.minimum_image(x[j] - x[i]).norm();
                const double fraction = overlap / std::min(particles[i].radius, particles[j].radius);
                if (fraction > worst) {
                    worst = fraction;
                    worst_overlap = overlap;
                    worst_a = i;
                    worst_b = j;
                }
            }
        }
    }
    if (!(worst > k_max_initial_overlap)) return;
    const GlobalId a = std::min(particles[worst_a].id, particles[worst_b].id);
    const GlobalId b = std::max(particles[worst_a].id, particles[worst_b].id);
    std::ostringstream msg;
    msg.precision(3);
    msg << "particles " << a << " and " << b << " overlap by " << worst_overlap << " m = " << 100.0 * worst
        << " % of the smaller radius; initial overlaps above " << 100.0 * k_max_initial_overlap
        << " % are refused (coincident or mis-scaled beads?)";
    throw io::CaseError(msg.str());
}

}  // namespace

Domain make_domain(const io::SimulationSpec& spec)
{
    if (spec.scenario == io::Scenario::Box) return {spec.box.lo, spec.box.hi, spec.box.periodic};
    const double pad = io::mixture_sizes(spec).max_radius;
    const bool periodic = spec.drum.periodic_axis;  // exactly one period along y, no padding
    const Vec3 half(spec.drum.radius + pad, 0.5 * spec.drum.width + (periodic ? 0.0 : pad), spec.drum.radius + pad);
    return {-half, half, {{false, periodic, false}}};
}

CellGrid make_grid(const io::SimulationSpec& spec, const Domain& domain, double cell_size, double largest_radius)
{
    const bool box = spec.scenario == io::Scenario::Box;
    const std::string keys = box ? "box (box.lo, box.hi, box.periodic)" : "drum (drum.radius, drum.width)";
    const std::string problem = CellGrid::problem(domain.lo, domain.hi, cell_size, domain.periodic);
    if (!problem.empty())
        throw io::CaseError("the " + keys + " cannot be cut into the cells of the neighbour search (the particle radii, "
                            "neighbor.skin and the bridge reach decide their size): " + problem);
    // Pairs use the minimum image only: two beads must not touch through two images at once (nor a
    // bead its own image). The second image of a pair lies at least half a period away, so a period
    // of 2 (r_i + r_j) for every pair, 4 r_max, is enough.
    const char axis[3] = {'x', 'y', 'z'};
    for (int k = 0; k < 3; ++k) {
        const double period = domain.hi[k] - domain.lo[k];
        if (!domain.periodic[static_cast<std::size_t>(k)] || period >= 4.0 * largest_radius) continue;
        std::ostringstream msg;
        msg.precision(4);
        if (box)
            msg << "the " << keys << " is " << period << " m long along its periodic direction " << axis[k];
        else
            msg << "drum.width = " << period << " m, the period of drum.periodic_axis = true, is too short";
        msg << ": a period must be at least 4 x the largest particle radius (4 x " << largest_radius
            << " m = " << 4.0 * largest_radius << " m), or two beads could touch through two periodic images";
        throw io::CaseError(msg.str());
    }
    return CellGrid(domain.lo, domain.hi, cell_size, domain.periodic);
}

std::vector<physics::Wall> make_walls(const io::SimulationSpec& spec)
{
    if (spec.scenario == io::Scenario::Drum && !spec.drum.analytic_walls) return {};  // [[mesh]] walls instead
    if (spec.scenario == io::Scenario::Drum)
        return physics::make_drum_walls(spec.drum.radius, spec.drum.width, !spec.drum.periodic_axis);
    return physics::make_box_walls(spec.box.lo, spec.box.hi, spec.box.periodic, spec.box.wall_velocity);
}

std::vector<io::ParticleRecord> make_initial_particles(const io::SimulationSpec& spec)
{
    std::vector<io::ParticleRecord> particles;
    if (spec.init.source == io::ParticleSource::Csv) {
        particles = io::read_particle_csv(io::resolve_case_path(spec, spec.init.csv_file));
    } else {
        if (2.0 * spec.init.jitter > spec.init.lattice_gap)
            throw io::CaseError("init.jitter must be at most half of init.lattice_gap, or lattice neighbours overlap");
        // one species: its radius law; several: each bead's species, then its radius from that
        // species' law (io/species_mixture.hpp), both keyed by (seed, id)
        const std::vector<RadiusDistribution> radii = io::species_radii(spec);
        const std::vector<double> shares = io::species_number_shares(spec);
        const io::MixtureSizes sizes = io::mixture_sizes(spec);
        const std::int64_t n = particle_count(spec, sizes.mean_volume);
        std::vector<Vec3> sites = lattice_sites(spec, sizes.max_radius);
        if (!spec.meshes.empty()) {
            // the sites whose bead could touch a mesh wall are left out, and in a drum those a mesh
            // hides from the drum's axis (the point of the axis at the site's y): the inside of a
            // closed lifter or baffle, which no bead could reach
            const double clearance = sizes.max_radius + spec.init.lattice_gap + spec.init.jitter;
            const std::vector<physics::MeshWall> meshes = make_mesh_walls(spec, clearance);
            const bool drum = spec.scenario == io::Scenario::Drum;
            sites.erase(std::remove_if(sites.begin(), sites.end(),
                                       [&](const Vec3& x) {
                                           return touched_mesh(meshes, x, clearance, 0.0) >= 0 ||
                                                  (drum && hidden_by_mesh(meshes, Vec3(0.0, x.y(), 0.0), x, 0.0));
                                       }),
                        sites.end());
        }
        if (n > static_cast<std::int64_t>(sites.size())) {
            std::ostringstream msg;
            msg << "init.count: " << n << " particles do not fit the " << sites.size()
                << " lattice sites of the container (spacing 2 x " << sizes.max_radius << " m + init.lattice_gap)";
            throw io::CaseError(msg.str());
        }
        particles.resize(static_cast<std::size_t>(n));
        for (std::int64_t k = 0; k < n; ++k) {
            io::ParticleRecord& p = particles[k];
            p.id = static_cast<GlobalId>(k + 1);
            p.x = sites[k] + spec.init.jitter * keyed_uniform_vec(spec.init.seed, p.id, 0);
            p.v = spec.init.speed * keyed_uniform_vec(spec.init.seed, p.id, 1);
            p.omega = Vec3::Zero();
            p.species = radii.size() == 1 ? 0 : io::keyed_species(shares, spec.init.seed, p.id);
            p.radius = keyed_radius(radii[p.species], spec.init.seed, p.id);
            p.film = 0.0;
            p.has_film = false;
        }
    }
    for (const auto& p : particles) check_species(spec, p);
    for (const auto& p : particles) check_inside(spec, p);
    check_overlaps(spec, particles);
    return particles;
}

double max_radius(const std::vector<io::ParticleRecord>& particles)
{
    double r = 0.0;
    for (const auto& p : particles) r = std::max(r, p.radius);
    return r;
}

double grid_radius(const io::SimulationSpec& spec, double largest_bead)
{
    return std::max(largest_bead, io::mixture_sizes(spec).max_radius);
}

Vec3 drum_angular_velocity(const io::SimulationSpec& spec, double t) noexcept
{
    if (spec.scenario != io::Scenario::Drum || t < spec.drum.settle_time) return Vec3::Zero();
    return Vec3(0.0, 2.0 * k_pi * spec.drum.rpm / 60.0, 0.0);
}

double drum_angle(const io::SimulationSpec& spec, double t) noexcept
{
    if (spec.scenario != io::Scenario::Drum) return 0.0;
    return std::max(0.0, t - spec.drum.settle_time) * 2.0 * k_pi * spec.drum.rpm / 60.0;
}

}  // namespace wetdem::drivers
