// Outputs written whole or not at all (rmdf/platform/output.hpp).
#include "rmdf/platform/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rmdf {

namespace {
std::string shown(const std::string& file) { return file == "-" ? "standard output" : file; }
}  // namespace

Write_error::Write_error(const std::string& file_, int err_)
    : std::runtime_error(shown(file_) + ": cannot be written: " + std::strerror(err_)), file(shown(file_)), err(err_) {}
Write_error::Write_error(const std::string& file_, const std::string& why)
    : std::runtime_error(shown(file_) + ": cannot be written: " + why), file(shown(file_)) {}

void write_all(int fd, const std::string& bytes, const std::string& name) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Write_error(name, errno);
        }
        if (n == 0) throw Write_error(name, ENOSPC);
        done += static_cast<std::size_t>(n);
    }
}

bool special_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

std::string real_path(const std::string& path) {
    char* r = ::realpath(path.c_str(), nullptr);
    std::string s = r ? std::string(r) : std::string();
    std::free(r);
    return s;
}

std::string temporary_beside(const std::string& path) {
    // exclusively created, so that two commands writing the same file do not share a temporary
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + (attempt ? "-" + std::to_string(attempt) : "");
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd >= 0) {
            ::close(fd);
            return tmp;
        }
        if (errno != EEXIST) throw Write_error(path, errno);
    }
    throw Write_error(path, EEXIST);
}

void publish(const std::string& tmp, const std::string& path) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw Write_error(path, errno);
    const bool synced = ::fsync(fd) == 0;
    const int e = errno;
    if (::close(fd) != 0 || !synced) throw Write_error(path, synced ? errno : e);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Write_error(path, errno);
}

void discard_temporary(const std::string& tmp) {
    if (!tmp.empty()) std::remove(tmp.c_str());
}

void Output_set::add(const std::string& path, std::string bytes) {
    if (path.empty()) return;
    for (const Item& i : items_)
        if (path == "-" && i.path == "-") throw Write_error("-", "only one output can be standard output");
    items_.push_back({path, std::move(bytes), ""});
}

void Output_set::discard() {
    for (Item& i : items_) {
        discard_temporary(i.tmp);
        i.tmp.clear();
    }
}

Output_set::~Output_set() { discard(); }

namespace {
/// Writes bytes to the file at `at` (opened with `flags`), fsync'ed when `sync`, closed, each step
/// checked; a failure names `name`.
void write_file(const std::string& at, int flags, const std::string& bytes, const std::string& name, bool sync) {
    const int fd = ::open(at.c_str(), flags | O_CLOEXEC);
    if (fd < 0) throw Write_error(name, errno);
    try {
        write_all(fd, bytes, name);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (sync && ::fsync(fd) != 0 && errno != EINVAL) {
        const int e = errno;
        ::close(fd);
        throw Write_error(name, e);
    }
    if (::close(fd) != 0) throw Write_error(name, errno);
}
}  // namespace

void Output_set::commit() {
    try {
        // 1. the regular files, to temporaries
        for (Item& i : items_) {
            if (i.path == "-" || special_file(i.path)) continue;
            i.tmp = temporary_beside(i.path);
            write_file(i.tmp, O_WRONLY | O_TRUNC, i.bytes, i.path, true);
        }
        // 2. devices, pipes and standard output, in place
        for (Item& i : items_) {
            if (!i.tmp.empty()) continue;
            if (i.path == "-") {
                std::cout.flush();
                std::fflush(stdout);
                write_all(STDOUT_FILENO, i.bytes, "-");
                continue;
            }
            write_file(i.path, O_WRONLY, i.bytes, i.path, false);
        }
        // 3. every output written: the temporaries into place
        for (Item& i : items_)
            if (!i.tmp.empty()) {
                if (std::rename(i.tmp.c_str(), i.path.c_str()) != 0) throw Write_error(i.path, errno);
                i.tmp.clear();
            }
    } catch (...) {
        discard();
        throw;
    }
}

void stream_to(const std::string& path, const std::function<void(std::ostream&)>& write) {
    const bool direct = special_file(path);
    const std::string tmp = direct ? "" : temporary_beside(path);
    try {
        std::ofstream out(direct ? path : tmp, std::ios::binary);
        if (!out) throw Write_error(path, errno ? errno : EIO);
        try {
            write(out);
        } catch (const Write_error& e) {  // (a writer that names no file: this one)
            throw Write_error(path, e.err ? e.err : EIO);
        }
        out.close();
        if (!out) throw Write_error(path, errno ? errno : EIO);
        if (!direct) publish(tmp, path);
    } catch (...) {
        discard_temporary(tmp);
        throw;
    }
}

void finish_stdout() {
    std::cout.flush();
    if (!std::cout) throw Write_error("-", errno ? errno : EIO);
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw Write_error("-", errno ? errno : EIO);
}

}  // namespace rmdf
