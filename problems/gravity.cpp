// gravity.cpp -- static self-gravity: a particle sphere's accelerations and potentials
// against the analytic profile, and the tree against direct summation.
//
// What it shows: gravity.hpp on its own. Direct summation is the exact sum over the
// particles; the Barnes-Hut tree approximates it, with an error set by the opening angle
// theta and the multipole order, at a cost that grows as N log N instead of N^2.
// Run:      make gravity                        (uniform sphere, N ~ 1e4; plot plots/gravity.png)
//           build/gravity profile=plummer N=100000
// Set-up:   G = M = R = 1. `uniform`: N points uniformly in the sphere r < R (GSL mt19937,
//           `seed`, printed); analytic a = -G M r/R^3, phi = -G M (3R^2 - r^2)/(2R^3) inside.
//           `plummer`: a Plummer sphere of scale b = R/4, sampled by inverting its mass
//           profile M(r) ~ r^3/(r^2 + b^2)^(3/2), truncated at 10 b and carrying M; analytic
//           a = -G M(r) r/r^3, phi that of the truncated Plummer sphere.
//           Kernel softening with h = 1.2 (m/rho(r))^(1/3) from the analytic density.
// Measured: rms relative error of a against the analytic profile (particles between 0.1
//           and 0.9 of the radius that holds the mass, where softening and the edge do not
//           dominate) for direct summation; rms relative error of the tree against direct
//           summation for each theta, monopole and quadrupole, and the CPU seconds of each.
// Output:   output/gravity/{params.txt, profile.dat, tree.dat, result.txt}.
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "run/problem_name.hpp"
#include "physics/gravity.hpp"
#include "core/io.hpp"
#include "core/parameters.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters gravity_parameters() {
    Parameters par(problem_name);
    par.add_int("N", 10000, "-", "particles", between(10, 1000000));
    par.add_choice("profile", "uniform", {"uniform", "plummer"}, "mass profile");
    par.add_int("seed", 1, "-", "GSL mt19937 seed of the sampling", at_least(0));
    par.add_int("direct_max", 100000, "-", "largest N for direct summation (0: none)", between(0, 100000));
    par.add_text("thetas", "0.3,0.5,0.7,1.0", "opening angles of the tree, comma separated (at most 10, each in [0.1, 1.5])");
    par.add_int("leaf_size", 8, "-", "tree: particles per leaf at most", between(1, 64));
    par.add_int("group_size", 64, "-", "tree: particles per group walk at most (0: walk per particle)", between(0, 4096));
    par.add_text("out", problem_output_dir(), "output directory");
    return par;
}

// --- 2. the sphere ----------------------------------------------------------------
struct Sphere {
    std::vector<Vec<3>> x;
    std::vector<double> m, h;
    std::vector<Vec<3>> a_exact;
    std::vector<double> phi_exact;
    double r_in, r_out;  // the range where the comparison is made
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Sphere make_sphere(long N, bool plummer, unsigned long seed) {
    const double G = 1.0, M = 1.0, R = 1.0, b = 0.25 * R, r_cut = 10.0 * b;
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    std::printf("%s: sampling with GSL mt19937, seed %lu\n", problem_name, seed);
    Sphere s;
    const double m = M / static_cast<double>(N);
    // Plummer truncated at r_cut: mass fraction inside r_cut
    const double f_cut = std::pow(r_cut, 3) / std::pow(r_cut * r_cut + b * b, 1.5);
    const double M_total = M;  // the particles carry M
    for (long k = 0; k < N; ++k) {
        double r;
        if (plummer) {  // M(r)/M = X  ->  r = b / sqrt(X^(-2/3) - 1), X uniform in (0, f_cut)
            const double X = f_cut * gsl_rng_uniform_pos(rng);
            r = b / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
        } else {
            r = R * std::cbrt(gsl_rng_uniform(rng));
        }
        const double z = 2.0 * gsl_rng_uniform(rng) - 1.0, phi = 2.0 * std::numbers::pi * gsl_rng_uniform(rng);
        const double rho_xy = std::sqrt(1.0 - z * z);
        s.x.push_back(r * Vec<3>(rho_xy * std::cos(phi), rho_xy * std::sin(phi), z));
        s.m.push_back(m);
        double enclosed, rho, potential;
        if (plummer) {
            enclosed = M_total / f_cut * std::pow(r, 3) / std::pow(r * r + b * b, 1.5);
            rho = 3.0 * M_total / f_cut / (4.0 * std::numbers::pi * b * b * b) * std::pow(1.0 + r * r / (b * b), -2.5);
            // phi of the truncated sphere: the full Plummer sphere (mass M/f_cut) minus its
            // shell beyond r_cut, whose potential inside is -G (M/f_cut) b^2/(r_cut^2 + b^2)^(3/2)
            const double M_full = M_total / f_cut;
            potential = -G * M_full / std::sqrt(r * r + b * b) +
                        G * M_full * b * b / std::pow(r_cut * r_cut + b * b, 1.5);
        } else {
            enclosed = M_total * std::pow(r / R, 3);
            rho = 3.0 * M_total / (4.0 * std::numbers::pi * R * R * R);
            potential = -G * M_total * (3.0 * R * R - r * r) / (2.0 * R * R * R);
        }
        s.h.push_back(1.2 * std::cbrt(m / rho));
        s.a_exact.push_back(r > 0.0 ? Vec<3>(-G * enclosed / (r * r * r) * s.x.back()) : Vec<3>::Zero());
        s.phi_exact.push_back(potential);
    }
    gsl_rng_free(rng);
    // compare where the mass fraction is between 0.1 and 0.9 (radii from the profile)
    if (plummer) {
        const auto radius_of = [&](double X) { return b / std::sqrt(std::pow(X * f_cut, -2.0 / 3.0) - 1.0); };
        s.r_in = radius_of(0.1);
        s.r_out = radius_of(0.9);
    } else {
        s.r_in = R * std::cbrt(0.1);
        s.r_out = R * std::cbrt(0.9);
    }
    return s;
}

double rms_relative(const std::vector<Vec<3>>& a, const std::vector<Vec<3>>& ref, const Sphere& s, bool in_range) {
    double sum = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double r = s.x[i].norm();
        if (in_range && (r < s.r_in || r > s.r_out)) continue;
        sum += (a[i] - ref[i]).squaredNorm() / ref[i].squaredNorm();
        ++count;
    }
    return std::sqrt(sum / static_cast<double>(count));
}

