// run_options.hpp -- the options every run has: what a problem passes to run(), the
// parameters they are read from, the limits a run is held to, its progress line and the
// result line it ends with. (The bodies of the functions: run_options.cpp, compiled once
// into the library.)
//
// Common parameters (key=value):
//   t_end [s], dt_out [s]        end time and snapshot interval
//   out                          output directory (params.txt, snap_NNNN.dat, conserved.dat)
//   kernel                       cubic | wendland2 | wendland4
//   h_factor [1]                 h = h_factor (m/rho)^(1/D) at t = 0 (and always, if
//   h_evolution                  = density; or evolved by dh/dt if = divergence)
//   h_min_ratio, h_max_ratio [1] bounds on h relative to the smallest / largest initial h
//                                (h_max also below a quarter of the shortest periodic axis)
//   rho_min_ratio [1]            density floor (vacuum) relative to the smallest initial rho
//   alpha_visc, beta_visc [1], balsara   artificial viscosity (hydro.hpp)
//   alpha_switch, alpha_min, alpha_decay [1]  its switch (viscosity.hpp eq. H13)
//   alpha_u [1]                  artificial conductivity (viscosity.hpp eq. H7), 0 = off
//   gradient                     normalised (gradients.hpp eq. H6, default) | standard |
//                                corrected (eq. H12; strength scenes only)
//   courant, accel_factor, rate_factor [1], u_floor [J/kg]   step control (timestep.hpp)
//   timestep                     global (every particle on the smallest step) | individual
//                                (block steps, block_steps.hpp; with self-gravity only
//                                inside gravity steps of their own, gravity_split.hpp)
//   step_limiter, step_levels    individual steps: the limiter (Saitoh & Makino 2009) and
//                                the most levels a block spans at its start
//   conserved_every              steps between rows of conserved.dat
//   max_snapshots                refuse a run whose t_end / dt_out asks for more snapshots
//   max_steps                    refuse a run whose first time step puts t_end more than
//                                max_steps steps away (exit 2, nothing written); stop a run
//                                that reaches max_steps (exit 3)
//   vtk                          also write every snapshot as snap_NNNN.vtp and snapshots.pvd (ParaView)
//   restart                      continue from a snapshot, bit for bit (restart.hpp):
//                                restart=output/NAME/snap_NNNN.dat reads snap_NNNN.state,
//                                which every snapshot is written with
//   quiet, progress_every [s]    no progress line; otherwise one every progress_every
//                                seconds of wall time (5): t / t_end, step, dt and its
//                                limiter, updates/s, ETA (individual steps: a step is a
//                                substep, an update an active particle's step)
//   max_cpu_s [s]                stop a run once the process has used this much CPU time,
//                                set-up included (exit 3), 0 = no limit
//   inject_nan_step              debugging aid for the guard: at this step the velocity
//                                of the middle particle is set to NaN (0 = never)
#pragma once

#include <chrono>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "physics/damage.hpp"
#include "run/diagnostics.hpp"
#include "physics/friction.hpp"
#include "physics/gravity.hpp"
#include "time/gravity_split.hpp"
#include "sph/hydro.hpp"
#include "time/integrator.hpp"
#include "core/parameters.hpp"
#include "physics/strength.hpp"

