// io.hpp -- files written whole or not at all, and column-labelled text tables.
//
// Every output file is written to `NAME.partial` and renamed onto NAME only once it is
// complete and flushed (rename is atomic on POSIX file systems), so a crash, a full
// disk or a non-finite stop never leaves a half-written result under the real name.
// A run's output directory is made ready by prepare_output_directory before the first
// file: it must be (or become) a directory that this process can write in, else the input
// is refused (InputError, exit 2) and nothing is left behind; `*.partial` files left by a
// run killed from outside are removed then (so two runs must not share a directory at
// the same time: the second would remove the first one's unfinished files).
// Tables are plain text with a `#` header and a numbered column legend, e.g.
//   # [01 x] [02 rho] [03 v_x]
// which gnuplot reads with `using 1:2` and a person can read too.
// (The bodies: io.cpp, compiled once into the library.)
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace shatter {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();
    std::ofstream& stream() { return out_; }

    // Makes the file visible under its real name; until then nothing is.
    void commit();

private:
    std::string path_, partial_;
    std::ofstream out_;
    bool committed_ = false;
};

void write_file_atomically(const std::string& path, const std::string& text);

// Makes `dir` the place of a run's output: creates it if it is missing, checks that a file
// can be created in it (by creating and removing one), and removes the `*.partial` files
// of an earlier run killed from outside (io.hpp writes every file as NAME.partial first).
// A path that is not a directory, cannot be created or cannot be written in (an existing
// file, the null device, /proc, a symbolic-link loop, a read-only file system) is refused
// with InputError, and a directory created here is removed again.
void prepare_output_directory(const std::string& dir);

// Prints a problem's `result: key=value ...` line and stores it as DIR/result.txt, unless
// a value in it is not finite (nan, inf): then the run has failed (RunError, exit 3) and
// no result.txt is written.
void write_result_line(const std::string& dir, const std::string& line);

// "# [01 x] [02 rho] ..." for a list of column names.
std::string column_legend(const std::vector<std::string>& names);

// The output of a study of several runs in one directory (out/params.txt, out/run_NN/):
// a later run's input can still be refused (exit 2) after an earlier one wrote. refused()
// then takes back what the study wrote: the directory if this study created it, else the
// names it added to it, so that a refused input leaves nothing.
class StudyOutput {
public:
    explicit StudyOutput(const std::string& dir);
    void refused() const;

private:
    std::string dir_;
    bool existed_ = false;
    std::vector<std::filesystem::path> before_;
};

}  // namespace shatter
