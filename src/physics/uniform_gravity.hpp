// uniform_gravity.hpp -- a uniform external field, dv/dt += -g along y (2-D) or z (3-D), in
// scenes with external_gravity (g: the run option external_g [m/s^2]; its potential energy
// m g x counts in the total, run_output.hpp and diagnostics.hpp). A module (module.hpp) with
// one hook, its rate: the smallest example of one (lecture note 03 sec. 3.7).
#pragma once

#include <cstddef>
#include <vector>

#include "physics/module.hpp"

namespace shatter {

struct UniformGravityModule : Module {
    template <class Particles, class Options>
    static void rates(Particles& p, const Materials&, const Options& opt, const std::vector<char>*) {
        if (!p.scene.external_gravity) return;
        for (std::size_t i = 0; i < p.size(); ++i) p.dv_dt[i][Particles::D - 1] -= opt.external_g;
    }
};

}  // namespace shatter