// "0.3,0.5" -> {0.3, 0.5}: at most 10 opening angles, each a decimal number in [0.1, 1.5].
std::vector<double> parse_list(const std::string& text) {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string word = text.substr(start, comma - start);
        double theta = 0.0;
        const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), theta);
        if (word.empty() || ec != std::errc() || ptr != word.data() + word.size() || !(theta >= 0.1 && theta <= 1.5)) {
            throw InputError("thetas: '" + word.substr(0, 40) + "' is not an angle; allowed: numbers in [0.1, 1.5], comma separated");
        }
        values.push_back(theta);
        start = comma + 1;
    }
    if (values.size() > 10) throw InputError("thetas: more than 10 opening angles");
    return values;
}

// One evaluation of the sphere's gravity: every particle's acceleration and potential, and its CPU time.
struct Field {
    std::vector<Vec<3>> a;
    std::vector<double> phi;
    double seconds = std::nan("");  // NaN: not timed (direct summation not run)
};

// What section 3 measured: direct summation (if N <= direct_max), the tree's last evaluation, the
// tree's rms error and CPU seconds at theta = 0.5 (quadrupole; NaN: 0.5 not among the angles), its cells.
struct GravityRuns {
    bool do_direct = false;
    Field direct, tree;
    double error_at_half = std::nan(""), seconds_at_half = std::nan("");
    std::size_t cells = 0;
};

// The tree's options: G = 1, kernel softening, the leaf and group sizes.
GravityOptions gravity_options(const Parameters& par) {
    GravityOptions o;
    o.G = 1.0;
    o.softening = Softening::kernel;
    o.leaf_size = static_cast<int>(par.integer("leaf_size"));
    o.group_size = static_cast<int>(par.integer("group_size"));
    return o;
}

// Direct summation over the sphere, timed.
Field direct_summation(const Sphere& s, const GravityOptions& o) {
    Field direct;
    const auto t0 = std::chrono::steady_clock::now();
    direct_gravity<3>(s.x, s.m, s.h, o, direct.a, direct.phi);
    direct.seconds = seconds_since(t0);
    return direct;
}

