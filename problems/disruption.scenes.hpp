// disruption.scenes.hpp -- the scenes of problems/disruption.cpp: 3-D, tree self-gravity,
// the physics of each case.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/disruption.{0,1}.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of disruption.cpp recompiles disruption.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "porosity.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct HydroTarget : Scene<3, NoTension<Tillotson>> {
    static constexpr GravityModel gravity = GravityModel::tree;
};
struct FrictionTarget : Scene<3, Tillotson> {
    static constexpr bool strength = true;
    static constexpr bool friction = true;
    static constexpr GravityModel gravity = GravityModel::tree;
};
struct CrushingTarget : Scene<3, Porous<Tillotson>> {
    static constexpr bool strength = true;
    static constexpr bool friction = true;
    static constexpr bool porosity = true;
    static constexpr GravityModel gravity = GravityModel::tree;
};
struct CohesiveTarget : CrushingTarget {
    static constexpr bool damage = true;
};
// case 5: intact basalt with the seed's pressure-dependent yield, and with Benz & Asphaug's
// von Mises yield (no friction: Y -> (1 - D) Y, strength.hpp)
struct BasaltTarget : FrictionTarget {
    static constexpr bool damage = true;
};
struct BasaltVonMisesTarget : Scene<3, Tillotson> {
    static constexpr bool strength = true;
    static constexpr bool damage = true;
    static constexpr GravityModel gravity = GravityModel::tree;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::HydroTarget,
                                  shatter::FrictionTarget,
                                  shatter::CrushingTarget,
                                  shatter::CohesiveTarget,
                                  shatter::BasaltTarget,
                                  shatter::BasaltVonMisesTarget>;
