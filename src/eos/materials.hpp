// materials.hpp -- named Tillotson parameter sets (SI), for `material=NAME`.
//
// Source: ../shared/reference/04_tillotson_eos_SI.dat, copied into the project as
// tests/reference/04_tillotson_eos_SI.dat (tests/test_eos.cpp checks that this table and
// that file agree number for number). That file gathers the values from public codes
// (miluphcuda, sphlatch, Spheral, ChaNGa's tillotson.c, OpenSPH); the original tables
// are Benz & Asphaug 1999 (Icarus 142), Melosh 1989 (Impact Cratering, Table AII.3) and
// Tillotson 1962. Units: rho0 kg/m^3; A, B Pa; E0, Eiv, Ecv J/kg; a, b, alpha, beta 1.
// Convention (see eos.hpp): alpha multiplies (rho0/rho - 1)^2, beta (rho0/rho - 1).
// For ice the file notes that ChaNGa swaps alpha and beta; we keep BA99's (10, 5).
// Short aliases: basalt, granite, ice, iron, ... point at the first set listed for them.
#pragma once

#include <string>
#include <vector>

#include "core/errors.hpp"

namespace shatter {

struct TillotsonMaterial {
    std::string name;
    double rho0;   // reference density [kg/m^3]
    double A, B;   // linear and quadratic compression moduli [Pa]
    double a, b;   // Tillotson a, b [1]
    double alpha, beta;  // expansion decay exponents [1]
    double E0;     // energy parameter of the form [J/kg]
    double Eiv;    // energy of incipient vaporisation [J/kg]
    double Ecv;    // energy of complete vaporisation [J/kg]
};

inline const std::vector<TillotsonMaterial>& tillotson_materials() {
    static const std::vector<TillotsonMaterial> table = {
        {"basalt_BA99", 2700, 2.67e+10, 2.67e+10, 0.5, 1.5, 5, 5, 4.87e+08, 4.72e+06, 1.82e+07},
        {"ice_BA99", 917, 9.47e+09, 9.47e+09, 0.3, 0.1, 10, 5, 1e+07, 7.73e+05, 3.04e+06},
        {"granite_Marinova2011", 2680, 1.8e+10, 1.8e+10, 0.5, 1.3, 5, 5, 1.6e+07, 3.5e+06, 1.8e+07},
        {"granite_Benz1986", 2700, 1.8e+10, 1.8e+10, 0.5, 1.3, 5, 5, 1.6e+07, 3.5e+06, 1.8e+07},
        {"iron_Melosh1989", 7800, 1.28e+11, 1.05e+11, 0.5, 1.5, 5, 5, 9.5e+06, 2.4e+06, 8.67e+06},
        {"iron_130pt", 7860, 1.28e+11, 1.05e+11, 0.5, 1.5, 5, 5, 9.5e+06, 1.42e+06, 8.45e+06},
        {"olivine_Marinova2011", 3500, 1.31e+11, 4.9e+10, 0.5, 1.4, 5, 5, 5.5e+08, 4.5e+06, 1.45e+07},
        {"dunite", 3320, 1.29e+11, 1.29e+11, 0.5, 1.5, 5, 5, 4.87e+08, 4.72e+06, 1.82e+07},
        {"aluminum_Melosh1989", 2700, 7.52e+10, 6.5e+10, 0.5, 1.63, 5, 5, 5e+06, 3e+06, 1.39e+07},
        {"aluminum_alt", 2700, 7.52e+10, 6.5e+10, 0.5, 1.6, 5, 5, 5e+06, 2.7e+06, 1.41e+07},
        {"water_Woolfson2007", 1000, 2e+10, 1e+10, 0.5, 0.9, 5, 5, 2e+06, 4e+05, 2e+06},
        {"water_alt", 998, 2.18e+09, 1.33e+10, 0.7, 0.1, 10, 5, 7e+06, 4.19e+05, 2.69e+06},
        {"lucite", 1180, 1.01e+10, 3.38e+09, 0.6, 2, 10, 5, 7e+06, 2e+06, 2.4e+06},
        {"nylon_Spheral", 1185, 1.01e+10, 3.38e+10, 0.6, 2, 10, 5, 7e+06, 2e+06, 2.4e+06},
        {"pumice_Spheral(matrix)", 2327, 2.67e+10, 2.67e+10, 0.5, 1.5, 5, 5, 4.87e+08, 4.72e+06, 1.82e+07},
        {"polycarbonate_Okamoto2020", 1194, 9.2e+09, 6.9e+09, 0.5, 1, 5, 5, 2e+06, 2.8e+05, 1.3e+06},
        {"limestone", 2700, 4e+10, 6.7e+10, 0.5, 0.6, 5, 5, 1e+07, 2.5e+06, 1.4e+07},
        {"wet_tuff", 1970, 1e+10, 6e+09, 0.5, 1.3, 5, 5, 1.1e+07, 3.2e+06, 1.6e+07},
        {"dry_tuff", 1700, 4.5e+09, 3e+09, 0.5, 1.3, 5, 5, 6e+06, 3.5e+06, 1.8e+07},
        {"anorthosite_1pp", 2867, 7.1e+10, 7.5e+10, 0.5, 1.5, 5, 5, 4.87e+08, 4.72e+06, 1.82e+07},
        {"ice_Melosh1989_Spheral", 1293, 1.07e+10, 6.5e+10, 0.3, 0.1, 10, 5, 1e+07, 7.73e+05, 3.04e+06},
    };
    return table;
}

inline const std::vector<std::pair<std::string, std::string>>& tillotson_aliases() {
    static const std::vector<std::pair<std::string, std::string>> aliases = {
        {"basalt", "basalt_BA99"},     {"granite", "granite_Marinova2011"},
        {"ice", "ice_BA99"},           {"iron", "iron_Melosh1989"},
        {"olivine", "olivine_Marinova2011"}, {"aluminum", "aluminum_Melosh1989"},
        {"water", "water_Woolfson2007"},
    };
    return aliases;
}

inline std::vector<std::string> tillotson_material_names() {
    std::vector<std::string> names;
    for (const auto& [alias, full] : tillotson_aliases()) names.push_back(alias);
    for (const auto& m : tillotson_materials()) names.push_back(m.name);
    return names;
}

inline const TillotsonMaterial& tillotson_material(std::string name) {
    for (const auto& [alias, full] : tillotson_aliases()) {
        if (name == alias) name = full;
    }
    for (const auto& m : tillotson_materials()) {
        if (m.name == name) return m;
    }
    std::string allowed;
    for (const auto& n : tillotson_material_names()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw InputError("unknown Tillotson material '" + name + "'; allowed: " + allowed);
}

}  // namespace shatter
