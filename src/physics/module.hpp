// module.hpp -- what a physics module is: a struct with the same small set of hooks, each
// a static function the driver calls at its point of the run without naming the module,
// for every module of the one ordered list (modules.hpp). A module derives from Module and
// hides the hooks it uses; the others do nothing. A hook returns at once where the run's
// scene (p.scene) or options leave its module off: a branch per call, none per particle.
//   add_parameters(par)              its parameters, for every problem (add_run_parameters);
//                                    a module whose parameters a problem chooses (their
//                                    defaults are the problem's) leaves this empty
//   check(p, materials, opt)         before anything is written: refuses bad input (exit 2)
//   start(p)                         once, before the first stage of a new run (not a restart)
//   rates(p, materials, opt, active) after the hydrodynamic rates, its own; with `active`
//                                    (individual time steps) those of the active particles only
//   close_stage(p, materials)        after each integrator stage, once the fields' clamps are
//                                    applied: what brings its state back where it is allowed
//                                    (`materials` may be null where a test steps a scene of
//                                    one material by hand; a module that needs them refuses)
// `opt` is the run's RunOptions (run_options.hpp; a template parameter here, so that the
// modules need not include the driver): a module reads its options there, or its own
// parameters from opt.parameters (null where a test builds the options by hand), `p` the
// particles (particles.hpp).
#pragma once

#include <vector>

#include "physics/material.hpp"

namespace shatter {

class Parameters;

struct Module {
    static void add_parameters(Parameters&) {}
    template <class Particles, class Options>
    static void check(const Particles&, const Materials&, const Options&) {}
    template <class Particles>
    static void start(Particles&) {}
    template <class Particles, class Options>
    static void rates(Particles&, const Materials&, const Options&, const std::vector<char>*) {}
    template <class Particles>
    static void close_stage(Particles&, const Materials*) {}
};

// An ordered list of modules: for_each(f) calls f(M{}) for each, in order.
template <class... M>
struct ModuleList {
    template <class F>
    static void for_each(F&& f) {
        (f(M{}), ...);
    }
};

}  // namespace shatter
