// simulation.hpp -- what a problem calls: run() evolves a scene's particles from t = 0 to
// t_end and writes what the run produced.
//
// A problem file (problems/*.cpp) declares its parameters (add_run_parameters adds the
// common ones, run_options.hpp), builds particles and a box, calls run(), compares the final
// state with its reference and calls print_result(). This header only declares the engine
// (run() and evolve()); engine.hpp defines them, compiled once per scene list
// (problems/NAME.scenes.hpp, see engine.hpp), not in every problem file. Within it only
// the pair loops are compiled per kernel (rates.hpp), so that they inline it. The driver
// names no physics: each module brings its parameters, rates and checks, and the stages live in
//   run_options.hpp   the common parameters, the run's limits, the progress and result lines
//   run_checks.hpp    what is refused before anything is written
//   rates.hpp         one evaluation of every rate
//   run_output.hpp    params.txt, the snapshots, conserved.dat
//   run_loop.hpp      the starting state and the steps to t_end
// Every check on the input (the parameters, the initial state, the particle count against
// the memory, the number of steps and snapshots) comes before the first file is written.
// Output files: params.txt (resolved parameters with units), snap_NNNN.dat (t = 0, every
// dt_out, t_end; with vtk=true also snap_NNNN.vtk) and snap_NNNN.state (the whole state,
// from which restart=output/NAME/snap_NNNN.dat continues; restart.hpp).
#pragma once

#include <functional>

#include "errors.hpp"
#include "parameters.hpp"
#include "particles.hpp"
#include "run_checks.hpp"
#include "run_options.hpp"
#include "scene.hpp"

namespace shatter {

// Called after every step with (t, particles): for a problem's time series (a plate's tip).
template <class Scene>
using StepObserver = std::function<void(double, const Particles<Scene>&)>;

// The scenes a problem runs (problems/NAME.scenes.hpp: `using Scenes = SceneList<A, B>;`):
// the engine is compiled for each of them once (engine.hpp, CompiledEngine).
template <class... S>
struct SceneList {};

// Evolves the particles from t = 0 (or the restart's snapshot) to t_end and writes the
// output, without run()'s checks: defined in engine.hpp.
template <class Scene>
RunStats evolve(Particles<Scene>& p, const Box<Scene::dim>& box, const typename Scene::Eos& eos,
                const RunOptions& opt, const Parameters& par, const StepObserver<Scene>& observe);

// Checks the input, then evolves the scene with the kernel named in the options (params.txt
// is written once the input has passed every check): defined in engine.hpp.
template <class Scene>
RunStats run(Particles<Scene>& p, const Box<Scene::dim>& box, const typename Scene::Eos& eos,
             const RunOptions& opt, const Parameters& par, const StepObserver<Scene>& observe = {});

}  // namespace shatter
