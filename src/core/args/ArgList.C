#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "core/Pstream/Pstream.H"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <omp.h>
#include <sstream>
#include <unistd.h>

namespace sgf {

ArgList::ArgList(std::string application, std::string description, std::vector<Option> extra)
    : app_(std::move(application)), description_(std::move(description)) {
    options_ = {{"case", "dir", "specify alternate case directory, default is the cwd"},
                {"help", "", "print the usage"}};
    for (auto& o : extra) options_.push_back(std::move(o));
}

std::string ArgList::usage() const {
    std::ostringstream s;
    s << "\nUsage: " << app_ << " [OPTIONS]\n" << description_ << "\n\noptions:\n";
    for (const auto& o : options_) {
        std::string left = "  -" + o.name + (o.arg.empty() ? "" : " <" + o.arg + ">");
        s << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << '\n';
    }
    return s.str();
}

bool ArgList::parse(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() < 2 || a[0] != '-') throw InputError(app_ + ": unexpected argument '" + a + "'" + usage());
        while (!a.empty() && a[0] == '-') a.erase(0, 1);
        const Option* opt = nullptr;
        for (const auto& o : options_)
            if (o.name == a) opt = &o;
        if (!opt) throw InputError(app_ + ": unknown option '-" + a + "'" + usage());
        if (opt->arg.empty())
            values_[a] = "";
        else {
            if (i + 1 >= argc) throw InputError(app_ + ": option -" + a + " needs <" + opt->arg + ">");
            values_[a] = argv[++i];
        }
    }
    if (found("help")) {
        std::cout << usage();
        return false;
    }
    if (found("case")) case_ = values_["case"];
    if (!std::filesystem::is_directory(case_))
        throw InputError(app_ + ": case directory '" + case_.string() + "' does not exist");
    return true;
}

std::string ArgList::get(const std::string& opt, const std::string& deflt) const {
    auto it = values_.find(opt);
    return it == values_.end() ? deflt : it->second;
}

std::filesystem::path ArgList::dictFile(const std::string& name, const std::string& example) const {
    std::filesystem::path f = found("dict") ? std::filesystem::path(get("dict")) : case_ / "system" / name;
    if (found("dict") && f.is_relative() && !std::filesystem::exists(f)) f = case_ / f;
    if (!std::filesystem::exists(f)) throw InputError(app_ + ": cannot find " + f.string() + "\n  e.g. " + example);
    return f;
}

double ArgList::getNumber(const std::string& opt) const {
    const std::string s = get(opt);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(app_ + ": -" + opt + " '" + s + "': expected a number" + usage());
    return v;
}

void ArgList::printBanner() const {
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    std::time_t t = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%b %d %Y %H:%M:%S", std::localtime(&t));
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
                 "  sphGeoFoam: SPH for soils that flow, fail and shake         version 0.1\n"
                 "\\*---------------------------------------------------------------------------*/\n"
              << "Application : " << app_ << "\nDate        : " << date << "\nHost        : " << host
              << "\nCase        : " << std::filesystem::absolute(case_).lexically_normal().string()
              << "\nThreads     : " << omp_get_max_threads() << " (OMP_NUM_THREADS)\n\n";
}

int guardedMain(int (*body)(int, char**), int argc, char** argv, const std::string& inputErrorNote) {
    // a parallel run's error stops every process (what the others had written stays)
    const auto who = [] { return Pstream::parallel() ? "[" + std::to_string(Pstream::rank()) + "] " : std::string(); };
    try {
        const int rc = body(argc, argv);
        Pstream::finalize();
        return rc;
    } catch (const InputError& e) {
        std::cerr << "\n"
                  << who() << "--> FOAM FATAL IO ERROR:\n"
                  << who() << e.what() << "\n"
                  << (inputErrorNote.empty() ? "" : "\n" + inputErrorNote + "\n") << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "\n" << who() << "--> FOAM FATAL ERROR:\n" << who() << e.what() << "\n" << std::endl;
    }
    if (Pstream::parallel()) Pstream::abort(1);
    return 1;
}

bool timeSelected(const std::string& range, double t) {
    std::stringstream ss(range);
    std::string item;
    auto eq = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
    while (std::getline(ss, item, ',')) {
        const auto c = item.find(':');
        try {
            if (c == std::string::npos) {
                if (eq(t, std::stod(item))) return true;
                continue;
            }
            const std::string a = item.substr(0, c), b = item.substr(c + 1);
            const double lo = a.empty() ? -1e300 : std::stod(a), hi = b.empty() ? 1e300 : std::stod(b);
            if ((t >= lo || eq(t, lo)) && (t <= hi || eq(t, hi))) return true;
        } catch (const std::exception&) {
            throw InputError("-time: cannot read the range '" + range + "' (e.g. 0.1 or 0:0.5 or 0.2:)");
        }
    }
    return false;
}

} // namespace sgf
