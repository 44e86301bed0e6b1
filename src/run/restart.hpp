// restart.hpp -- the whole state of a run beside each snapshot (snap_NNNN.state), and the
// restart from it: `restart=output/NAME/snap_NNNN.dat` continues the run, bit for bit.
//
// What the state holds:
//   - every per-particle array of the scene (particles.hpp), rates and derived fields
//     included: the leapfrog starts a step from the rates of the last one, and the time
//     step reads P, cs, c_signal and mu_max;
//   - the time, the step count, the time the snapshot was due, the snapshot number, the
//     first time step (the collapse guard compares with it);
//   - the cell order of the last neighbour search: each step begins by reordering the
//     particles with it (cache locality), and the order of the pair sums is part of the
//     arithmetic. (Leaving the reordering out at the restart changes nothing in practice:
//     the search sorts stably by cell, so only two particles that cross cells back and
//     forth within two steps could come out in another order. Stored, it is exact.);
//   - the initial conserved quantities and conserved.dat so far;
//   - the parameters of the run (params.txt).
// Random numbers are drawn at set-up only (the flaws, a perturbed lattice); the problem
// deals them again from the same seed, which the parameter check below makes sure of.
// The file is binary (native byte order; doubles as stored, so exact), written whole or
// not at all (io.hpp), a few hundred bytes per particle (docs/validation.md: bytes per particle).
// A restart refuses, with InputError (exit 2, nothing written): an unreadable or foreign
// file, another problem, another scene or set of fields, another particle count, and any
// parameter changed other than those that steer the run without entering its arithmetic
// (Parameters::mark_run_control: t_end, dt_out, out, restart, the progress line, vtk, the
// limits, conserved_every; a problem marks its own, e.g. cliff's t_tau). What a problem gathers from every step itself (a maximum
// drift, a fragment history) starts again at the restart; the run's state does not.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "run/diagnostics.hpp"
#include "core/errors.hpp"
#include "core/io.hpp"
#include "core/parameters.hpp"
#include "core/particles.hpp"

namespace shatter {

// What a run carries besides its particles.
struct RunState {
    double t = 0.0;
    double scheduled = 0.0;  // the time the last snapshot was due (next one: + dt_out)
    double dt_first = 0.0;
    long step = 0;
    int snapshot_number = 0;  // the number the next snapshot gets
    Conserved initial;
    std::string conserved_text;
    std::vector<int> order;  // the last neighbour search's cell order
};

// The state file of a snapshot: NAME.dat -> NAME.state.
inline std::string state_path(const std::string& snapshot) {
    const std::string suffix = ".dat";
    if (snapshot.size() > suffix.size() && snapshot.compare(snapshot.size() - suffix.size(), suffix.size(), suffix) == 0) {
        return snapshot.substr(0, snapshot.size() - suffix.size()) + ".state";
    }
    return snapshot;  // given as NAME.state already
}

namespace state_io {
constexpr const char* magic = "shatter state 1\n";

inline void put_bytes(std::string& out, const void* data, std::size_t n) {
    out.append(static_cast<const char*>(data), n);
}
template <class T>
void put(std::string& out, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(out, &value, sizeof value);
}
inline void put_text(std::string& out, const std::string& s) {
    put(out, static_cast<std::uint64_t>(s.size()));
    out += s;
}
// One array: numbers as their bytes, vectors and tensors (Eigen) coefficient by coefficient.
template <class T>
void put_array(std::string& out, const std::vector<T>& field) {
    if constexpr (std::is_arithmetic_v<T>) {
        put_bytes(out, field.data(), field.size() * sizeof(T));
    } else {
        for (const T& e : field) put_bytes(out, e.data(), e.size() * sizeof(typename T::Scalar));
    }
}
template <class T>
constexpr std::size_t element_bytes() {
    if constexpr (std::is_arithmetic_v<T>) return sizeof(T);
    else return T::SizeAtCompileTime * sizeof(typename T::Scalar);
}
inline void put_conserved(std::string& out, const Conserved& c) {
    for (double q : {c.time, c.mass, c.kinetic, c.internal, c.potential}) put(out, q);
    put_bytes(out, c.momentum.data(), 3 * sizeof(double));
    put_bytes(out, c.angular.data(), 3 * sizeof(double));
}

// Reads the state back; every shortfall is the same error: not a state file of this run.
class Reader {
public:
    Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
    void get_bytes(void* data, std::size_t n) {
        if (n > bytes_.size() - at_) fail("it ends early");
        std::memcpy(data, bytes_.data() + at_, n);
        at_ += n;
    }
    template <class T>
    T get() {
        T value;
        get_bytes(&value, sizeof value);
        return value;
    }
    template <class T>
    void get_array(std::vector<T>& field) {
        if constexpr (std::is_arithmetic_v<T>) {
            get_bytes(field.data(), field.size() * sizeof(T));
        } else {
            for (T& e : field) get_bytes(e.data(), e.size() * sizeof(typename T::Scalar));
        }
    }
    Conserved get_conserved() {
        Conserved c;
        for (double* q : {&c.time, &c.mass, &c.kinetic, &c.internal, &c.potential}) *q = get<double>();
        get_bytes(c.momentum.data(), 3 * sizeof(double));
        get_bytes(c.angular.data(), 3 * sizeof(double));
        return c;
    }
    std::string get_text() {
        const auto n = get<std::uint64_t>();
        if (n > bytes_.size() - at_) fail("it ends early");
        std::string s = bytes_.substr(at_, n);
        at_ += n;
        return s;
    }
    bool at_end() const { return at_ == bytes_.size(); }
    [[noreturn]] void fail(const std::string& why) const {
        throw InputError("restart: '" + path_ + "' is not a usable state file: " + why);
    }

private:
    std::string bytes_, path_;
    std::size_t at_ = 0;
};

// "key = value    # ..." lines of params.txt as a map.
inline std::map<std::string, std::string> parameter_values(const std::string& text) {
    std::map<std::string, std::string> values;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == '#') continue;
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        std::string value = line.substr(eq + 3);
        value = value.substr(0, value.find("    # ["));
        values[line.substr(0, eq)] = value;
    }
    return values;
}
}  // namespace state_io

