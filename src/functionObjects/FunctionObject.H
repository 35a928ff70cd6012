#pragma once
/*---------------------------------------------------------------------------*\
Description
    Function objects of system/controlDict `functions { }`, run after every
    step (or every executeInterval steps). Each writes
    postProcessing/<name>/<startTime>/<file>.dat: `#`-commented header, then
    columns of time and values, as OpenFOAM's function objects do.

Usage
    functions
    {
        info   { type cloudInfo; executeInterval 10; }
        front  { type runout; axis (1 0 0); origin (0 0 0); }
    }

    | keyword         | meaning                          | default |
    | type            | cloudInfo, runout, particleProbes, wallLoads | - |
    | executeInterval | run every N steps                | 1       |
    | enabled         | switch off without deleting      | yes     |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace sgf {

class SphCloud;

struct FunctionObjectContext {
    std::filesystem::path caseDir;
    std::string startTimeName;
    const SphCloud* cloud = nullptr;
};

class FunctionObject {
public:
    using Registry = sgf::Registry<FunctionObject, const std::string&, const Dictionary&, const FunctionObjectContext&>;
    FunctionObject(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx);
    virtual ~FunctionObject() = default;
    const std::string& name() const { return name_; }
    /// Called after every step; runs execute() every executeInterval steps, then checkOutput().
    void operator()(double time, long index);
    virtual void execute(double time) = 0;
    /// Keywords every function object accepts.
    static std::vector<std::string> commonKeywords();

protected:
    /// Open postProcessing/<name>/<startTime>/<file>.dat and write the header lines (in a parallel
    /// run on process 0 only: execute() reduces over the processes, every process calls it).
    std::ofstream& open(const std::string& file, const std::vector<std::string>& header);
    /// Throw a RunError naming `file` when a write to `o` has failed.
    static void checkStream(const std::ostream& o, const std::filesystem::path& file);
    /// Check every file this function object writes (the default: the one of open()).
    virtual void checkOutput() const;
    std::filesystem::path outPath_;
    std::string name_;
    FunctionObjectContext ctx_;
    long interval_;
    std::ofstream out_;
};

class FunctionObjectList {
public:
    /// Build from the `functions` dictionary (absent or disabled: empty).
    FunctionObjectList(const Dictionary* functions, const FunctionObjectContext& ctx);
    void execute(double time, long index);
    std::size_t size() const { return list_.size(); }
    std::vector<std::string> names() const;

private:
    std::vector<std::unique_ptr<FunctionObject>> list_;
};

} // namespace sgf
