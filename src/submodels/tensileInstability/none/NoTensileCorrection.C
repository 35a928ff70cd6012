// No tensile-instability remedy: nothing is added to the pair loop or the step.
#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

class NoTensileCorrection : public TensileInstability {
public:
    explicit NoTensileCorrection(const Dictionary& d) { d.checkKeywords({"type"}); }
    Kind kind() const override { return Kind::none; }
    std::string describe() const override { return "none"; }
};

SGF_REGISTER(TensileInstability, NoTensileCorrection, "none")

} // namespace sgf
