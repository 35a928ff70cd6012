#pragma once
/*---------------------------------------------------------------------------*\
Description
    A lagrangian field file as bytes: the part before the count, the count,
    the part between the count and the first element, one byte range per
    element, and the rest. Decomposing a cloud takes some elements of every
    file and reconstructing puts them back together, so neither reformats a
    number: a decompose-reconstruct round trip is byte for byte, whatever the
    file's format or precision, and any field class goes through.

    Elements, as the suite's writer (io/FoamCloudIO.H) and OpenFOAM write
    lagrangian fields:
        ascii     one element per line after `N\n(\n`;
        binary    `N\n(` then N raw elements of the class's size (labelField:
                  the header's label size; scalarField, vectorField,
                  sphericalTensorField, symmTensorField, tensorField: 1, 3,
                  1, 6, 9 scalars) then `)`;
        positions (class Cloud<...>) binary: `N\n(\n` then per particle `(`
                  3 scalars + a label `)` `\n`.
    A uniform list `N{v}`, or ascii with other than one element per line, is
    an InputError naming the file.

Usage
    sgf::ListRecords r = sgf::ListRecords::read("0/lagrangian/soil/U");
    std::string part = r.assemble({0, 5, 7});          // elements 0, 5 and 7
\*---------------------------------------------------------------------------*/
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sgf {

class ListRecords {
public:
    /// Read and split `file`; InputError (naming the file) where it is not a list as above.
    static ListRecords read(const std::filesystem::path& file);
    /// Split the contents of a file (`name` in messages).
    static ListRecords parse(std::string contents, const std::string& name);

    std::size_t size() const { return elements_.size(); }
    const std::string& className() const { return className_; }

    /// A file with the elements `pick` of this one, in that order: the same header, the new count.
    std::string assemble(const std::vector<std::size_t>& pick) const;
    /// A file with the elements of several files (same layout: this one's header and framing),
    /// each pair (file, element) in `order`.
    static std::string assemble(const std::vector<const ListRecords*>& parts,
                                const std::vector<std::pair<std::size_t, std::size_t>>& order);

private:
    std::string buf_, name_, className_;
    std::size_t countBegin_ = 0, countEnd_ = 0, elementsBegin_ = 0, elementsEnd_ = 0;
    std::vector<std::pair<std::size_t, std::size_t>> elements_; ///< [begin, end) of each
    std::string head(std::size_t n) const;
    std::string tail() const;
};

} // namespace sgf
