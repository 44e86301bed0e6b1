// compare.hpp -- measuring a run against its reference: radial profiles, L1 errors, a
// median, the radius of a front, and tables of an exact solution for the plots.
//
//   radial_profile   the mean of a particle quantity in equal bins of r in [0, r_max)
//   shell_l1         L1 of a binned profile against an exact q(r), weighted by the shell
//                    volume r^(D-1) dr, over r < r_cut: a volume average that does not
//                    use the particles' own volumes m/rho (a particle at the density floor
//                    would count with up to 1000x its share)
//   particle_l1      (1/N) sum_i |q_i - q_exact(x_i)| / scale over a set of particles: the
//                    all-particle error other codes quote for the same problem
//   front_radius     the outermost radius where a binned profile falls through half way
//                    between its peak and the ambient value (searched from outside, so
//                    that noise inside cannot capture it)
//   median           of a list of numbers
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/io.hpp"

namespace shatter {

struct RadialProfile {
    double dr = 0.0;
    std::vector<double> mean;   // the mean in bin b (0 where the bin is empty)
    std::vector<long> count;    // particles in bin b
    double centre(std::size_t b) const { return (static_cast<double>(b) + 0.5) * dr; }
};

inline RadialProfile radial_profile(const std::vector<double>& r, const std::vector<double>& q, int bins,
                                    double r_max) {
    RadialProfile p;
    p.dr = r_max / bins;
    p.mean.assign(bins, 0.0);
    p.count.assign(bins, 0);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const int b = static_cast<int>(r[i] / r_max * bins);
        if (b < bins) {
            p.mean[b] += q[i];
            ++p.count[b];
        }
    }
    for (int b = 0; b < bins; ++b) p.mean[b] = p.count[b] > 0 ? p.mean[b] / static_cast<double>(p.count[b]) : 0.0;
    return p;
}

template <class Exact>
double shell_l1(const RadialProfile& p, Exact&& exact, double r_cut, int D) {
    double volume = 0.0, err = 0.0;
    for (std::size_t b = 0; b < p.mean.size() && p.centre(b) < r_cut; ++b) {
        const double shell = std::pow(p.centre(b), D - 1) * p.dr;
        volume += shell;
        err += shell * std::abs(p.mean[b] - exact(p.centre(b)));
    }
    return volume > 0.0 ? err / volume : 0.0;
}

inline double particle_l1(const std::vector<double>& q, const std::vector<double>& q_exact, double scale) {
    double err = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) err += std::abs(q[i] - q_exact[i]);
    return q.empty() ? 0.0 : err / (static_cast<double>(q.size()) * scale);
}

inline double front_radius(const RadialProfile& p, double ambient) {
    const auto peak = std::max_element(p.mean.begin(), p.mean.end()) - p.mean.begin();
    const double half = 0.5 * (p.mean[peak] + ambient);
    for (auto b = static_cast<long>(p.mean.size()) - 2; b >= 0; --b) {
        if (p.mean[b] >= half && p.mean[b + 1] < half) {  // linear between bin centres
            return (static_cast<double>(b) + 0.5 + (p.mean[b] - half) / (p.mean[b] - p.mean[b + 1])) * p.dr;
        }
    }
    return p.centre(static_cast<std::size_t>(peak));
}

inline double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
    if (values.size() % 2) return values[mid];
    const double upper = values[mid];
    return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

// A table of an exact solution: `samples` + 1 rows at x = a .. b, each row f(x) (a vector
// of column values), with a title line and the column legend.
template <class Row>
void write_exact_table(const std::string& path, const std::string& title, const std::vector<std::string>& names,
                       double a, double b, int samples, Row&& row) {
    AtomicFile file(path);
    file.stream() << "# " << title << "\n" << column_legend(names);
    for (int i = 0; i <= samples; ++i) {
        const double x = a + (b - a) * i / samples;
        file.stream() << x;
        for (double value : row(x)) file.stream() << ' ' << value;
        file.stream() << '\n';
    }
    file.commit();
}

}  // namespace shatter
