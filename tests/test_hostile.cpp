// tests/test_hostile.cpp -- hostile input and honest endings: each defect that
// a parameter fuzz found, as one fast test. Refused input: exit 2, a message, nothing
// written. A run that fails: exit 3, a message. tests/fuzz.sh (make fuzz) runs the
// seeded generator over every binary; these are its findings, kept.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>

#include "core/errors.hpp"
#include "core/io.hpp"
#include "core/parameters.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace shatter;

namespace {
// A Parameters with one real and one integer, parsed from the words given.
Parameters parsed(std::vector<std::string> words) {
    Parameters par("test");
    par.add_real("x", 1.0, "m", "a length", between(-1e6, 1e6));
    par.add_int("n", 8, "-", "a count", between(1, 1000));
    std::vector<char*> argv{const_cast<char*>("test")};
    for (auto& w : words) argv.push_back(w.data());
    par.parse(static_cast<int>(argv.size()), argv.data());
    return par;
}
}  // namespace

// 1. One parse, one value: what is checked is what the problem reads; hexadecimal (which
// the check read as 16 and the problem as 0), inf, nan and overflow are refused.
TEST(Hostile, AValueIsParsedOnceAndOnlyDecimalNumbersPass) {
    EXPECT_EQ(parsed({"n=+16"}).integer("n"), 16);
    EXPECT_EQ(parsed({"x=-2.5e3"}).real("x"), -2500.0);
    EXPECT_EQ(parsed({"x=-0"}).real("x"), 0.0);
    for (const char* bad : {"n=0x10", "n=1e1", "n=16.0", "n= 16", "n=", "x=0x10", "x=0x1p4", "x=inf",
                                  "x=nan", "x=1e400", "x=1,5", "x=\xc2\xb5"}) {
        EXPECT_THROW(parsed({bad}), InputError) << bad;
    }
    expect_rejected("sod", "conserved_every=0x10", "conserved_every=0x10 is invalid");
    expect_rejected("sedov", "dim=2 bins=0x10", "not a decimal integer");
    expect_rejected("gravity", "N=0x10", "parameter N=0x10 is invalid");
}

// 10. A key given twice on the command line, or twice in a file, is refused; the command
// line may override the file (the documented order).
TEST(Hostile, ARepeatedKeyIsRefused) {
    EXPECT_THROW(parsed({"n=4", "n=5"}), InputError);
    expect_rejected("sod", "N=160 N=320", "given twice on the command line");
    const std::string dir = fresh_dir("twice");
    fs::create_directories(dir);
    std::ofstream(dir + "/twice.par") << "N = 160\nN = 320\n";
    expect_rejected("sod", "params=" + dir + "/twice.par", "given twice");
    expect_rejected("sod", "params=" + dir + "/twice.par params=" + dir + "/twice.par", "given twice");
}

// 6. A parameter file must be a readable regular file of bounded size; a UTF-8 byte-order
// mark is skipped.
TEST(Hostile, AParameterFileMustBeASmallRegularFile) {
    const std::string dir = fresh_dir("parfiles");
    fs::create_directories(dir);
    expect_rejected("sod", "params=" + dir, "not a regular file");
    expect_rejected("sod", "params=/dev/zero", "not a regular file");
    std::ofstream(dir + "/big.par") << std::string(2 << 20, '#');
    expect_rejected("sod", "params=" + dir + "/big.par", "larger than");
    std::ofstream(dir + "/bom.par") << "\xEF\xBB\xBFN = 160\n";
    const auto r = run_ok("sod", "params=" + dir + "/bom.par t_end=0.02 dt_out=0.02 out=" + dir + "/out");
    EXPECT_EQ(r.result.at("particles"), "180");
}

// 7. An output path that cannot be a directory to write in is refused input (exit 2),
// and running out of memory is reported as such, exit 2.
TEST(Hostile, ABadOutputPathIsRefused) {
    const std::string dir = fresh_dir("outpaths");
    fs::create_directories(dir);
    std::ofstream(dir + "/file") << "x";
    fs::create_symlink(dir + "/loop-a", dir + "/loop-b");
    fs::create_symlink(dir + "/loop-b", dir + "/loop-a");
    for (const std::string& out : {dir + "/file", std::string("/dev/null"), std::string("/proc/self"),
                                  dir + "/loop-a", dir + "/file/below", std::string(5000, 'a')}) {
        const auto r = run_problem("sod", "N=160 out=" + out);
        EXPECT_EQ(r.exit_code, 2) << out.substr(0, 80) << "\n" << r.output;
        EXPECT_NE(r.output.find("output directory"), std::string::npos) << r.output;
    }
    EXPECT_EQ(guarded_main("test", [] { throw std::bad_alloc(); }), 2);
    EXPECT_EQ(guarded_main("test", [] { throw std::logic_error("a bug"); }), 1);
}

// 11. The *.partial files of a run killed from outside are removed at the next start.
TEST(Hostile, StalePartialFilesAreRemovedAtTheNextStart) {
    const std::string dir = fresh_dir("stale");
    fs::create_directories(dir);
    std::ofstream(dir + "/snap_0007.dat.partial") << "half a snapshot";
    const auto r = run_ok("sod", "N=160 t_end=0.02 dt_out=0.02 out=" + dir);
    EXPECT_FALSE(fs::exists(dir + "/snap_0007.dat.partial"));
    EXPECT_NE(r.output.find("removed 1 unfinished"), std::string::npos) << r.output;
}

