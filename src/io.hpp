// io.hpp -- files written whole or not at all, and column-labelled text tables.
//
// Every output file is written to `NAME.partial` and renamed onto NAME only once it is
// complete and flushed (rename is atomic on POSIX file systems), so a crash, a full
// disk or a non-finite stop never leaves a half-written result under the real name.
// Tables are plain text with a `#` header and a numbered column legend, e.g.
//   # [01 x] [02 rho] [03 v_x]
// which gnuplot reads with `using 1:2` and a person can read too.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace shatter {

class AtomicFile {
public:
    explicit AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
        const auto parent = std::filesystem::path(path_).parent_path();
        if (!parent.empty()) std::filesystem::create_directories(parent);
        out_.open(partial_);
        if (!out_) throw std::runtime_error("cannot open '" + partial_ + "' for writing");
        out_.precision(10);
    }
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile() {
        if (!committed_) {
            out_.close();
            std::remove(partial_.c_str());
        }
    }
    std::ofstream& stream() { return out_; }

    // Makes the file visible under its real name; until then nothing is.
    void commit() {
        out_.flush();
        if (!out_) throw std::runtime_error("write to '" + partial_ + "' failed (disk full?)");
        out_.close();
        std::filesystem::rename(partial_, path_);
        committed_ = true;
    }

private:
    std::string path_, partial_;
    std::ofstream out_;
    bool committed_ = false;
};

inline void write_file_atomically(const std::string& path, const std::string& text) {
    AtomicFile file(path);
    file.stream() << text;
    file.commit();
}

// "# [01 x] [02 rho] ..." for a list of column names.
inline std::string column_legend(const std::vector<std::string>& names) {
    std::string s = "#";
    char buffer[32];
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::snprintf(buffer, sizeof buffer, " [%02zu ", i + 1);
        s += buffer + names[i] + "]";
    }
    return s + "\n";
}

}  // namespace shatter