namespace shatter {

struct RunOptions {
    std::string problem, out;
    double t_end = 1.0, dt_out = 1.0;
    std::string kernel = "cubic";
    double h_factor = 1.2, h_min_ratio = 0.05, h_max_ratio = 5.0, rho_min_ratio = 1e-2;
    bool evolve_h = false;        // h by dh/dt (h_evolution=divergence), else from the density
    HydroOptions hydro;           // viscosity, conductivity, gradient form (hydro.hpp)
    StrengthParameters strength;  // strength scenes: set by the problem (G, Y0, u_melt)
    FrictionParameters friction;  // friction scenes: set by the problem (friction.hpp)
    DamageParameters damage;      // damage scenes: read_damage_parameters (damage.hpp)
    double alpha_step = 0.01;     // porosity scenes: the largest change of alpha in a step
    bool compaction_damage = false;  // porosity scenes with damage: damage from crushing (porosity.hpp P8)
    double external_g = 0.0;      // external_gravity scenes: g [m/s^2] along -y (2-D), -z (3-D)
    GravityOptions self_gravity;  // self-gravity scenes (gravity.hpp): G, softening, theta
    GravitySplit gravity_split;   // self-gravity scenes: gravity on its own step (gravity_split.hpp)
    StepControl step;
    bool individual_steps = false;  // timestep=individual: block steps (block_steps.hpp)
    BlockOptions blocks;            // their limiter and the levels of a block
    double u_floor = 0.0;         // floor of the limiter on u [J/kg]; 0: u not limited
    long conserved_every = 10;
    long inject_nan_step = 0;
    long max_steps = 1000000;
    long max_snapshots = 1000;
    double max_cpu_s = 0.0;  // 0: no limit
    bool verbose = true;     // a line at every snapshot
    bool quiet = false;      // no progress line (quiet=true)
    bool vtk = false;        // each snapshot also as a VTK file for ParaView (vtk=true)
    double progress_every_s = 5.0;  // wall seconds between progress lines
    std::string restart;     // a snapshot to continue from (restart.hpp), or none
    const Parameters* parameters = nullptr;  // the run's: a module's own keys (module.hpp)
};

// Defaults a problem chooses for the common parameters. Every member has a default, so a
// problem names only those it changes, in any order: `RunDefaults d; d.t_end = 0.2;` or
// designated initialisers (C++20 wants those in the order declared here).
struct RunDefaults {
    double t_end = 1.0, dt_out = 1.0;
    std::string out = "output/run";
    double h_factor = 1.2;
    double courant = 0.3;
    bool balsara = false;
    bool alpha_switch = false;  // the viscosity switch (viscosity.hpp eq. H13)
    double alpha_min = 0.1;
    double alpha_u = 0.0;
    std::string gradient = "normalised";
    double alpha_visc = 1.0, beta_visc = 2.0;
    std::string viscosity_speed = "longitudinal";
    std::string end_time_by = "";  // a problem's own key that sets t_end and dt_out (which it then refuses)
};

void add_run_parameters(Parameters& par, const RunDefaults& d);

GradientForm gradient_form(const std::string& name);

RunOptions read_run_options(const Parameters& par, const std::string& problem);

struct RunStats {
    std::size_t N = 0;
    long steps = 0;                 // steps (individual time steps: substeps)
    double updates = 0.0;           // particle-updates: N per step, or the active ones per substep
    double cpu_seconds = 0.0;       // whole evolution, output included
    double step_cpu_seconds = 0.0;  // steps only (neighbours, rates, integration)
    double gravity_cpu_seconds = 0.0;  // of which self-gravity (self-gravity scenes)
    long gravity_evaluations = 0;      // evaluations of the field (fewer than steps with gravity_step > 0)
    double neighbour_cpu_seconds = 0.0;  // of which the neighbour search
    double updates_per_second = 0.0;
    double bytes_per_particle = 0.0;
    double pairs_per_particle = 0.0;  // mean over the run's rate evaluations
    Conserved initial, final;
};

inline double cpu_seconds_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Stage: refuses a run whose snapshots would be more than max_snapshots.
void check_snapshot_count(const RunOptions& opt);

// Stage: the limits a running run can reach: max_steps and max_cpu_s (RunError, exit 3).
void check_run_limits(const RunOptions& opt, long step, double t, double dt, double cpu);

// The progress line of a long run: at most every `every` seconds of wall time, t / t_end,
// the step, dt and what limits it, particle-updates per second since the last line, and
// the time left at the mean rate of simulated time so far (a plain estimate: it is low
// where the step shrinks later, as in a collapse).
class ProgressLine {
public:
    using Clock = std::chrono::steady_clock;
    ProgressLine(double every, double t_start) : every_(every), t_start_(t_start), start_(Clock::now()), last_(start_) {}
    void update(const RunOptions& opt, double t, long step, const TimeStep& ts, double updates) {
        const Clock::time_point now = Clock::now();
        const double since = std::chrono::duration<double>(now - last_).count();
        if (opt.quiet || since < every_) return;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double rate = (updates - last_updates_) / since;
        const double eta = t > t_start_ ? elapsed * (opt.t_end - t) / (t - t_start_) : 0.0;
        std::printf("%s: progress t/t_end = %.4f  step %ld  dt = %.3g s (%s)  %.3g updates/s  ETA %.0f s\n",
                    opt.problem.c_str(), t / opt.t_end, step, ts.dt, ts.limited_by, rate, eta);
        last_ = now;
        last_updates_ = updates;
    }

private:
    double every_, t_start_;
    Clock::time_point start_, last_;
    double last_updates_ = 0.0;
};

// The one machine-readable line every problem ends with, also stored as result.txt. A
// value that is not finite makes the run a failure (RunError, exit 3; no result.txt).
void print_result(const RunOptions& opt, const RunStats& s,
                  const std::vector<std::pair<std::string, double>>& errors,
                  const std::vector<std::pair<std::string, std::string>>& labels = {});

}  // namespace shatter
