#include "parallel/decomposition/DecompositionMethod.H"

#include <sstream>

namespace sgf {

SGF_REGISTER_FAMILY(DecompositionMethod, "decomposition", "system/decomposeParDict method ...;", 90);

int numberOfSubdomains(const Dictionary& d) {
    for (const std::string& k : d.keys()) {
        const bool coeffs = k.size() > 6 && k.compare(k.size() - 6, 6, "Coeffs") == 0;
        if (!coeffs && k != "FoamFile" && k != "numberOfSubdomains" && k != "method" && k != "coeffs" &&
            k != "maxImbalance")
            d.error(k,
                    "unknown keyword '" + k +
                        "' in decomposeParDict. Valid: numberOfSubdomains, method, coeffs, <method>Coeffs, "
                        "maxImbalance");
    }
    if (d.found("maxImbalance") && !(d.get<double>("maxImbalance") > 0))
        d.error("maxImbalance", "maxImbalance must be positive (the largest share's excess over the mean, e.g. 0.1)");
    const int n = d.get<int>("numberOfSubdomains");
    if (n < 1) d.error("numberOfSubdomains", "numberOfSubdomains must be at least 1, not " + std::to_string(n));
    return n;
}

std::unique_ptr<DecompositionMethod> DecompositionMethod::New(const Dictionary& d) {
    const int n = numberOfSubdomains(d);
    const auto& make = Registry::lookup(d, "decomposition method", "method");
    const std::string method = d.get<std::string>("method");
    const Dictionary* c = d.findDict(method + "Coeffs");
    if (!c) c = d.findDict("coeffs");
    return make(c ? *c : Dictionary(), n);
}

std::vector<int> subdivisions(const Dictionary& c, int nDomains) {
    const std::vector<int> n = c.get<std::vector<int>>("n");
    if (n.size() != 3) c.error("n", "expected three subdivisions (nx ny nz), found " + std::to_string(n.size()));
    long p = 1;
    for (int v : n) {
        if (v < 1) c.error("n", "subdivisions must be at least 1");
        p *= v;
    }
    if (p != nDomains)
        c.error("n",
                "n (" + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]) + ") makes " +
                    std::to_string(p) + " subdomains, numberOfSubdomains is " + std::to_string(nDomains));
    return n;
}

Decomposition decompose(const Dictionary& d, const std::vector<Vec3>& points) {
    auto method = DecompositionMethod::New(d);
    Decomposition r;
    r.partition = method->fit(points);
    r.owner = r.partition.owners(points);
    r.counts.assign(method->nDomains(), 0);
    for (int o : r.owner) ++r.counts[o];
    for (std::size_t k = 0; k < r.counts.size(); ++k)
        if (r.counts[k] == 0) {
            std::ostringstream m;
            m << "the decomposition leaves processor " << k << " without particles (" << points.size()
              << " particles, method " << d.get<std::string>("method") << "; particles per processor:";
            for (std::size_t c : r.counts) m << ' ' << c;
            m << "). Use fewer subdomains, other subdivisions n, or method recursiveBisection";
            d.error("numberOfSubdomains", m.str());
        }
    return r;
}

} // namespace sgf