// Direct summation, then the tree for each theta, monopole and quadrupole, against it: tree.dat.
GravityRuns run_direct_and_tree(const Parameters& par, const Sphere& s, const std::vector<double>& thetas) {
    const long N = par.integer("N");
    GravityOptions o = gravity_options(par);
    GravityRuns runs;
    runs.do_direct = N <= par.integer("direct_max");
    const bool do_direct = runs.do_direct;
    if (do_direct) runs.direct = direct_summation(s, o);
    const double direct_seconds = runs.direct.seconds;
    GravityTree<3> tree;
    AtomicFile table(par.text("out") + "/tree.dat");
    table.stream() << "# gravity tree against direct summation, " << par.text("profile") << " sphere, N = " << N
                   << "\n" << column_legend({"theta", "rms relative error monopole", "CPU s monopole",
                                             "rms relative error quadrupole", "CPU s quadrupole",
                                             "CPU s direct"});
    for (double theta : thetas) {
        double err[2], seconds[2];
        for (int quad = 0; quad < 2; ++quad) {
            o.theta = theta;
            o.quadrupole = quad == 1;
            const auto t0 = std::chrono::steady_clock::now();
            tree_gravity<3>(s.x, s.m, s.h, o, runs.tree.a, runs.tree.phi, tree);
            seconds[quad] = seconds_since(t0);
            err[quad] = do_direct ? rms_relative(runs.tree.a, runs.direct.a, s, false) : std::nan("");
        }
        table.stream() << theta << ' ' << err[0] << ' ' << seconds[0] << ' ' << err[1] << ' ' << seconds[1] << ' '
                       << direct_seconds << '\n';
        std::printf("theta %.2f: rms error monopole %.3e (%.3f s), quadrupole %.3e (%.3f s); direct %.3f s\n", theta,
                    err[0], seconds[0], err[1], seconds[1], direct_seconds);
        if (std::abs(theta - 0.5) < 1e-12) runs.error_at_half = err[1], runs.seconds_at_half = seconds[1];
    }
    table.commit();
    runs.cells = tree.cell_count();
    return runs;
}

// profile.dat: |a| and phi of every (at most ~5000) particle against the analytic profile.
void write_profile(const Parameters& par, const Sphere& s, const Field& reference) {
    const std::vector<double>& potential = reference.phi;
    AtomicFile profile(par.text("out") + "/profile.dat");
    profile.stream() << "# gravity: " << par.text("profile") << " sphere, N = " << par.integer("N") << "\n"
                     << column_legend({"r", "|a| SPH (direct)", "|a| analytic", "phi SPH", "phi analytic"});
    const std::size_t stride = std::max<std::size_t>(1, s.x.size() / 5000);
    for (std::size_t i = 0; i < s.x.size(); i += stride) {
        profile.stream() << s.x[i].norm() << ' ' << reference.a[i].norm() << ' ' << s.a_exact[i].norm() << ' '
                         << potential[i] << ' ' << s.phi_exact[i] << '\n';
    }
    profile.commit();
}

// The result line, into out/result.txt and on stdout.
void write_gravity_result(const Parameters& par, const GravityRuns& runs, double analytic_error) {
    const double error_at_half = runs.error_at_half, seconds_at_half = runs.seconds_at_half;
    const double direct_seconds = runs.direct.seconds;
    // The line has what was measured: the tree's error and speed-up at theta = 0.5 only if
    // 0.5 was among the angles and direct summation ran.
    char line[512];
    std::snprintf(line, sizeof line, "result: problem=gravity profile=%s N=%ld a_err_analytic=%.6e",
                  par.text("profile").c_str(), par.integer("N"), analytic_error);
    std::string text = line;
    if (runs.do_direct && std::isfinite(error_at_half)) {
        std::snprintf(line, sizeof line, " tree_err_theta05=%.6e tree_s_theta05=%.6e direct_s=%.6e speedup_theta05=%.6e",
                      error_at_half, seconds_at_half, direct_seconds, direct_seconds / seconds_at_half);
        text += line;
    }
    text += " cells=" + show(runs.cells);
    write_result_line(par.text("out"), text);
}

int gravity(const Parameters& par) {
    const long N = par.integer("N");
    const bool plummer = par.text("profile") == "plummer";
    const std::vector<double> thetas = parse_list(par.text("thetas"));
    const std::string out = par.text("out");
    prepare_output_directory(out);  // every input is checked above
    const Sphere s = make_sphere(N, plummer, static_cast<unsigned long>(par.integer("seed")));
    par.write(out + "/params.txt");

    // --- 3. direct summation (the reference) and the tree for each theta -------------
    const GravityRuns runs = run_direct_and_tree(par, s, thetas);

    // --- 4. compare with the analytic profile -----------------------------------------
    const Field& reference = runs.do_direct ? runs.direct : runs.tree;
    write_profile(par, s, reference);
    const double analytic_error = rms_relative(reference.a, s.a_exact, s, true);
    write_gravity_result(par, runs, analytic_error);
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = gravity_parameters();
        if (!par.parse(argc, argv)) return;
        gravity(par);
    });
}
