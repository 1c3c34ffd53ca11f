// Atomic saves with POSIX calls: create, write, fsync, rename, fsync the directory.
#include "previs/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace previs::io {

namespace {

std::string describe_failure(const std::filesystem::path& file, std::string_view what, std::string_view step,
                             int error) {
    return file.string() + ": " + std::string(what) + ": " + std::string(step) + ": " + std::strerror(error);
}

void remove_quietly(const std::filesystem::path& file) {
    std::error_code ignored;
    std::filesystem::remove(file, ignored);
}

std::filesystem::path parent_dir(const std::filesystem::path& file) {
    return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

// Writes all of `content`, however the kernel splits it.
bool write_all(int fd, std::string_view content) {
    while (!content.empty()) {
        const ssize_t n = ::write(fd, content.data(), content.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        content.remove_prefix(std::size_t(n));
    }
    return true;
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& file) {
    // The pid keeps processes apart, the counter threads and repeated saves of one process.
    static std::atomic<unsigned> counter{0};
    std::string name(1, '.');
    name += file.stem().string();
    name += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    name += file.extension().string();
    return parent_dir(file) / name;
}

Result<void> replace_with_temporary(const std::filesystem::path& file, const std::filesystem::path& temporary,
                                    std::string_view what, const BeforeRename& before_rename) {
    const auto failed = [&](std::string_view step, int error) {
        remove_quietly(temporary);
        return fail(describe_failure(file, what, step, error));
    };
    // Without the fsync a crash soon after the rename can leave the new name on an empty file.
    const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return failed("open temporary", errno);
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        return failed("fsync", error);
    }
    ::close(fd);
    if (before_rename) {
        if (auto hook = before_rename(temporary); !hook) {
            remove_quietly(temporary);
            return hook;
        }
    }
    if (::rename(temporary.c_str(), file.c_str()) != 0) return failed("rename", errno);
    // Makes the rename itself durable. Best effort: the new contents are complete under the name
    // already, and some file systems refuse to sync a directory; failing now could not bring the
    // old file back anyway.
    if (const int dir = ::open(parent_dir(file).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return {};
}

Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content) {
    return write_file_atomic(file, content, {});
}

Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content,
                               const BeforeRename& before_rename) {
    const std::filesystem::path temporary = temporary_path(file);
    // O_EXCL: never write through a file (or link) someone else left under that name.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return fail(describe_failure(file, "cannot save", "create temporary", errno));
    // A replaced file keeps its permissions rather than taking the umask's.
    if (struct stat old{}; ::stat(file.c_str(), &old) == 0 && S_ISREG(old.st_mode))
        ::fchmod(fd, old.st_mode & 07777);
    if (!write_all(fd, content)) {
        const int error = errno;
        ::close(fd);
        remove_quietly(temporary);
        return fail(describe_failure(file, "cannot save", "write", error));
    }
    // close() is where some file systems (NFS) report a failed write.
    if (::close(fd) != 0) {
        const int error = errno;
        remove_quietly(temporary);
        return fail(describe_failure(file, "cannot save", "close", error));
    }
    return replace_with_temporary(file, temporary, "cannot save", before_rename);
}

}  // namespace previs::io
