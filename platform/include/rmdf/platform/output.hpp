// Writing a command's outputs so that none is lost or half-written: every write and close checked
// (a full disk is a failure, not a success), every file written to a temporary beside it and
// renamed into place only when all of the command's outputs were written, a device or a pipe
// (/dev/stdout, /dev/full, a FIFO) written directly (never replaced by a rename), and a failure
// that names the file and the cause (errno) after removing what it had begun.
#pragma once

#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace rmdf {

/// An output that could not be written: the file ("standard output" for -) and the cause.
struct Write_error : std::runtime_error {
    Write_error(const std::string& file_, int err_);
    Write_error(const std::string& file_, const std::string& why);
    std::string file;
    int err = 0;  ///< errno, when the cause is one
};

/// The outputs of one command, written together by commit(): nothing is visible until every one of
/// them was written, flushed and closed.  "-" is standard output (at most one output may be).
class Output_set {
public:
    /// Stages `bytes` for `path`; an empty path is skipped.
    void add(const std::string& path, std::string bytes);
    /// Writes every staged output: regular files to temporaries beside them (created exclusively,
    /// written, fsync'ed and closed, each step checked), then devices, pipes and standard output
    /// directly, then renames the temporaries into place.  \throws Write_error (the temporaries
    /// removed, nothing renamed).
    void commit();
    ~Output_set();

private:
    struct Item {
        std::string path, bytes, tmp;
    };
    std::vector<Item> items_;
    void discard();
};

/// Writes all of `bytes` to the file descriptor `fd` (retrying short writes); \throws Write_error.
void write_all(int fd, const std::string& bytes, const std::string& name);

/// Whether `path` names an existing file that is not a regular file (a device, a FIFO, a socket):
/// such a file is written in place, not through a temporary and a rename.
bool special_file(const std::string& path);

/// The absolute path of an existing file, links and `.`/`..` resolved (realpath), or "" where there is none.
std::string real_path(const std::string& path);

/// A temporary file beside `path` for a streamed output (its name; created exclusively), to be
/// renamed into place by publish() or removed by discard_temporary().  \throws Write_error.
std::string temporary_beside(const std::string& path);
/// Renames the temporary into place (fsync'ed first).  \throws Write_error.
void publish(const std::string& tmp, const std::string& path);
void discard_temporary(const std::string& tmp);

/// A streamed output: `write` fills a stream on a temporary beside `path` (a device or a pipe in
/// place), renamed into place when it was written whole; a Write_error from `write` is said of `path`.
/// \throws Write_error (the temporary removed).
void stream_to(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Flushes standard output and checks that nothing written to it was lost (a full disk, a closed
/// pipe).  \throws Write_error("standard output", errno).
void finish_stdout();

}  // namespace rmdf