// 2, 3, 5, 8. Sizes and physical parameters have ranges; the snapshot count is bounded;
// the particle count is checked against the memory before anything is made, and every
// parameter before the first file.
TEST(Hostile, ImpossibleSizesAndRunsAreRefusedBeforeAnythingIsWritten) {
    expect_rejected("cliff", "floor_length=1e300", "floor_length=1e300 is invalid");
    expect_rejected("sod", "dt_out=1e-300", "dt_out=1e-300 is invalid");
    expect_rejected("sod", "dt_out=1e-6", "more than max_snapshots = 1000");
    expect_rejected("rings", "dx=1e-300", "dx=1e-300 is invalid");
    expect_rejected("rings", "dx=0.006", "a ring needs 2 to 1000 particles across");
    expect_rejected("noh", "dim=3 N=400", "bytes");
    expect_rejected("sedov", "dim=2 bins=1000000000000000", "bins=1000000000000000 is invalid");
    expect_rejected("collapse", "n=6 t_end=0.1 beta_visc=1e300", "beta_visc=1e300 is invalid");
    expect_rejected("sod", "alpha_switch=true alpha_min=2", "alpha_min = 2 is above alpha_visc = 1");
}

// 4. A blast too weak, a gas too dense or a plate too short to measure is refused with
// the reason; a result that is not finite is a failed run (exit 3), never exit 0.
TEST(Hostile, AMeaninglessComparisonIsRefusedAndANonFiniteResultFails) {
    expect_rejected("sedov", "dim=2 N=16 E=1e-10", "the shock radius at t_end");
    expect_rejected("sedov", "dim=2 N=16 rho0=1e10", "the shock radius at t_end");
    expect_rejected("sedov", "dim=2 N=16 p0=1", "is not small against the post-shock pressure");
    expect_rejected("plate", "ny=4 L=1e-3", "thin-plate theory needs");
    expect_rejected("plate", "ny=4 t_end=0.2", "shorter than 1.3 periods");
    expect_rejected("sod", "t_end=0.3", "the waves of the periodic image enter it");
    const std::string dir = fresh_dir("nonfinite");
    EXPECT_THROW(write_result_line(dir, "result: problem=x L1_rho=-nan N=5"), RunError);
    EXPECT_THROW(write_result_line(dir, "result: problem=x E=inf"), RunError);
    EXPECT_FALSE(fs::exists(dir + "/result.txt"));
    fs::create_directories(dir);
    write_result_line(dir, "result: problem=x kernel=cubic L1_rho=1e-3 N=5");
    EXPECT_TRUE(fs::exists(dir + "/result.txt"));
}

// 5, 9. A run that cannot end within max_steps is refused at its first step with what
// limits the step; a run that reaches max_cpu_s stops with exit 3 and keeps its
// snapshots. (The step-collapse message was given for t_end = 1e20 at a healthy dt.)
TEST(Hostile, ARunThatCannotEndSaysWhyAndStops) {
    expect_rejected("sod", "t_end=1e20", "t_end=1e20 is invalid");
    expect_rejected("plate", "ny=4 E=1e12 t_end=0.35", "steps away at the first time step");
    expect_rejected("sod", "N=160 max_steps=20", "more than max_steps = 20");
    const std::string dir = fresh_dir("cpu");
    const auto r = run_problem("sod", "N=3200 dt_out=0.01 max_cpu_s=0.2 out=" + dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("past max_cpu_s = 0.2"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir + "/snap_0000.dat"));
    EXPECT_FALSE(fs::exists(dir + "/result.txt"));
}

// 9. A restart reads only a state of the same problem, scene and parameters: a missing or
// damaged state file, another problem's, a changed physics parameter or particle count
// are refused (exit 2, nothing written); what steers the run (t_end) may change.
TEST(Hostile, ARestartRefusesAStateItCannotContinue) {
    const std::string dir = fresh_dir("restart-source");
    ASSERT_EQ(run_problem("sod", "N=200 t_end=0.05 dt_out=0.025 quiet=true out=" + dir).exit_code, 0);
    const std::string snap = dir + "/snap_0001.dat";
    expect_rejected("sod", "N=200 restart=" + dir + "/snap_0009.dat", "is not a readable regular file");
    expect_rejected("sod", "N=200 restart=/dev/zero", "is not a readable regular file");
    expect_rejected("sod", "N=200 gamma=1.6 restart=" + snap, "gamma = 1.6 here, but gamma = 1.4 in");
    expect_rejected("sod", "N=400 restart=" + snap, "N = 400 here, but N = 200");
    expect_rejected("sedov", "restart=" + snap, "it is a state of 'sod', not of 'sedov'");
    expect_rejected("sod", "N=200 t_end=0.02 restart=" + snap, "t_end = 0.02 s must be later");
    {  // cut short
        std::ifstream in(dir + "/snap_0001.state", std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(dir + "/cut.state", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
        std::ofstream(dir + "/junk.state", std::ios::binary) << "this is not the state of any run, only some text";
    }
    expect_rejected("sod", "N=200 restart=" + dir + "/cut.state", "it ends early");
    expect_rejected("sod", "N=200 restart=" + dir + "/junk.state", "it does not begin as one");
    EXPECT_EQ(run_problem("sod", "N=200 t_end=0.1 quiet=true restart=" + snap + " out=" + fresh_dir("restart-on")).exit_code, 0);
}
