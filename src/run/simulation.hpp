// simulation.hpp -- what a problem calls: run() evolves a scene's particles from t = 0 to
// t_end and writes what the run produced.
//
// A problem file (problems/*.cpp) declares its parameters (add_run_parameters adds the
// common ones, run_options.hpp), builds particles and a box, calls run(), compares the final
// state with its reference and calls print_result(). Its scene (scene.hpp), the physics it
// switches on, is a value the particles carry. This header only declares the engine (run()
// and evolve()); engine.hpp defines them, compiled once per dimension into the library, not
// in every problem file. Within it only the pair loops are compiled per kernel (rates.hpp),
// so that they inline it, and for fluids and solids (hydro.hpp). The driver
// names no physics: each module brings its parameters, rates and checks, and the stages live in
//   run_options.hpp   the common parameters, the run's limits, the progress and result lines
//   run_checks.hpp    what is refused before anything is written
//   rates.hpp         one evaluation of every rate
//   run_output.hpp    params.txt, the snapshots, conserved.dat
//   run_loop.hpp      the starting state and the steps to t_end
// Every check on the input (the parameters, the initial state, the particle count against
// the memory, the number of steps and snapshots) comes before the first file is written.
// Output files: params.txt (resolved parameters with units), snap_NNNN.dat (t = 0, every
// dt_out, t_end; with vtk=true also snap_NNNN.vtp and snapshots.pvd, for ParaView:
// vtk_output.hpp) and snap_NNNN.state (the whole state, from which
// restart=output/NAME/snap_NNNN.dat continues; restart.hpp).
#pragma once

#include <functional>

#include "core/errors.hpp"
#include "physics/material.hpp"
#include "core/parameters.hpp"
#include "core/particles.hpp"
#include "run/run_checks.hpp"
#include "run/run_options.hpp"
#include "core/scene.hpp"

namespace shatter {

// Called after every step with (t, particles): for a problem's time series (a plate's tip).
template <int D>
using StepObserver = std::function<void(double, const Particles<D>&)>;

// Evolves the particles from t = 0 (or the restart's snapshot) to t_end and writes the
// output, without run()'s checks: defined in engine.hpp, compiled for D = 1, 2, 3 into the
// library (src/run/engine_1d.cpp, ...).
template <int D>
RunStats evolve(Particles<D>& p, const Box<D>& box, const Materials& materials, const RunOptions& opt,
                const Parameters& par, const StepObserver<D>& observe);

// Checks the input (the scene p.scene, the particles, each module's parameters), then
// evolves the particles with the kernel named in the options (params.txt is written once
// the input has passed every check): defined in engine.hpp.
template <int D>
RunStats run(Particles<D>& p, const Box<D>& box, const Materials& materials, const RunOptions& opt,
             const Parameters& par, const StepObserver<D>& observe = {});

extern template RunStats evolve<1>(Particles<1>&, const Box<1>&, const Materials&, const RunOptions&,
                                   const Parameters&, const StepObserver<1>&);
extern template RunStats run<1>(Particles<1>&, const Box<1>&, const Materials&, const RunOptions&, const Parameters&,
                                const StepObserver<1>&);
extern template RunStats evolve<2>(Particles<2>&, const Box<2>&, const Materials&, const RunOptions&,
                                   const Parameters&, const StepObserver<2>&);
extern template RunStats run<2>(Particles<2>&, const Box<2>&, const Materials&, const RunOptions&, const Parameters&,
                                const StepObserver<2>&);
extern template RunStats evolve<3>(Particles<3>&, const Box<3>&, const Materials&, const RunOptions&,
                                   const Parameters&, const StepObserver<3>&);
extern template RunStats run<3>(Particles<3>&, const Box<3>&, const Materials&, const RunOptions&, const Parameters&,
                                const StepObserver<3>&);

}  // namespace shatter
