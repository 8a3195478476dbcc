#include "engine/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <xxhash.h>

#include "engine/faults/injected_faults.h"

namespace s2d::io {

namespace {
std::atomic<bool> g_checksums_refuse{true};

// A writer killed between creating its temporary file and the rename leaves NAME.tmp-PID
// beside NAME. The next write of NAME removes those whose process is gone and leaves those of
// a writer still running (or of a process that took over the number: harmless, kept).
void remove_abandoned_temporaries(const std::filesystem::path& path) {
    const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
    const std::string prefix = path.filename().string() + ".tmp-";
    std::error_code ec;
    std::filesystem::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const pid_t pid = pid_t(std::stol(digits));
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(pid, 0) != 0 && errno == ESRCH) {
            std::error_code ignored;
            std::filesystem::remove(it->path(), ignored);
        }
    }
}
}  // namespace

bool checksums_refuse() { return g_checksums_refuse.load(std::memory_order_relaxed); }

#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
void accept_wrong_checksums_for_fuzzing() { g_checksums_refuse.store(false, std::memory_order_relaxed); }
#endif

void write_file_atomically(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
    std::filesystem::path tmp = path;
    tmp += ".tmp-" + std::to_string(::getpid());
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw FileError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    size_t done = 0;
    // A kill in the middle of the write (tests: S2D_INJECT_FAULT=kill-in-write:NAME): half the
    // bytes reach the temporary file, the target is not touched.
    if (auto name = faults::injected_fault("kill-in-write"); name && path.filename() == *name) {
        if (::write(fd, bytes.data(), bytes.size() / 2) >= 0) ::fsync(fd);
        ::kill(::getpid(), SIGKILL);
    }
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            int e = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            throw FileError(path.string() + ": write failed (" + std::strerror(e) + ")");
        }
        done += size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        int e = errno;
        ::unlink(tmp.c_str());
        throw FileError(path.string() + ": cannot flush to disk (" + std::strerror(e) + ")");
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        int e = errno;
        ::unlink(tmp.c_str());
        throw FileError(path.string() + ": cannot replace the file (" + std::strerror(e) + ")");
    }
    // Make the rename itself durable.
    std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
    int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    remove_abandoned_temporaries(path);
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    write_file_atomically(path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::string read_file(const std::filesystem::path& path, std::uintmax_t most_bytes) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > most_bytes)
        throw FileError(path.string() + ": " + std::to_string(bytes) +
                        " bytes, more than s2d reads from such a file (" + std::to_string(most_bytes >> 20) + " MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileError(path.string() + ": cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

uint64_t checksum(std::span<const uint8_t> bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

}  // namespace s2d::io
