/*---------------------------------------------------------------------------*\
Description
    Implementation of AtomicFiles.H: POSIX write/fsync/rename, and Linux
    renameat2(RENAME_EXCHANGE) for swapping folders.
\*---------------------------------------------------------------------------*/
#include "io/AtomicFiles.H"

#include "core/error/Error.H"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <csignal>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sgf {

namespace {

std::atomic<unsigned> tempCounter{0};

std::string errnoText(int e) { return std::strerror(e); }

[[noreturn]] void ioFail(const std::string& what, const fs::path& p, int e) {
    throw RunError("cannot " + what + " '" + p.string() + "': " + errnoText(e));
}

void fsyncPath(const fs::path& p, bool directory) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
    if (fd < 0) ioFail("open", p, errno);
    if (::fsync(fd) != 0 && errno != EINVAL) { // EINVAL: fs without fsync on folders
        const int e = errno;
        ::close(fd);
        ioFail("fsync", p, e);
    }
    ::close(fd);
}

fs::path parentOf(const fs::path& p) {
    fs::path par = p.parent_path();
    return par.empty() ? fs::path(".") : par;
}

std::string pidTag() { return std::to_string(static_cast<long>(::getpid())); }

} // namespace

void writeFileAtomic(const fs::path& file, const std::string& contents) {
    const fs::path dir = parentOf(file);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw RunError("cannot create folder '" + dir.string() + "': " + ec.message());

    const fs::path tmp =
        dir / ("." + file.filename().string() + ".tmp-" + pidTag() + "-" + std::to_string(tempCounter++));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) ioFail("create", tmp, errno);
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            ioFail("write", tmp, e);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const int e = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        ioFail("fsync", tmp, e);
    }
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        ioFail("close", tmp, e);
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        ioFail("rename onto", file, e);
    }
    fsyncPath(dir, true);
}

void writeFile(const fs::path& file, const std::string& contents) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) ioFail("create", file, errno);
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            ::close(fd);
            ioFail("write", file, e);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) ioFail("close", file, errno);
}

void syncTree(const fs::path& dir) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const auto st = it->symlink_status(ec);
        if (ec) break;
        if (fs::is_regular_file(st))
            fsyncPath(it->path(), false);
        else if (fs::is_directory(st))
            fsyncPath(it->path(), true);
    }
    if (ec) throw RunError("cannot walk folder '" + dir.string() + "': " + ec.message());
    fsyncPath(dir, true);
}

void replaceDirectoryAtomic(const fs::path& from, const fs::path& to) {
    const fs::path parent = parentOf(to);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(to, ec))) {
        if (std::rename(from.c_str(), to.c_str()) != 0) ioFail("move folder into", to, errno);
        fsyncPath(parent, true);
        return;
    }
    // Preferred: swap both names in one step, so `to` is never missing.
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
        fsyncPath(parent, true);
        fs::remove_all(from, ec); // now holds the old contents
        if (ec) throw RunError("cannot remove old folder '" + from.string() + "': " + ec.message());
        return;
    }
    const int e = errno;
    if (e != EINVAL && e != ENOSYS && e != ENOTSUP && e != EOPNOTSUPP) ioFail("swap folder into", to, e);

    // Fallback: old aside, new in, old deleted (restored if the move fails).
    const fs::path aside = parent / ("." + to.filename().string() + ".old-" + pidTag());
    fs::remove_all(aside, ec);
    if (std::rename(to.c_str(), aside.c_str()) != 0) ioFail("move aside", to, errno);
    if (std::rename(from.c_str(), to.c_str()) != 0) {
        const int e2 = errno;
        std::rename(aside.c_str(), to.c_str());
        ioFail("move folder into", to, e2);
    }
    fsyncPath(parent, true);
    fs::remove_all(aside, ec);
    if (ec) throw RunError("cannot remove old folder '" + aside.string() + "': " + ec.message());
}

TimeFolderTransaction::TimeFolderTransaction(const fs::path& caseDir, const std::string& timeName) {
    if (timeName.empty() || timeName.find('/') != std::string::npos || timeName[0] == '.')
        throw InputError("invalid time folder name '" + timeName + "'");
    target_ = caseDir / timeName;
    temp_ = caseDir / ("." + timeName + ".tmp-" + pidTag());
    std::error_code ec;
    fs::remove_all(temp_, ec); // stale leftover of an earlier process with this pid
    fs::create_directories(temp_, ec);
    if (ec) throw RunError("cannot create folder '" + temp_.string() + "': " + ec.message());
    current_ = temp_;
}

TimeFolderTransaction::~TimeFolderTransaction() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(temp_, ec);
    }
}

void TimeFolderTransaction::commit() {
    if (committed_) return;
    syncTree(temp_);
    replaceDirectoryAtomic(temp_, target_);
    committed_ = true;
    current_ = target_;
}

std::vector<std::string> removeStaleTemporaries(const fs::path& dir) {
    std::vector<std::string> removed;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), last; !ec && it != last; it.increment(ec)) {
        const std::string n = it->path().filename().string();
        if (n.size() < 2 || n[0] != '.') continue;
        std::size_t tag = n.rfind(".tmp-");
        std::size_t digits = tag == std::string::npos ? std::string::npos : tag + 5;
        if (tag == std::string::npos || tag == 0) {
            tag = n.rfind(".old-");
            digits = tag == std::string::npos || tag == 0 ? std::string::npos : tag + 5;
        }
        if (digits == std::string::npos || digits >= n.size()) continue;
        std::size_t end = digits;
        while (end < n.size() && std::isdigit(static_cast<unsigned char>(n[end]))) ++end;
        if (end == digits) continue;
        if (end < n.size()) { // ".tmp-<pid>-<n>" of writeFileAtomic
            if (n[end] != '-') continue;
            std::size_t k = end + 1;
            while (k < n.size() && std::isdigit(static_cast<unsigned char>(n[k]))) ++k;
            if (k != n.size() || k == end + 1) continue;
        }
        const long pid = std::stol(n.substr(digits, end - digits));
        if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue; // its writer still runs
        removed.push_back(n); // (removed after the walk: the folder is not changed under it)
    }
    std::vector<std::string> done;
    for (const auto& n : removed) {
        std::error_code rm;
        fs::remove_all(dir / n, rm);
        if (!rm) done.push_back(n);
    }
    return done;
}

std::string timeNameOfFolder(const fs::path& dir) {
    fs::path p = dir;
    if (p.filename().empty()) p = p.parent_path(); // trailing '/'
    const std::string n = p.filename().string();
    const auto pos = n.rfind(".tmp-");
    if (n.size() > 1 && n[0] == '.' && pos != std::string::npos && pos > 1) return n.substr(1, pos - 1);
    return n;
}

} // namespace sgf
