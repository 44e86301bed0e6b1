// tests/main.cpp -- GoogleTest runner for `make test`.
//
// Usage: build/tests --bin=DIR [gtest flags]. DIR holds the problem binaries that the
// problem tests run (build/ or build-debug/). Ends with the plain summary line
// "tests: N passed, M failed" that CI reads.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "test_support.hpp"

namespace {
std::string& binary_dir_storage() {
    static std::string dir = "build";
    return dir;
}
}  // namespace

const std::string& test_binary_dir() { return binary_dir_storage(); }

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--bin=", 6) == 0) binary_dir_storage() = argv[i] + 6;
    }
    const int status = RUN_ALL_TESTS();
    const auto* unit = testing::UnitTest::GetInstance();
    std::printf("tests: %d passed, %d failed\n", unit->successful_test_count(), unit->failed_test_count());
    if (unit->test_to_run_count() == 0) {
        std::fprintf(stderr, "no test ran: check the --gtest_filter / TESTS pattern\n");
        return 1;
    }
    return status;
}
