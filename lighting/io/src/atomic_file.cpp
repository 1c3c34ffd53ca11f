// Atomic saves with POSIX calls: create exclusively, write, fsync, rename, fsync the directory.
#include "previs/io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <utility>

namespace previs::io {

namespace {

std::filesystem::path parent_dir(const std::filesystem::path& file) {
    return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

// ".STEM.tmp": what every temporary of `file` starts with; PID-RANDOM and the extension follow.
std::string temporary_prefix(const std::filesystem::path& file) {
    std::string prefix(1, '.');
    prefix += file.stem().string();
    return prefix += ".tmp";
}

// The pid in a temporary's name ".STEM.tmpPID-HEX.EXT" of `file`, or 0 if it is no such name.
// (Saves before random names wrote ".STEM.tmpPID-N.EXT": the same shape.)
pid_t temporary_owner(std::string_view name, std::string_view prefix, std::string_view extension) {
    if (!name.starts_with(prefix) || !name.ends_with(extension)) return 0;
    name = name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
    const auto dash = name.find('-');
    if (dash == 0 || dash == std::string_view::npos || dash + 1 == name.size()) return 0;
    const std::string_view pid = name.substr(0, dash), tag = name.substr(dash + 1);
    if (pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string_view::npos) return 0;
    if (tag.find_first_not_of("0123456789abcdef") != std::string_view::npos) return 0;
    return pid_t(std::stol(std::string(pid)));
}

// Temporaries of `file` whose process is gone: a save killed before its rename. A live process's
// temporaries (its save may be in flight) and anything but such names are left alone.
void remove_dead_temporaries(const std::filesystem::path& file) {
    DIR* dir = ::opendir(parent_dir(file).c_str());
    if (!dir) return;
    const std::string prefix = temporary_prefix(file), extension = file.extension().string();
    while (const dirent* entry = ::readdir(dir)) {
        const pid_t owner = temporary_owner(entry->d_name, prefix, extension);
        if (owner <= 0 || owner == ::getpid()) continue;
        if (::kill(owner, 0) == 0 || errno != ESRCH) continue;
        ::unlinkat(::dirfd(dir), entry->d_name, 0);  // a link is removed, never followed
    }
    ::closedir(dir);
}

std::string random_tag() {
    thread_local std::mt19937_64 generator{std::random_device{}()};
    char tag[17];
    std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(generator()));
    return tag;
}

}  // namespace

TemporaryFile::TemporaryFile(std::filesystem::path target, std::filesystem::path path, std::string what, int fd)
    : target_(std::move(target)), path_(std::move(path)), what_(std::move(what)), fd_(fd) {}

TemporaryFile::TemporaryFile(TemporaryFile&& other) noexcept
    : target_(std::move(other.target_)),
      path_(std::exchange(other.path_, {})),
      what_(std::move(other.what_)),
      fd_(std::exchange(other.fd_, -1)) {}

TemporaryFile::~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
}

Error TemporaryFile::failure(std::string_view step, int error) const {
    return Error{target_.string() + ": " + what_ + ": " + std::string(step) + ": " + std::strerror(error)};
}

Result<TemporaryFile> TemporaryFile::create(const std::filesystem::path& target, std::string_view what) {
    remove_dead_temporaries(target);
    const std::string stem = temporary_prefix(target) + std::to_string(::getpid()) + "-";
    for (int attempt = 0;; ++attempt) {
        std::filesystem::path path = parent_dir(target) / (stem + random_tag() + target.extension().string());
        // O_EXCL: never write through a file (or link) someone else left under that name.
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            // A replaced file keeps its permissions rather than taking the umask's.
            if (struct stat old{}; ::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode))
                ::fchmod(fd, old.st_mode & 07777);
            return TemporaryFile(target, std::move(path), std::string(what), fd);
        }
        if (const int error = errno; error != EEXIST || attempt == 8)
            return fail(target.string() + ": " + std::string(what) + ": create temporary: " + std::strerror(error));
    }
}

Result<void> TemporaryFile::write(std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return std::unexpected(failure("write", errno));
        }
        bytes.remove_prefix(std::size_t(n));
    }
    return {};
}

Result<void> TemporaryFile::commit(const BeforeRename& before_rename) {
    // Without the fsync a crash soon after the rename can leave the new name on an empty file;
    // close() is where some file systems (NFS) report a failed write.
    if (::fsync(fd_) != 0) return std::unexpected(failure("fsync", errno));
    const int closed = ::close(std::exchange(fd_, -1));
    if (closed != 0) return std::unexpected(failure("close", errno));
    if (before_rename)
        if (auto hook = before_rename(path_); !hook) return hook;
    if (::rename(path_.c_str(), target_.c_str()) != 0) return std::unexpected(failure("rename", errno));
    path_.clear();
    // Makes the rename itself durable. Best effort: the new contents are complete under the name
    // already, and some file systems refuse to sync a directory; failing now could not bring the
    // old file back anyway.
    if (const int dir = ::open(parent_dir(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return {};
}

Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content,
                               const BeforeRename& before_rename) {
    auto temporary = TemporaryFile::create(file, "cannot save");
    if (!temporary) return std::unexpected(temporary.error());
    if (auto written = temporary->write(content); !written) return written;
    return temporary->commit(before_rename);
}

}  // namespace previs::io
