#include "functionObjects/FunctionObject.H"
#include "core/Pstream/Pstream.H"

#include <cerrno>
#include <cstring>

namespace sgf {

SGF_REGISTER_FAMILY(FunctionObject, "functions", "controlDict functions { <name> { type ...; } }", 80);

FunctionObject::FunctionObject(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
    : name_(name), ctx_(ctx), interval_(d.getOrDefault<long>("executeInterval", 1)) {
    if (interval_ < 1) d.error("executeInterval", "executeInterval must be >= 1");
}

std::vector<std::string> FunctionObject::commonKeywords() {
    return {"type", "executeInterval", "enabled", "executeControl", "writeControl", "writeInterval", "libs"};
}

void FunctionObject::operator()(double time, long index) {
    if (index % interval_ != 0) return;
    execute(time);
    checkOutput();
}

void FunctionObject::checkStream(const std::ostream& o, const std::filesystem::path& file) {
    if (o.good()) return;
    const int e = errno;
    throw RunError("function object output: cannot write " + file.string() +
                   (e ? std::string(" (") + std::strerror(e) + ")" : std::string()) +
                   "; stopping (the time folders written so far are complete)");
}

void FunctionObject::checkOutput() const {
    if (out_.is_open()) checkStream(out_, outPath_);
}

std::ofstream& FunctionObject::open(const std::string& file, const std::vector<std::string>& header) {
    if (!Pstream::master()) return out_; // a parallel run's values are reduced; process 0 writes them
    const auto dir = ctx_.caseDir / "postProcessing" / name_ / ctx_.startTimeName;
    std::filesystem::create_directories(dir);
    outPath_ = dir / (file + ".dat");
    out_.open(outPath_);
    if (!out_) throw RunError("cannot write " + outPath_.string());
    for (const auto& h : header) out_ << "# " << h << '\n';
    out_.precision(8);
    out_.flush();
    checkStream(out_, outPath_);
    return out_;
}

FunctionObjectList::FunctionObjectList(const Dictionary* functions, const FunctionObjectContext& ctx) {
    if (!functions) return;
    for (const auto& key : functions->keys()) {
        if (!functions->isDict(key)) continue; // e.g. #includeFunc results or plain settings
        const Dictionary& d = functions->subDict(key);
        if (!d.getOrDefault<bool>("enabled", true)) continue;
        list_.push_back(FunctionObject::Registry::lookup(d, "function object")(key, d, ctx));
    }
}

void FunctionObjectList::execute(double time, long index) {
    for (auto& f : list_) (*f)(time, index);
}

std::vector<std::string> FunctionObjectList::names() const {
    std::vector<std::string> n;
    for (const auto& f : list_) n.push_back(f->name());
    return n;
}

} // namespace sgf
