// integrator.hpp -- the time integration: the kick-drift-kick leapfrog with a predicted
// state (leapfrog.hpp), the time-step criteria (timestep.hpp), and individual (block) time
// steps with their limiter (block_steps.hpp; timestep=individual). Lecture note 03.
#pragma once

#include "block_steps.hpp"
#include "leapfrog.hpp"
#include "timestep.hpp"
