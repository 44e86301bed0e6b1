// individual_steps.hpp -- each particle on its own power-of-two step (timestep=individual):
// blocks of block_steps.hpp, from one synchronisation point to the next, each substep
// with the rates of its active particles only. With self-gravity on its own step
// (gravity_split.hpp), a gravity step is one or more whole blocks: the opening kick and the
// fresh fast rates at the first one's start, the closing kick with the new field after the
// last one's end.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "time/block_steps.hpp"
#include "time/gravity_split.hpp"
#include "run/stepping.hpp"

namespace shatter {

template <int D>
class IndividualSteps : public Stepper<D> {
public:
    IndividualSteps(const Leapfrog<D>& integrator, const RunOptions& opt)
        : blocks_(integrator, opt.blocks), split_(opt.gravity_split.on()) {}

    // One block: its levels from every particle's own step, then substeps to the end of
    // the next step to end.
    void advance(Stepping<D>& s) override {
        const double t_block = s.t;
        begin_block(s);
        while (!blocks_.block_ended()) substep(s, t_block);
    }

private:
    // Stage: every particle's own step, the block's length and levels (the limiter across
    // the pairs of the last evaluation, which ended the last block), the reordering, and
    // every particle's first half kick.
    void begin_block(Stepping<D>& s) {
        particle_time_steps(s.p, s.opt.step, s.opt.hydro.viscosity, dt_, [](std::size_t) { return true; });
        const TimeStep smallest = *std::min_element(dt_.begin(), dt_.end(),
                                                    [](const TimeStep& a, const TimeStep& b) { return a.dt < b.dt; });
        s.check_collapse(smallest);
        const double t0 = cpu_seconds_now();
        if (s.restarted) s.rates.search.build(s.p.x, s.p.h, s.box);  // the limiter's pairs (a restart has none)
        s.restarted = false;
        if (split_ && gravity_.over()) open_gravity_step(s, smallest.dt);
        // a step that would end within t_tiny of the next snapshot ends at it (and, with
        // gravity on its own step, a block ends at the gravity step's end at the latest)
        const double T = blocks_.plan_block(dt_, [&](double T) {
            T = s.until_snapshot(T);
            return split_ ? std::min(T, gravity_.left) : T;
        }, s.rates.search.pairs());
        if (split_) {
            closes_gravity_ = T == gravity_.left;
            gravity_.left = closes_gravity_ ? 0.0 : gravity_.left - T;
        }
        const std::vector<int> order = s.pending_order.empty() ? s.rates.search.cell_order() : s.pending_order;
        s.reorder();
        blocks_.reorder(order);
        blocks_.start_block(s.p);
        s.step_cpu += cpu_seconds_now() - t0;
    }

    // Stage: a gravity step opens at a block's start (every particle synchronised): its
    // length (G8: 2^k times the smallest particle step, cut to end at the next snapshot),
    // the opening kick and the fast rates after it (gravity_split.hpp; measured: docs/validation.md
    // table). Their search's order is the next reordering's (a restart's stored order is
    // that of the evaluation before it).
    void open_gravity_step(Stepping<D>& s, double dt_smallest) {
        const double limit = gravity_step_limit(s.p, s.opt.gravity_split.eta, s.opt.self_gravity.G);
        gravity_.open(dt_smallest, limit, s.t, s.next_out, s.t_tiny);
        gravity_kick(s.p, gravity_.length);
        s.rates.gravity_due = false;
        s.rates(s.p);
        s.pending_order.clear();
    }

    // Stage: one substep: drift and predict every particle to the next step's end, the
    // rates of the active ones (of all, the global step's evaluation, where all are), their
    // kick, and, inside the block, their next steps.
    void substep(Stepping<D>& s, double t_block) {
        s.count_step(blocks_.block_length());
        const double t1 = cpu_seconds_now();
        blocks_.drift_predict(s.p, blocks_.next_end(), s.box);
        const bool all = blocks_.active_count() == s.p.size();
        s.step_cpu += cpu_seconds_now() - t1;
        const bool field_due = closes_gravity_ && blocks_.block_ended();
        s.rates.gravity_due = field_due;
        if (all) s.rates(s.p);
        else s.rates(s.p, &blocks_.active());
        const double t2 = cpu_seconds_now();
        blocks_.end_kick(s.p);
        if (split_ && field_due) {  // the closing kick, with the new field
            gravity_kick(s.p, gravity_.length);
            ++gravity_.ended;
        }
        s.t = blocks_.block_ended() ? t_block + blocks_.block_length() : t_block + blocks_.elapsed();
        TimeStep ts{blocks_.block_length(), "block", 0};
        if (!blocks_.block_ended()) ts = start_next_steps(s);
        s.step_cpu += cpu_seconds_now() - t2;
        // with gravity on its own step the state is whole at the step's boundaries only
        const bool synchronised = !split_ || (gravity_.over() && blocks_.block_ended());
        s.after_step({ts, blocks_.active_count(), all ? nullptr : &blocks_.active(), synchronised,
                      split_ ? gravity_.ended : s.step});
    }

    // Stage, inside the block: the active particles' next steps; returns the smallest of
    // them (for the progress line).
    TimeStep start_next_steps(Stepping<D>& s) {
        particle_time_steps(s.p, s.opt.step, s.opt.hydro.viscosity, dt_,
                            [&](std::size_t i) { return blocks_.active()[i] != 0; });
        TimeStep smallest{std::numeric_limits<double>::infinity(), "block", 0};
        for (std::size_t i = 0; i < s.p.size(); ++i) {
            if (blocks_.active()[i] && dt_[i].dt < smallest.dt) smallest = dt_[i];
        }
        s.check_collapse(smallest);
        const long collapsed = blocks_.start_active_steps(s.p, dt_, s.rates.pairs(), s.box);
        if (collapsed >= 0) {
            throw RunError(step_collapse_message(s.p, dt_[collapsed], s.dt_first, s.t, s.step) +
                           " (below 2^-52 of the block of individual steps)");
        }
        return smallest;
    }

    BlockSteps<D> blocks_;
    std::vector<TimeStep> dt_;  // each particle's own step
    bool split_;                // gravity on its own step
    GravityStep gravity_;
    bool closes_gravity_ = false;  // the block under way ends the gravity step
};

}  // namespace shatter
