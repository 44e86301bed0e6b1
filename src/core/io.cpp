// io.cpp -- the bodies of io.hpp (what each does: the comments there).
#include "core/io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

#include "core/errors.hpp"

namespace shatter {

void write_file_atomically(const std::string& path, const std::string& text) {
    AtomicFile file(path);
    file.stream() << text;
    file.commit();
}

void prepare_output_directory(const std::string& dir) {
    namespace fs = std::filesystem;
    const std::string name = "output directory '" + shown(dir) + "'";
    if (dir.empty()) throw InputError("no " + name);
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (ec && ec != std::errc::no_such_file_or_directory) throw InputError("cannot use " + name + ": " + ec.message());
    fs::path created;  // the highest directory this call creates
    if (fs::exists(status)) {
        if (!fs::is_directory(status)) throw InputError("cannot use " + name + ": it exists and is not a directory");
    } else {
        for (fs::path p = fs::absolute(dir, ec); !ec && !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
            created = p;
            if (p == p.parent_path()) break;
        }
        fs::create_directories(dir, ec);
        if (ec) {
            const std::string why = ec.message();
            if (!created.empty()) fs::remove_all(created, ec);
            throw InputError("cannot create " + name + ": " + why);
        }
    }
    std::string probe = dir + "/.shatter-probe-XXXXXX";
    const int fd = mkstemp(probe.data());
    if (fd < 0) {
        const std::string why = std::strerror(errno);
        if (!created.empty()) fs::remove_all(created, ec);
        throw InputError("cannot write in " + name + ": " + why);
    }
    close(fd);
    std::remove(probe.c_str());
    int stale = 0;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string file = entry.path().filename().string();
        if (file.size() > 8 && file.ends_with(".partial") && entry.is_regular_file(ec) && fs::remove(entry.path(), ec)) {
            ++stale;
        }
    }
    if (stale > 0) std::printf("removed %d unfinished *.partial file(s) of an earlier run from %s\n", stale, dir.c_str());
}

void write_result_line(const std::string& dir, const std::string& line) {
    std::string bad;
    std::size_t start = 0;
    while (start < line.size()) {
        const std::size_t end = std::min(line.find(' ', start), line.size());
        const std::string word = line.substr(start, end - start);
        const std::size_t eq = word.find('=');
        if (eq != std::string::npos) {
            const std::string value = word.substr(eq + 1);
            char* used = nullptr;
            const double x = std::strtod(value.c_str(), &used);  // a number, or text (kernel=cubic)
            const bool number = !value.empty() && used == value.c_str() + value.size();
            if (number && !std::isfinite(x)) bad += (bad.empty() ? "" : ", ") + word;
        }
        start = end + 1;
    }
    if (!bad.empty()) {
        throw RunError("the result is not finite (" + bad + "): the run failed; its line was\n" + line);
    }
    std::printf("%s\n", line.c_str());
    write_file_atomically(dir + "/result.txt", line + "\n");
}

std::string column_legend(const std::vector<std::string>& names) {
    std::string s = "#";
    char buffer[32];
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::snprintf(buffer, sizeof buffer, " [%02zu ", i + 1);
        s += buffer + names[i] + "]";
    }
    return s + "\n";
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    const auto parent = std::filesystem::path(path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    out_.open(partial_);
    if (!out_) throw std::runtime_error("cannot open '" + partial_ + "' for writing");
    out_.precision(10);
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        out_.close();
        std::remove(partial_.c_str());
    }
}

void AtomicFile::commit() {
    out_.flush();
    if (!out_) throw std::runtime_error("write to '" + partial_ + "' failed (disk full?)");
    out_.close();
    std::filesystem::rename(partial_, path_);
    committed_ = true;
}

StudyOutput::StudyOutput(const std::string& dir) : dir_(dir) {
    std::error_code ec;  // a path that cannot even be looked at is refused just below
    existed_ = std::filesystem::exists(dir, ec);
    prepare_output_directory(dir);
    if (existed_) {
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) before_.push_back(entry.path());
    }
}

void StudyOutput::refused() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!existed_) {
        fs::remove_all(dir_, ec);
        return;
    }
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
        if (std::find(before_.begin(), before_.end(), entry.path()) == before_.end()) fs::remove_all(entry.path(), ec);
    }
}

}  // namespace shatter
