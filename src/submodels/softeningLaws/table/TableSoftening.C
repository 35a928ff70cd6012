// Registration of table (the model and its Usage: TableSoftening.H).
#include "submodels/softeningLaws/table/TableSoftening.H"

namespace sgf {

SGF_REGISTER(SofteningLaw, TableSoftening, "table", "cohesion interpolated in a table of plastic strain")

} // namespace sgf
