#pragma once
// Dynamic angle of repose of a bed in a rotating drum (axis y), from the free surface of the bed
// in the cross-section (the x-z plane), as in the reference paper's Figs. 2, 4 and 6.
//
// 1. Solid fraction map: the cross-section is cut into square bins of edge h (default one
//    particle diameter); a particle adds its volume to the bin of its centre; phi = sum V_p /
//    (h^2 w), averaged along the axis (w = drum width). Sums are fixed-point integers
//    (k_volume_quantum), so the map is the same bit for bit whatever the number of ranks.
// 2. Surface: in each column of bins, scanning down from the top, the surface height is where
//    phi first reaches half of the bed's bulk solid fraction phi_b (the median of the columns'
//    largest values), linearly interpolated between bin centres.
// 3. Fit: a least-squares straight line through the surface points of the central half of the
//    surface's horizontal extent (the ends, where the surface meets the drum wall, curve); the
//    angle of repose is atan(|slope|) in degrees. The centre-of-mass angle is not used.
#include "core/particle_store.hpp"

#include <cstdint>
#include <vector>

namespace wetdem::physics {

/// Volume unit of the fixed-point bin sums, m^3 (a 1.25 mm bead is 8.2e6 units).
constexpr double k_volume_quantum = 1e-15;

struct CrossSection {
    double x_lo = 0.0, z_lo = 0.0;  ///< lower corner of the binned square, m
    double bin = 0.0;               ///< bin edge h, m
    int nx = 0, nz = 0;             ///< bins along x and z
    double depth = 0.0;             ///< axial width w over which the bins average, m

    /// Bins of edge `bin` covering the drum's cross-section [-R, R]^2.
    static CrossSection for_drum(double drum_radius, double drum_width, double bin);
    [[nodiscard]] int num_bins() const noexcept { return nx * nz; }
    /// Index iz * nx + ix of the bin holding x (its x and z), or -1 outside the binned square.
    [[nodiscard]] int bin_of(const Vec3& x) const noexcept;
};

/// Fixed-point particle volume per bin of the owned particles (sum over ranks for the map).
[[nodiscard]] std::vector<std::int64_t> bin_solid_volume(const ParticleStore& s, const CrossSection& section);

/// Solid fraction per bin from the (global) fixed-point volumes.
[[nodiscard]] std::vector<double> solid_fraction(const std::vector<std::int64_t>& volume, const CrossSection& section);

struct SurfaceFit {
    bool valid = false;      ///< false when fewer than 3 surface points were found
    double angle_deg = 0.0;  ///< atan(|slope|), degrees
    double slope = 0.0;      ///< dz/dx of the fitted line
    int points = 0;          ///< surface points used in the fit
};

/// Free-surface points of a solid-fraction map (step 2), one per column that holds the bed,
/// ordered by x: the bin-centre x and the interpolated surface height z, m.
struct SurfacePoints {
    std::vector<double> x, z;
};
[[nodiscard]] SurfacePoints free_surface_points(const std::vector<double>& phi, const CrossSection& section);

/// Step 3 on surface points.
[[nodiscard]] SurfaceFit fit_surface_points(const SurfacePoints& surface);

/// Steps 2 and 3 on a solid-fraction map.
[[nodiscard]] inline SurfaceFit fit_free_surface(const std::vector<double>& phi, const CrossSection& section)
{
    return fit_surface_points(free_surface_points(phi, section));
}

/// The bin edge h of the map: `bin_size` (observables.bin_size) when positive, else one particle
/// diameter. Shared by the run's observer and tools/wetdem_angle.
[[nodiscard]] inline double angle_bin_size(double bin_size, double particle_radius) noexcept
{
    return bin_size > 0.0 ? bin_size : 2.0 * particle_radius;
}

/// Steps 1-3 from the global fixed-point bin volumes (bin_solid_volume summed over ranks): the
/// angle of repose in degrees, NaN when no surface is found. This is the number of the
/// angle_of_repose_deg column of series.csv (drivers/observer.cpp) and of tools/wetdem_angle.
[[nodiscard]] double angle_of_repose_deg(const std::vector<std::int64_t>& volume, const CrossSection& section);

}  // namespace wetdem::physics
