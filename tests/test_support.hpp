// tests/test_support.hpp -- helpers shared by the tests: reading reference tables and
// running a problem binary.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

const std::string& test_binary_dir();

// Rows of numbers of a whitespace table; '#' lines and non-numeric words ("5/3") skipped.
inline std::vector<std::vector<double>> read_table(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<double>> rows;
    std::string line, word;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::vector<double> row;
        while (s >> word) {
            std::size_t used = 0;
            try {
                const double x = std::stod(word, &used);
                if (used == word.size()) row.push_back(x);
            } catch (const std::exception&) {
            }
        }
        if (!row.empty()) rows.push_back(row);
    }
    return rows;
}

struct ProcessResult {
    int exit_code;
    std::string output;  // stdout and stderr together
    std::map<std::string, std::string> result;  // key=value of the `result:` line
    double value(const std::string& key) const { return std::stod(result.at(key)); }
};

// Runs build/<problem> with the given arguments and collects its output.
inline ProcessResult run_problem(const std::string& problem, const std::string& args) {
    const std::string command = test_binary_dir() + "/" + problem + " " + args + " 2>&1";
    ProcessResult r{-1, {}, {}};
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buffer;
    while (fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::istringstream lines(r.output);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind("result:", 0) != 0) continue;
        std::istringstream words(line.substr(7));
        std::string word;
        while (words >> word) {
            const auto eq = word.find('=');
            if (eq != std::string::npos) r.result[word.substr(0, eq)] = word.substr(eq + 1);
        }
    }
    return r;
}

// A scratch directory for one test's output (removed first, so that it starts empty).
inline std::string fresh_dir(const std::string& name) {
    namespace fs = std::filesystem;
    const std::string dir = (fs::temp_directory_path() / ("shatter-test-" + name)).string();
    fs::remove_all(dir);
    return dir;
}

// Runs a problem that must succeed; a failure reports its output (and the test's reads of
// its result then fail too).
inline ProcessResult run_ok(const std::string& problem, const std::string& args) {
    ProcessResult r = run_problem(problem, args);
    EXPECT_EQ(r.exit_code, 0) << problem << " " << args << "\n" << r.output;
    return r;
}

// Each bad input: non-zero exit, a message that names the problem, no output directory.
// (The directory is named after the process and a count: the test shards run side by side.)
inline void expect_rejected(const std::string& problem, const std::string& args, const std::string& says) {
    static int count = 0;
    const std::string dir = fresh_dir("bad-" + std::to_string(getpid()) + "-" + std::to_string(++count));
    const auto r = run_problem(problem, args + " out=" + dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << " printed:\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir)) << args << " wrote " << dir;
}

