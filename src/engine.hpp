// engine.hpp -- the engine itself: run() (the checks) and evolve() (the steps from t = 0 to
// t_end, with every stage it runs): the definitions behind simulation.hpp's declarations.
//
// A problem file includes simulation.hpp, which only declares run() and evolve(), and lists its
// scenes in problems/NAME.scenes.hpp; the Makefile compiles the engine for those scenes
// once, from src/engine/scenes.cpp, into build/obj/engines/NAME.o (the disruption's in two
// halves, NAME.0.o and NAME.1.o, built side by side), which every problem including that
// header links. So an edit of a problem file recompiles the problem, not the engine, and an
// edit of a module recompiles the engines, not the problems' set-up.
// A test (or a problem without a scenes header) includes this file instead, and the compiler
// instantiates the engine for its scenes in place.
//   rates.hpp         one evaluation of every rate
//   run_output.hpp    params.txt, the snapshots, conserved.dat
//   run_loop.hpp      the starting state and the steps to t_end
#pragma once

#include <cstddef>
#include <tuple>
#include <utility>

#include "rates.hpp"
#include "run_loop.hpp"
#include "run_output.hpp"
#include "simulation.hpp"

namespace shatter {

template <class Scene>
RunStats evolve(Particles<Scene>& p, const Box<Scene::dim>& box, const typename Scene::Eos& eos,
                const RunOptions& opt, const Parameters& par, const StepObserver<Scene>& observe) {
    const double cpu_start = cpu_seconds_now();
    p.configure(run_field_options(p, box, opt));
    Leapfrog<Scene> integrator(opt.h_factor, opt.strength, opt.friction, &eos);
    RateEvaluation<Scene> rates(box, eos, opt);
    RunStats stats;
    stats.N = p.size();
    stats.bytes_per_particle = p.bytes_per_particle();
    const bool restarting = !opt.restart.empty();
    const RunState resumed = starting_state(p, integrator, rates, opt, par);
    // Every check on the input is above this line: only now is anything written.
    RunOutput<Scene> output(opt, par, restarting ? &resumed : nullptr);
    RunLoop<Scene> loop(p, box, opt, integrator, rates, output, resumed, observe);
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
template <class Scene>
RunStats run(Particles<Scene>& p, const Box<Scene::dim>& box, const typename Scene::Eos& eos,
             const RunOptions& opt, const Parameters& par, const StepObserver<Scene>& observe) {
    check_scene<Scene>();
    check_particle_count<Scene>(static_cast<double>(p.size()), opt.h_factor, "the scene");
    check_initial_state(p);
    check_physics_input(p, eos, opt);  // each module's checks (physics.hpp)
    check_snapshot_count(opt);
    if (opt.individual_steps && Scene::gravity != GravityModel::none && !opt.gravity_split.on()) {
        throw InputError("timestep=individual with self-gravity needs gravity on its own step (gravity_step > 0, "
                         "gravity_split.hpp): the tree would be walked for every particle on every substep; "
                         "or use timestep=global");
    }
    return evolve<Scene>(p, box, eos, opt, par, observe);
}

// The engine compiled for the scenes of a list (src/engine/scenes.cpp): its explicit
// instantiation, `template struct CompiledEngine<Scenes, part, parts>;`, emits run() and
// evolve() for the scenes whose place k in the list has k % parts == part: parts = 1 is the
// whole list in one object; the Makefile builds the largest list (SPLIT_ENGINES) in two
// parts, the even and the odd places, so that two cores compile them side by side.
template <bool compiled_here, class S>
constexpr auto entry_point() {
    if constexpr (compiled_here) return std::tuple<decltype(&run<S>)>{&run<S>};
    else return std::tuple<>{};
}

template <class List, std::size_t part = 0, std::size_t parts = 1>
struct CompiledEngine;

template <class... S, std::size_t part, std::size_t parts>
struct CompiledEngine<SceneList<S...>, part, parts> {
    static_assert(part < parts, "CompiledEngine: the part must be below the number of parts");
    template <std::size_t... k>
    static constexpr auto entry_points_at(std::index_sequence<k...>) {
        return std::tuple_cat(entry_point<k % parts == part, S>()...);
    }
    static constexpr auto entry_points = entry_points_at(std::index_sequence_for<S...>{});
};

}  // namespace shatter
