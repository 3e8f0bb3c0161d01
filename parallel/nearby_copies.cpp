#include "parallel/nearby_copies.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::parallel {

void ranks_within_reach(const Vec3& x, double reach, const CellGrid& grid, const std::vector<int>& cell_owner, int me,
                        std::vector<int>& ranks)
{
    ranks.clear();
    const std::array<int, 3>& n = grid.dims();
    std::array<int, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
        const double h = grid.cell_size()[k];
        lo[k] = static_cast<int>(std::floor((x[k] - reach - grid.lo()[k]) / h));
        hi[k] = static_cast<int>(std::floor((x[k] + reach - grid.lo()[k]) / h));
        if (grid.periodic()[k]) {
            if (hi[k] - lo[k] >= n[k]) {  // the cube spans the whole period
                lo[k] = 0;
                hi[k] = n[k] - 1;
            }
        } else {  // a point outside the box belongs to the nearest boundary cell
            lo[k] = std::clamp(lo[k], 0, n[k] - 1);
            hi[k] = std::clamp(hi[k], 0, n[k] - 1);
        }
    }
    auto wrapped = [&](int c, int k) { return grid.periodic()[k] ? ((c % n[k]) + n[k]) % n[k] : c; };
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
        for (int cy = lo[1]; cy <= hi[1]; ++cy)
            for (int cx = lo[0]; cx <= hi[0]; ++cx) {
                const int owner = cell_owner[static_cast<std::size_t>(
                    grid.index({wrapped(cx, 0), wrapped(cy, 1), wrapped(cz, 2)}))];
                if (owner != me && std::find(ranks.begin(), ranks.end(), owner) == ranks.end()) ranks.push_back(owner);
            }
    std::sort(ranks.begin(), ranks.end());
}

}  // namespace wetdem::parallel
