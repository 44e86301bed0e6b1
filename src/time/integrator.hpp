// integrator.hpp -- the time integration: the kick-drift-kick leapfrog with a predicted
// state (leapfrog.hpp), the time-step criteria (timestep.hpp), individual (block) time
// steps with their limiter (block_steps.hpp; timestep=individual), and self-gravity on its
// own step (gravity_split.hpp; gravity_step > 0). The ways of stepping a run that use them,
// one file each (stepping.hpp): global_steps.hpp, split_steps.hpp, individual_steps.hpp.
// Lecture notes 03, 06.
#pragma once

#include "time/block_steps.hpp"
#include "time/gravity_split.hpp"
#include "time/leapfrog.hpp"
#include "time/timestep.hpp"
