#pragma once
/*---------------------------------------------------------------------------*\
Description
    Crash-safe output: a reader (ParaView, a restart, foamListTimes) never
    sees a half-written file or time folder.

    writeFileAtomic      write <file>.tmp-<pid>, fsync, rename over <file>,
                         fsync the folder.
    TimeFolderTransaction
                         everything for one time goes into the hidden temp
                         folder <case>/.<time>.tmp-<pid>; commit() fsyncs the
                         tree and moves it to <case>/<time>. An existing
                         <case>/<time> is swapped out atomically
                         (renameat2 RENAME_EXCHANGE, or rename aside where the
                         file system lacks it) and deleted only once the new
                         folder is in place. Not committed -> the destructor
                         removes the temp folder, nothing else changes.
    replaceDirectoryAtomic
                         the same move for any folder (used for polyMesh).
    removeStaleTemporaries
                         what a killed writer left (its pid is gone), removed
                         when the next run starts (sphGeoFoam, setParticles).

Usage
    sgf::TimeFolderTransaction tx(caseDir, "0.5");
    sgf::writeFoamCloud(tx.dir(), cloud, fmt, "0.5");
    tx.commit();
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <string>
#include <vector>

namespace sgf {

/// Write `contents` (text or binary bytes) to `file` atomically and durably.
/// Creates missing parent folders. Throws sgf::RunError on failure.
void writeFileAtomic(const std::filesystem::path& file, const std::string& contents);

/// Plain (non-atomic, not synced) write of `contents` to `file`; for files inside
/// a TimeFolderTransaction, which makes the whole folder atomic. Throws RunError.
void writeFile(const std::filesystem::path& file, const std::string& contents);

/// fsync every file and folder below (and including) `dir`. Throws RunError.
void syncTree(const std::filesystem::path& dir);

/// Move folder `from` to `to`. If `to` exists it is replaced; at no moment is
/// `to` missing where the file system supports RENAME_EXCHANGE, otherwise the
/// old folder is renamed aside first and restored if the move fails. The old
/// contents are deleted only after the new folder is in place.
void replaceDirectoryAtomic(const std::filesystem::path& from, const std::filesystem::path& to);

/// One time folder written as a unit (see the file comment).
class TimeFolderTransaction {
public:
    TimeFolderTransaction(const std::filesystem::path& caseDir, const std::string& timeName);
    TimeFolderTransaction(const TimeFolderTransaction&) = delete;
    TimeFolderTransaction& operator=(const TimeFolderTransaction&) = delete;
    ~TimeFolderTransaction();

    /// The folder to write into: the temp folder, or the final one after commit().
    const std::filesystem::path& dir() const { return current_; }
    /// The final folder <case>/<timeName>.
    const std::filesystem::path& target() const { return target_; }
    bool committed() const { return committed_; }

    /// fsync, then move into place. Throws RunError; a second call does nothing.
    void commit();

private:
    std::filesystem::path temp_, target_, current_;
    bool committed_ = false;
};

/// Remove the temporaries that a killed process left in `dir` (not below it): the hidden
/// ".<name>.tmp-<pid>", ".<name>.tmp-<pid>-<n>" and ".<name>.old-<pid>" of this file's
/// writers whose process <pid> is gone. Returns the names removed.
std::vector<std::string> removeStaleTemporaries(const std::filesystem::path& dir);

/// The time name hidden in a TimeFolderTransaction temp folder name
/// (".0.5.tmp-1234" -> "0.5"); any other name is returned unchanged.
std::string timeNameOfFolder(const std::filesystem::path& dir);

} // namespace sgf
