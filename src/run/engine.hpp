// engine.hpp -- the engine itself: run() (the checks) and evolve() (the steps from t = 0 to
// t_end, with every stage it runs): the definitions behind simulation.hpp's declarations.
//
// A problem file includes simulation.hpp, which only declares run() and evolve(); the engine
// is compiled once per dimension, into the library every problem links (src/run/engine_1d.cpp,
// engine_2d.cpp, engine_3d.cpp, built side by side), whatever physics the problem's scene
// switches on: the scene is a run-time value (scene.hpp). So an edit of a problem file
// recompiles the problem alone, and an edit of a module recompiles the three engine files.
//   rates.hpp         one evaluation of every rate
//   run_output.hpp    params.txt, the snapshots, conserved.dat
//   run_loop.hpp      the starting state and the steps to t_end
#pragma once

#include "run/rates.hpp"
#include "run/run_loop.hpp"
#include "run/run_output.hpp"
#include "run/simulation.hpp"

namespace shatter {

template <int D>
RunStats evolve(Particles<D>& p, const Box<D>& box, const Materials& materials, const RunOptions& opt,
                const Parameters& par, const StepObserver<D>& observe) {
    const double cpu_start = cpu_seconds_now();
    p.configure(run_field_options(p, box, opt));
    Leapfrog<D> integrator(opt.h_factor, opt.strength, opt.friction, &materials);
    RateEvaluation<D> rates(box, materials, opt);
    RunStats stats;
    stats.N = p.size();
    stats.bytes_per_particle = p.bytes_per_particle();
    const bool restarting = !opt.restart.empty();
    const RunState resumed = starting_state(p, integrator, rates, opt, par);
    // Every check on the input is above this line: only now is anything written.
    RunOutput<D> output(p.scene, opt, par, restarting ? &resumed : nullptr);
    RunLoop<D> loop(p, box, opt, integrator, rates, output, resumed, observe);
    if (restarting) {
        stats.initial = resumed.initial;
    } else {
        stats.initial = output.record_initial(p);
        output.snapshot(p, 0.0, loop.clock_at(0.0));
    }
    loop.run();
    const double step_cpu = loop.step_cpu() + rates.cpu;
    stats.steps = loop.steps();
    stats.updates = loop.updates();  // this run's, after a restart
    stats.cpu_seconds = cpu_seconds_now() - cpu_start;
    stats.step_cpu_seconds = step_cpu;
    stats.gravity_cpu_seconds = rates.gravity_cpu;
    stats.gravity_evaluations = rates.gravity_evaluations;
    stats.neighbour_cpu_seconds = rates.neighbour_cpu;
    stats.updates_per_second = step_cpu > 0.0 ? stats.updates / step_cpu : 0.0;
    stats.final = conserved_quantities(p, loop.t(), output.gravity());
    stats.pairs_per_particle = rates.pair_sum / rates.particle_evaluations;
    return stats;
}

// Evolves the scene with the kernel named in the options (params.txt is written once the
// input has passed every check).
template <int D>
RunStats run(Particles<D>& p, const Box<D>& box, const Materials& materials, const RunOptions& opt,
             const Parameters& par, const StepObserver<D>& observe) {
    check_scene(p.scene, D);
    check_particle_count<D>(p.scene, static_cast<double>(p.size()), opt.h_factor, "the scene");
    check_initial_state(p);
    check_materials(p, materials);
    check_modules(p, materials, opt);  // each module's (modules.hpp)
    check_solid_options(p, opt);
    check_snapshot_count(opt);
    if (opt.individual_steps && p.scene.self_gravity() && !opt.gravity_split.on()) {
        throw InputError("timestep=individual with self-gravity needs gravity on its own step (gravity_step > 0, "
                         "gravity_split.hpp): the tree would be walked for every particle on every substep; "
                         "or use timestep=global");
    }
    return evolve<D>(p, box, materials, opt, par, observe);
}

}  // namespace shatter
