#include "physics/angle_of_repose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wetdem::physics {

CrossSection CrossSection::for_drum(double drum_radius, double drum_width, double bin)
{
    CrossSection c;
    c.nx = c.nz = std::max(1, static_cast<int>(std::ceil(2.0 * drum_radius / bin)));
    c.bin = 2.0 * drum_radius / c.nx;
    c.x_lo = c.z_lo = -drum_radius;
    c.depth = drum_width;
    return c;
}

int CrossSection::bin_of(const Vec3& x) const noexcept
{
    const int ix = static_cast<int>(std::floor((x.x() - x_lo) / bin));
    const int iz = static_cast<int>(std::floor((x.z() - z_lo) / bin));
    return ix < 0 || ix >= nx || iz < 0 || iz >= nz ? -1 : iz * nx + ix;
}

std::vector<std::int64_t> bin_solid_volume(const ParticleStore& s, const CrossSection& c)
{
    std::vector<std::int64_t> volume(static_cast<std::size_t>(c.num_bins()), 0);
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const int b = c.bin_of(s.x[i]);
        if (b >= 0) volume[static_cast<std::size_t>(b)] += std::llround(sphere_volume(s.radius[i]) / k_volume_quantum);
    }
    return volume;
}

std::vector<double> solid_fraction(const std::vector<std::int64_t>& volume, const CrossSection& c)
{
    std::vector<double> phi(volume.size());
    const double bin_volume = c.bin * c.bin * c.depth;
    for (std::size_t b = 0; b < volume.size(); ++b) phi[b] = static_cast<double>(volume[b]) * k_volume_quantum / bin_volume;
    return phi;
}

SurfacePoints free_surface_points(const std::vector<double>& phi, const CrossSection& c)
{
    auto at = [&](int ix, int iz) { return phi[static_cast<std::size_t>(iz) * c.nx + ix]; };
    // bulk solid fraction: median over columns of their densest bin
    std::vector<double> column_max;
    for (int ix = 0; ix < c.nx; ++ix) {
        double m = 0.0;
        for (int iz = 0; iz < c.nz; ++iz) m = std::max(m, at(ix, iz));
        if (m > 0.0) column_max.push_back(m);
    }
    SurfacePoints surface;
    if (column_max.size() < 3) return surface;
    std::nth_element(column_max.begin(), column_max.begin() + column_max.size() / 2, column_max.end());
    const double threshold = 0.5 * column_max[column_max.size() / 2];

    // surface height per column, scanning down from the top
    for (int ix = 0; ix < c.nx; ++ix) {
        for (int iz = c.nz - 1; iz >= 0; --iz) {
            if (!(at(ix, iz) >= threshold)) continue;
            const double z_here = c.z_lo + (iz + 0.5) * c.bin;
            double z = z_here;
            if (iz + 1 < c.nz) {  // interpolate phi between this bin and the one above
                const double above = at(ix, iz + 1), here = at(ix, iz);
                z = z_here + c.bin * (here - threshold) / (here - above);
            }
            surface.x.push_back(c.x_lo + (ix + 0.5) * c.bin);
            surface.z.push_back(z);
            break;
        }
    }
    return surface;
}

SurfaceFit fit_surface_points(const SurfacePoints& surface)
{
    const std::vector<double>& xs = surface.x;
    const std::vector<double>& zs = surface.z;
    SurfaceFit fit;
    if (xs.size() < 3) return fit;
    // the central half of the surface's extent
    const double x_min = xs.front(), x_max = xs.back();
    const double lo = x_min + 0.25 * (x_max - x_min), hi = x_max - 0.25 * (x_max - x_min);
    double n = 0.0, sx = 0.0, sz = 0.0, sxx = 0.0, sxz = 0.0;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        if (xs[k] < lo || xs[k] > hi) continue;
        n += 1.0;
        sx += xs[k];
        sz += zs[k];
        sxx += xs[k] * xs[k];
        sxz += xs[k] * zs[k];
    }
    const double denominator = n * sxx - sx * sx;
    if (n < 3.0 || !(denominator > 0.0)) return fit;
    fit.slope = (n * sxz - sx * sz) / denominator;
    fit.angle_deg = std::atan(std::abs(fit.slope)) * 180.0 / k_pi;
    fit.points = static_cast<int>(n);
    fit.valid = true;
    return fit;
}

double angle_of_repose_deg(const std::vector<std::int64_t>& volume, const CrossSection& section)
{
    const SurfaceFit fit = fit_free_surface(solid_fraction(volume, section), section);
    return fit.valid ? fit.angle_deg : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace wetdem::physics