// Every parameter but the run's control (Parameters::mark_run_control) must be as it was.
inline void check_same_parameters(const std::map<std::string, std::string>& stored, const Parameters& par,
                                  const std::string& path) {
    for (const auto& [key, value] : state_io::parameter_values(par.to_text())) {
        if (par.run_control(key)) continue;
        const auto it = stored.find(key);
        if (it == stored.end()) {
            throw InputError("restart: the run that wrote '" + path + "' had no parameter '" + key + "'");
        }
        if (it->second != value) {
            throw InputError("restart: " + key + " = " + value + " here, but " + key + " = " + it->second +
                             " in the run that wrote '" + path + "' (only the run's control may change: " +
                             par.run_control_list() + ")");
        }
    }
}

// Writes the state of a run at a snapshot: the particles, what the run carries, and the
// parameters.
template <int D>
void write_state(const std::string& path, const Particles<D>& p, const RunState& s, const Parameters& par,
                 const std::string& problem) {
    using namespace state_io;
    std::string out = magic;
    put_text(out, problem);
    put_text(out, par.to_text());
    put(out, static_cast<std::int32_t>(D));
    put(out, static_cast<std::uint64_t>(p.size()));
    put(out, s.t);
    put(out, s.scheduled);
    put(out, s.dt_first);
    put(out, static_cast<std::int64_t>(s.step));
    put(out, static_cast<std::int32_t>(s.snapshot_number));
    put_conserved(out, s.initial);
    put_text(out, s.conserved_text);
    put(out, static_cast<std::uint64_t>(s.order.size()));
    put_bytes(out, s.order.data(), s.order.size() * sizeof(int));
    p.for_each_array([&](const FieldSpec& spec, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        put_text(out, spec.name);
        put(out, static_cast<std::uint64_t>(element_bytes<T>()));
        put(out, static_cast<std::uint64_t>(field.size()));
        put_array(out, field);
    });
    write_file_atomically(path, out);
}

// The bytes of a file, or InputError.
inline std::string read_state_bytes(const std::string& path) {
    std::error_code ec;  // a device or a directory would never end, or never begin
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw InputError("restart: '" + path + "' is not a readable regular file (the state written with the snapshot)");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("restart: cannot read '" + path + "' (the state written with the snapshot)");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError("restart: cannot read '" + path + "'");
    return bytes;
}

// Reads a state into p (sized by the problem's own set-up, with the run's options) after
// checking that it is a state of this problem, scene and parameters.
template <int D>
RunState read_state(const std::string& snapshot, Particles<D>& p, const Parameters& par,
                    const std::string& problem) {
    using namespace state_io;
    const std::string path = state_path(snapshot);
    Reader in(read_state_bytes(path), path);
    std::string head(std::strlen(magic), '\0');
    in.get_bytes(head.data(), head.size());
    if (head != magic) in.fail("it does not begin as one");
    const std::string stored_problem = in.get_text();
    if (stored_problem != problem) in.fail("it is a state of '" + stored_problem + "', not of '" + problem + "'");
    check_same_parameters(parameter_values(in.get_text()), par, path);
    if (in.get<std::int32_t>() != D) in.fail("another dimension");
    const auto n = in.get<std::uint64_t>();
    if (n != p.size()) {
        in.fail("it holds " + std::to_string(n) + " particles, the set-up " + std::to_string(p.size()));
    }
    RunState s;
    s.t = in.get<double>();
    s.scheduled = in.get<double>();
    s.dt_first = in.get<double>();
    s.step = static_cast<long>(in.get<std::int64_t>());
    s.snapshot_number = in.get<std::int32_t>();
    s.initial = in.get_conserved();
    s.conserved_text = in.get_text();
    s.order.resize(in.get<std::uint64_t>());
    if (s.order.size() != n && !s.order.empty()) in.fail("its cell order does not match its particles");
    in.get_bytes(s.order.data(), s.order.size() * sizeof(int));
    std::vector<char> seen(s.order.size(), 0);  // a permutation of the particles, or the reordering breaks
    for (int k : s.order) {
        if (k < 0 || static_cast<std::size_t>(k) >= n || seen[k]++) in.fail("its cell order is not a permutation");
    }
    p.for_each_array([&](const FieldSpec& spec, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        const std::string name = in.get_text();
        if (name != spec.name) in.fail("field '" + name + "' where this scene has '" + spec.name + "'");
        if (in.get<std::uint64_t>() != element_bytes<T>()) in.fail("field '" + name + "' has another type");
        const auto count = in.get<std::uint64_t>();
        if (count != field.size() && !(spec.sizing == Sizing::problem && (count == 0 || count == n))) {
            in.fail("field '" + name + "' holds " + std::to_string(count) + " values, this run " +
                    std::to_string(field.size()));
        }
        field.resize(count);
        in.get_array(field);
    });
    if (!in.at_end()) in.fail("bytes are left after the last field");
    return s;
}

}  // namespace shatter
