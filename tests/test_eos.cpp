// tests/test_eos.cpp -- ideal-gas identities; Tillotson: P(rho0, 0) = 0, continuity across
// its region boundaries, c^2 = dP/drho + P/rho^2 dP/du by finite differences in every
// region, the floor; the material table against tests/reference/04_tillotson_eos_SI.dat.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "eos/eos.hpp"
#include "test_support.hpp"

using namespace shatter;

TEST(IdealGas, Identities) {
    const IdealGas gas(1.4);
    for (double rho : {0.1, 1.0, 7.0})
        for (double u : {0.01, 2.5, 100.0}) {
            const double P = gas.pressure(rho, u), c = gas.sound_speed(rho, u);
            EXPECT_DOUBLE_EQ(P, 0.4 * rho * u);
            EXPECT_NEAR(c * c, 1.4 * P / rho, 1e-12 * c * c);
            EXPECT_NEAR(gas.internal_energy(rho, P), u, 1e-12 * u);
        }
    EXPECT_THROW(IdealGas(1.0), InputError);
}

// c^2 from finite differences of P(rho, u) at (rho, u).
double finite_difference_c2(const Tillotson& eos, double rho, double u) {
    const double er = 1e-6 * rho, eu = 1e-6 * std::max(u, 1e3);
    const double dP_drho = (eos.pressure(rho + er, u) - eos.pressure(rho - er, u)) / (2 * er);
    const double dP_du = (eos.pressure(rho, u + eu) - eos.pressure(rho, u - eu)) / (2 * eu);
    return dP_drho + eos.pressure(rho, u) / (rho * rho) * dP_du;
}

TEST(Tillotson, ZeroPressureAtReferenceState) {
    for (const char* name : {"basalt", "granite", "ice", "iron"}) {
        const Tillotson eos(tillotson_material(name));
        EXPECT_EQ(eos.pressure(eos.material().rho0, 0.0), 0.0) << name;
    }
}

TEST(Tillotson, SoundSpeedIsTheThermodynamicDerivativeInEveryRegion) {
    for (const char* name : {"basalt", "granite", "ice", "iron"}) {
        const Tillotson eos(tillotson_material(name));
        const auto& m = eos.material();
        // compressed; cold expanded; hybrid; expanded hot
        const double states[][2] = {{1.3 * m.rho0, 0.5 * m.Eiv}, {1.05 * m.rho0, 3 * m.Ecv},
                                    {0.97 * m.rho0, 0.3 * m.Eiv}, {0.9 * m.rho0, 0.5 * (m.Eiv + m.Ecv)},
                                    {0.7 * m.rho0, 2.0 * m.Ecv}, {0.3 * m.rho0, 5.0 * m.Ecv}};
        for (const auto& s : states) {
            const double fd = finite_difference_c2(eos, s[0], s[1]);
            const double c2 = eos.sound_speed_squared_unfloored(s[0], s[1]);
            EXPECT_NEAR(c2, fd, 1e-5 * std::abs(fd) + 1e-6 * m.A / m.rho0)
                << name << " rho/rho0=" << s[0] / m.rho0 << " u=" << s[1];
            const double c = eos.sound_speed(s[0], s[1]);
            EXPECT_NEAR(c, std::max(std::sqrt(std::max(c2, 0.0)), eos.cs_min()), 1e-9 * c);
        }
    }
}

// Across rho = rho0 the two branches are different formulas that must meet (mu = z = 0);
// an error in either one's thermal or cold term breaks this. (Across u = E_iv and E_cv the
// blend is continuous by construction; the independent values below test the blend.)
TEST(Tillotson, BranchesMeetAtTheReferenceDensity) {
    for (const char* name : {"basalt", "granite", "ice", "iron"}) {
        const Tillotson eos(tillotson_material(name));
        const auto& m = eos.material();
        for (double u : {0.0, 0.5 * m.Eiv, 0.5 * (m.Eiv + m.Ecv), 2 * m.Ecv, 50 * m.Ecv}) {
            const auto c = eos.compressed(m.rho0, u), e = eos.expanded(m.rho0, u);
            EXPECT_NEAR(c.P, e.P, 1e-12 * (std::abs(c.P) + m.A)) << name << " u=" << u;
            EXPECT_NEAR(c.dP_du, e.dP_du, 1e-12 * std::abs(c.dP_du)) << name << " u=" << u;
            EXPECT_NEAR(eos.pressure(m.rho0 * (1 - 1e-12), u), eos.pressure(m.rho0 * (1 + 1e-12), u),
                        1e-9 * m.A) << name;
        }
    }
}

