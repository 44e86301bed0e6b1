// run_options.cpp -- the bodies of run_options.hpp (what each does: the comments there).
#include "run/run_options.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/io.hpp"
#include "core/kernels.hpp"
#include "physics/modules.hpp"

namespace shatter {

void add_run_parameters(Parameters& par, const RunDefaults& d) {
    const std::string set_by = d.end_time_by.empty() ? "" : " (set by " + d.end_time_by + " here: not to be given)";
    par.add_real("t_end", d.t_end, "s", "end time" + set_by, between(1e-12, 1e12));
    par.add_real("dt_out", d.dt_out, "s", "time between snapshots" + set_by, between(1e-12, 1e12));
    par.add_text("out", d.out, "output directory");
    par.add_choice("kernel", "cubic", kernel_names(), "smoothing kernel (support 2h)");
    par.add_real("h_factor", d.h_factor, "1", "h = h_factor (m/rho)^(1/D)", between(0.8, 4.0));
    par.add_choice("h_evolution", "density", {"density", "divergence"},
                   "h from the density, or evolved with dh/dt = -(h/(D rho)) drho/dt");
    par.add_real("h_min_ratio", 0.05, "1", "lower bound of h / smallest initial h", between(1e-4, 1.0));
    par.add_real("h_max_ratio", 5.0, "1", "upper bound of h / largest initial h", between(1.0, 1e4));
    par.add_real("rho_min_ratio", 1e-2, "1", "density floor / smallest initial density", between(0.0, 1.0));
    par.add_real("alpha_visc", d.alpha_visc, "1", "artificial viscosity alpha", between(0.0, 10.0));
    par.add_real("beta_visc", d.beta_visc, "1", "artificial viscosity beta", between(0.0, 20.0));
    par.add_choice("viscosity_speed", d.viscosity_speed, {"longitudinal", "bulk"},
                   "sound speed in the viscosity of a solid: c_L = sqrt(c^2 + 4G/(3 rho)) or the "
                   "bulk c of the EOS (Benz & Asphaug 1994); gases: c");
    par.add_bool("balsara", d.balsara, "Balsara switch on the artificial viscosity");
    par.add_bool("alpha_switch", d.alpha_switch, "alpha per particle, rising in compression and decaying "
                 "to alpha_min (Morris & Monaghan 1997; viscosity.hpp eq. H13); alpha_visc is its alpha_max");
    par.add_real("alpha_min", d.alpha_min, "1", "alpha_switch: the floor of alpha", between(0.0, 10.0));
    par.add_real("alpha_decay", 0.1, "1", "alpha_switch: l of the decay time tau = h/(l c)", between(1e-3, 1.0));
    par.add_choice("gradient", d.gradient, {"normalised", "standard", "corrected"},
                   "kernel gradient: normalised (gradients.hpp eq. H6), the plain SPH one, or "
                   "corrected (eq. H12, solids only)");
    // (not in the time-step limit: at alpha_u = 5 the 2-D blast is unstable at once)
    par.add_real("alpha_u", d.alpha_u, "1", "artificial conductivity (Price 2008), 0 = off", between(0.0, 2.0));
    par.add_real("courant", d.courant, "1", "Courant factor C_cour", between(1e-3, 2.0));
    par.add_real("accel_factor", 0.25, "1", "acceleration step factor C_acc", between(1e-3, 2.0));
    par.add_real("rate_factor", 0.25, "1", "rate limiter factor C_rate", between(1e-3, 2.0));
    par.add_choice("timestep", "global", {"global", "individual"},
                   "every particle on the smallest step, or each on its own power-of-two step (integrator.hpp)");
    par.add_bool("step_limiter", true, "individual steps: a step at most 4x the neighbours' smallest, and "
                 "neighbours woken (Saitoh & Makino 2009)");
    par.add_int("step_levels", 20, "-", "individual steps: a block spans at most 2^step_levels of its smallest step",
                between(0, 40));
    par.add_real("u_floor", 0.0, "J/kg", "floor of the limiter on u (0: u not limited)", between(0.0, 1e15));
    par.add_int("conserved_every", 10, "steps", "steps between rows of conserved.dat", between(1, 1e9));
    par.add_int("inject_nan_step", 0, "steps", "debug: set a velocity to NaN at this step (0: never)",
                between(0, 1e9));
    par.add_int("max_steps", 1000000, "steps",
                "refuse a run that needs more steps (at its first time step), stop one that takes more",
                between(1, 1e10));
    par.add_int("max_snapshots", 1000, "-", "refuse a run whose t_end/dt_out asks for more snapshots",
                between(1, 100000));
    par.add_real("max_cpu_s", 0.0, "s", "stop the run after this much CPU time (0: no limit)", between(0.0, 1e9));
    par.add_bool("quiet", false, "no progress line (t / t_end, step, dt, updates/s, ETA every few seconds)");
    par.add_real("progress_every", 5.0, "s", "wall time between progress lines", between(1e-3, 1e6));
    par.add_bool("vtk", false, "also write each snapshot as snap_NNNN.vtp (VTK XML polydata, binary) and the time series snapshots.pvd, for ParaView");
    par.add_text("restart", "none", "continue from this snapshot (output/NAME/snap_NNNN.dat, its .state beside it), or none");
    add_module_parameters(par);  // those every problem has (modules.hpp)
    for (const char* key : {"t_end", "dt_out", "out", "restart", "quiet", "progress_every", "vtk", "max_steps",
                            "max_snapshots", "max_cpu_s", "conserved_every"}) {
        par.mark_run_control(key);
    }
}

GradientForm gradient_form(const std::string& name) {
    if (name == "standard") return GradientForm::standard;
    if (name == "corrected") return GradientForm::corrected;
    return GradientForm::normalised;
}

RunOptions read_run_options(const Parameters& par, const std::string& problem) {
    RunOptions o;
    o.problem = problem;
    o.parameters = &par;
    o.out = par.text("out");
    o.t_end = par.real("t_end");
    o.dt_out = par.real("dt_out");
    o.kernel = par.text("kernel");
    o.h_factor = par.real("h_factor");
    o.evolve_h = par.text("h_evolution") == "divergence";
    o.h_min_ratio = par.real("h_min_ratio");
    o.h_max_ratio = par.real("h_max_ratio");
    o.rho_min_ratio = par.real("rho_min_ratio");
    ViscosityOptions& visc = o.hydro.viscosity;
    visc.alpha = par.real("alpha_visc");
    visc.beta = par.real("beta_visc");
    visc.balsara = par.flag("balsara");
    visc.alpha_switch = par.flag("alpha_switch");
    visc.alpha_min = par.real("alpha_min");
    visc.alpha_decay = par.real("alpha_decay");
    if (visc.alpha_switch && visc.alpha_min > visc.alpha) {
        std::ostringstream s;
        s << "alpha_min = " << visc.alpha_min << " is above alpha_visc = " << visc.alpha << ", the switch's alpha_max";
        throw InputError(s.str());
    }
    visc.alpha_u = par.real("alpha_u");
    visc.speed = par.text("viscosity_speed") == "bulk" ? ViscositySpeed::bulk : ViscositySpeed::longitudinal;
    o.hydro.gradient = gradient_form(par.text("gradient"));
    o.step.courant = par.real("courant");
    o.step.acceleration = par.real("accel_factor");
    o.step.rate = par.real("rate_factor");
    o.individual_steps = par.text("timestep") == "individual";
    o.blocks.limiter = par.flag("step_limiter");
    o.blocks.levels = static_cast<int>(par.integer("step_levels"));
    o.u_floor = par.real("u_floor");
    o.conserved_every = par.integer("conserved_every");
    o.inject_nan_step = par.integer("inject_nan_step");
    o.max_steps = par.integer("max_steps");
    o.max_snapshots = par.integer("max_snapshots");
    o.max_cpu_s = par.real("max_cpu_s");
    o.quiet = par.flag("quiet");
    o.progress_every_s = par.real("progress_every");
    o.vtk = par.flag("vtk");
    o.restart = par.text("restart") == "none" ? "" : par.text("restart");
    return o;
}

void check_snapshot_count(const RunOptions& opt) {
    const double count = std::ceil(opt.t_end / opt.dt_out * (1.0 - 1e-12)) + 1.0;
    if (count <= static_cast<double>(opt.max_snapshots)) return;
    std::ostringstream s;
    s << "t_end / dt_out = " << opt.t_end << " s / " << opt.dt_out << " s asks for " << count
      << " snapshots, more than max_snapshots = " << opt.max_snapshots << ": raise dt_out or max_snapshots";
    throw InputError(s.str());
}

void check_run_limits(const RunOptions& opt, long step, double t, double dt, double cpu) {
    std::ostringstream s;
    if (step > opt.max_steps) {
        s << "stopped at step " << step << ", t = " << t << " s of t_end = " << opt.t_end << " s (dt = " << dt
          << " s): more than max_steps = " << opt.max_steps << "; the snapshots written so far are kept";
        throw RunError(s.str());
    }
    if (opt.max_cpu_s > 0.0 && cpu > opt.max_cpu_s) {
        s << "stopped after " << cpu << " s of CPU time, past max_cpu_s = " << opt.max_cpu_s << ", at t = " << t
          << " s of t_end = " << opt.t_end << " s (step " << step << "); the snapshots written so far are kept";
        throw RunError(s.str());
    }
}

void print_result(const RunOptions& opt, const RunStats& s,
                  const std::vector<std::pair<std::string, double>>& errors,
                  const std::vector<std::pair<std::string, std::string>>& labels) {
    char buffer[256];  // the longest line below is ~150 characters
    std::string line = "result: problem=" + opt.problem;
    for (const auto& [k, v] : labels) line += " " + k + "=" + v;
    for (const auto& [k, v] : errors) {
        std::snprintf(buffer, sizeof buffer, " %s=%.6e", k.c_str(), v);
        line += buffer;
    }
    std::snprintf(buffer, sizeof buffer,
                  " particles=%zu steps=%ld updates=%.6e cpu_s=%.4f updates_per_s=%.4e bytes_per_particle=%.0f"
                  " pairs_per_particle=%.1f", s.N, s.steps, s.updates, s.cpu_seconds, s.updates_per_second,
                  s.bytes_per_particle, s.pairs_per_particle);
    line += buffer;
    write_result_line(opt.out, line);
}

}  // namespace shatter
