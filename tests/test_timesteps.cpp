// tests/test_timesteps.cpp -- individual (block) time steps (integrator.hpp): the level
// of a step, particles of two sound speeds 64x apart in their levels, the limiter that
// grades the levels between them to a factor 4 from neighbour to neighbour, and the
// wake-up of a neighbour whose step is too long, under a constant acceleration, which the
// scheme integrates exactly whatever the levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "time/integrator.hpp"
#include "core/neighbours.hpp"
#include "setup/setup.hpp"
#include "test_clouds.hpp"

using namespace shatter;

TEST(BlockSteps, StepLevelIsTheLargestPowerOfTwoStepThatFits) {
    const double T = 0.1;
    constexpr int top = BlockSteps<1>::max_level;
    EXPECT_EQ(step_level(0.2, T, top), 0);  // a longer step than the block: the block
    EXPECT_EQ(step_level(0.1, T, top), 0);
    EXPECT_EQ(step_level(0.05, T, top), 1);                      // exactly T/2
    EXPECT_EQ(step_level(std::nextafter(0.05, 0.0), T, top), 2);  // just below it
    EXPECT_EQ(step_level(0.099, T, top), 1);
    EXPECT_EQ(step_level(std::ldexp(T, -30) * 1.5, T, top), 30);
    EXPECT_EQ(step_level(std::ldexp(T, -60), T, top), top + 1);  // below the block's resolution
    EXPECT_EQ(step_level(0.0, T, top), top + 1);
    EXPECT_EQ(step_level(std::nan(""), T, top), top + 1);
}

// A 2-D lattice whose left half is 4096 times hotter: its sound speed, and so its Courant
// step, differ by exactly 64 (at rest, mu = 0). The block is the cold step; the hot
// particles take level 6, the cold ones far from them level 0. Without the limiter the two
// meet with 6 levels (64x) between them; with it no pair is more than 2 levels (4x) apart,
// and the cold side steps down 4, 2, 0 away from the interface.
namespace {
constexpr int D = 2;
constexpr double dx = 1.0 / 64;

// The lattice of the tests below: 64 x 16 particles, the left half with c = 64, the right
// with c = 1; their own steps in dt, their pairs in search.
struct TwoSpeeds {
    Particles<D> p;  // a gas
    Box<D> box;
    NeighbourSearch<D> search;
    std::vector<TimeStep> dt;
    TwoSpeeds() {
        const auto x = cubic_lattice<D>(Vec<D>::Zero(), {64, 16}, dx);
        p.resize(x.size());
        p.configure({});
        for (std::size_t i = 0; i < x.size(); ++i) {
            p.x[i] = x[i];
            p.h[i] = 1.2 * dx;
            p.rho[i] = p.m[i] = 1.0;
            p.cs[i] = p.x[i][0] < 0.5 ? 64.0 : 1.0;
        }
        search.build(p.x, p.h, box);
        particle_time_steps(p, StepControl{}, ViscosityOptions{}, dt, [](std::size_t) { return true; });
    }
    bool hot(std::size_t i) const { return p.x[i][0] < 0.5; }
};
}  // namespace

TEST(BlockSteps, TwoSoundSpeedsFallIntoTheirLevelsAndTheLimiterGradesThem) {
    TwoSpeeds lattice;
    const auto& p = lattice.p;
    const auto& search = lattice.search;
    const auto& dt = lattice.dt;
    const auto distance_from_hot = [&](std::size_t i) { return (p.x[i][0] - (0.5 - 0.5 * dx)) / dx; };
    for (const bool limiter : {false, true}) {
        SCOPED_TRACE(limiter ? "limiter" : "no limiter");
        Leapfrog<D> leapfrog(1.2);
        BlockSteps<D> blocks(leapfrog, {.limiter = limiter});
        const double T = blocks.plan_block(dt, [](double T) { return T; }, search.pairs());
        EXPECT_EQ(T, dt[p.size() - 1].dt);  // the cold step: 2^6 hot steps
        int widest = 0;
        for (const Pair& pr : search.pairs()) widest = std::max(widest, std::abs(blocks.level(pr.i) - blocks.level(pr.j)));
        EXPECT_EQ(widest, limiter ? 2 : 6);
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.x[i][0] < 0.5) {
                EXPECT_EQ(blocks.level(i), 6);
            } else if (!limiter || distance_from_hot(i) > 3 * 2.4) {  // 3 kernel radii (2h) on
                EXPECT_EQ(blocks.level(i), 0) << "x = " << p.x[i][0];
            } else if (distance_from_hot(i) < 2.4) {  // within the hot particles' kernel
                EXPECT_EQ(blocks.level(i), 4) << "x = " << p.x[i][0];
            }
        }
    }
}

// The hot half's steps fall 4x (level 6 -> 8) after its first step: the cold particles
// within its kernel, on level 4, are woken to level 6 at once (their step cut short, their
// half kick and drift corrected); the next ones wait. Under a constant acceleration a, which
// kick-drift-kick integrates exactly, every particle is at v = a t on every substep (the
// inactive ones predicted) and at x = x0 + a t^2 / 2 at the block's end, woken ones too.
TEST(BlockSteps, AWokenNeighbourStepsShorterAndStaysExact) {
    TwoSpeeds lattice;
    auto& p = lattice.p;
    const Vec<D> a(3.0, -1.0);
    for (auto& dv : p.dv_dt) dv = a;
    const std::vector<Vec<D>> x0 = p.x;
    Leapfrog<D> leapfrog(1.2);
    BlockSteps<D> blocks(leapfrog, {});
    const double T = blocks.plan_block(lattice.dt, [](double T) { return T; }, lattice.search.pairs());
    std::vector<TimeStep> next = lattice.dt;  // after its first step the hot half takes 4x shorter ones
    std::vector<int> before(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) before[i] = blocks.level(i);
    blocks.start_block(p);
    bool first = true;
    int woken = 0, substeps = 0;
    double worst_v = 0.0;
    while (true) {
        blocks.drift_predict(p, blocks.next_end(), lattice.box);
        ++substeps;
        for (std::size_t i = 0; i < p.size(); ++i) worst_v = std::max(worst_v, (p.v[i] - a * blocks.elapsed()).norm());
        blocks.end_kick(p);
        if (blocks.block_ended()) break;
        if (first) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (lattice.hot(i)) next[i].dt = 0.25 * lattice.dt[i].dt;
            }
        }
        blocks.start_active_steps(p, next, lattice.search.pairs(), lattice.box);
        if (first) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (lattice.hot(i)) {
                    EXPECT_EQ(blocks.level(i), 8);
                } else if (before[i] == 4) {
                    EXPECT_EQ(blocks.level(i), 6) << "x = " << p.x[i][0];
                } else if (before[i] == 2) {
                    EXPECT_EQ(blocks.level(i), 2) << "x = " << p.x[i][0];
                }
                woken += !lattice.hot(i) && blocks.level(i) != before[i];
            }
            first = false;
        }
    }
    EXPECT_GT(woken, 0);
    EXPECT_GT(substeps, 64);  // the hot half's 2^8 steps, the block's first one at 2^6
    EXPECT_LT(worst_v, 1e-12 * a.norm() * T);
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR((p.x[i] - x0[i] - 0.5 * a * T * T).norm(), 0.0, 1e-12 * (1.0 + a.norm() * T * T))
            << "particle " << i << " level " << blocks.level(i);
        EXPECT_NEAR((p.v[i] - a * T).norm(), 0.0, 1e-12 * a.norm() * T);
    }
}