// P and c^2 at 168 (rho, u) points of four materials (two with alpha != beta), computed by
// a separate implementation of the published form (tests/reference/
// 04b_tillotson_check_values.dat, whose header names it): P to 1e-9, c^2 (central differences
// there, accurate to ~1e-5) to 1e-4 relative. c^2 is the unfloored formula.
TEST(Tillotson, MatchesIndependentValuesInEveryRegion) {
    std::ifstream in("tests/reference/04b_tillotson_check_values.dat");
    ASSERT_TRUE(in) << "run from the project root";
    std::string line;
    std::map<std::string, int> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::string name, region;
        double eta, u, rho, P, c2;
        ASSERT_TRUE(s >> name >> eta >> u >> rho >> P >> c2 >> region) << line;
        const Tillotson eos(tillotson_material(name));
        const double scale_P = std::abs(P) + 1e-6 * eos.material().A;  // P = 0 at (rho0, 0)
        EXPECT_NEAR(eos.pressure(rho, u), P, 1e-9 * scale_P) << line;
        EXPECT_NEAR(eos.sound_speed_squared_unfloored(rho, u), c2, 1e-4 * std::abs(c2)) << line;
        ++rows[region];
    }
    EXPECT_EQ(rows["compressed"] + rows["cold_expanded"] + rows["blend"] + rows["hot_expanded"], 168);
    EXPECT_GT(rows["blend"], 0);
    EXPECT_GT(rows["hot_expanded"], 0);
}

// Where the formula's c^2 is negative (strongly expanded and cold) the floor c_min is what
// the EOS returns; where c^2 > c_min^2 the floor leaves c alone.
TEST(Tillotson, SoundSpeedFloorInTension) {
    const Tillotson eos(tillotson_material("basalt"));
    const double rho0 = eos.material().rho0;
    ASSERT_LT(eos.sound_speed_squared_unfloored(0.5 * rho0, 0.0), 0.0);
    EXPECT_EQ(eos.sound_speed(0.5 * rho0, 0.0), eos.cs_min());
    EXPECT_DOUBLE_EQ(eos.cs_min(), 0.01 * std::sqrt(eos.material().A / rho0));
    const double c2 = eos.sound_speed_squared_unfloored(rho0, 1e6);
    ASSERT_GT(c2, eos.cs_min() * eos.cs_min());
    EXPECT_DOUBLE_EQ(eos.sound_speed(rho0, 1e6), std::sqrt(c2));
}

TEST(Tillotson, MaterialTableMatchesReferenceFile) {
    std::ifstream in("tests/reference/04_tillotson_eos_SI.dat");
    ASSERT_TRUE(in) << "run from the project root";
    std::string line;
    int checked = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::string name;
        double v[10];
        s >> name;
        for (double& x : v) s >> x;
        const TillotsonMaterial& m = tillotson_material(name);
        const double table[10] = {m.rho0, m.A, m.B, m.a, m.b, m.alpha, m.beta, m.E0, m.Eiv, m.Ecv};
        for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(table[k], v[k]) << name << " column " << k;
        ++checked;
    }
    EXPECT_EQ(checked, static_cast<int>(tillotson_materials().size()));
    EXPECT_THROW(tillotson_material("unobtainium"), InputError);
}

// An EOS without tension (eos.hpp without_tension, the hydrodynamic disruption target): the
// inner EOS where it pushes, zero where it would pull (the cold expanded basalt at
// rho0/rho = 1.02 pulls with ~0.5 GPa), and the inner sound speed in both.
TEST(Tillotson, NoTensionCutsOnlyTheTension) {
    const Tillotson basalt(tillotson_material("basalt"));
    const Eos rubble = without_tension(Eos(basalt));
    for (double ratio : {1.05, 1.0, 0.98}) {
        const double rho = ratio * 2700.0, u = 1e4;
        double P, cs, P_in, cs_in;
        rubble.evaluate(rho, u, P, cs);
        basalt.evaluate(rho, u, P_in, cs_in);
        EXPECT_DOUBLE_EQ(P, std::max(P_in, 0.0)) << ratio;  // (to round-off: FMA contraction may differ)
        EXPECT_DOUBLE_EQ(cs, cs_in) << ratio;
        if (ratio < 1.0) {
            EXPECT_LT(P_in, -1e8);
        }
    }
}
