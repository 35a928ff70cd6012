/*---------------------------------------------------------------------------*\
Application
    sgfDictionary

Description
    Read or set one entry of a dictionary file through the suite's own
    dictionary reader, like OpenFOAM's foamDictionary, keeping the file's
    comments and layout (io/DictionaryEdit.H). The tutorials'
    Allruns set their run copies' entries with it (etc/RunFunctions setEntry).

Usage
    sgfDictionary -dict FILE -entry KEY               print the value
    sgfDictionary -dict FILE -entry KEY -set VALUE    set it (KEY: a, or a/b in sub-dictionary a)
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "core/dictionary/Dictionary.H"
#include "core/error/Error.H"
#include "io/DictionaryEdit.H"

#include <iostream>

using namespace sgf;

namespace {

int run(int argc, char** argv) {
    ArgList args("sgfDictionary", "Read or set one entry of a dictionary file, keeping its comments and layout.",
                 {{"dict", "file", "the dictionary file"},
                  {"entry", "key", "the entry: a, or a/b inside sub-dictionary a"},
                  {"set", "value", "the new value (as written in a dictionary, e.g. 0.5 or (0 -9.81 0))"}});
    if (!args.parse(argc, argv)) return 0;
    if (!args.found("dict") || !args.found("entry"))
        throw InputError("sgfDictionary: give -dict FILE and -entry KEY" + args.usage());
    const std::string file = args.get("dict"), key = args.get("entry");
    if (args.found("set")) {
        setEntryInFile(file, key, args.get("set"));
        return 0;
    }
    const Dictionary d = Dictionary::fromFile(file);
    if (!d.found(key)) d.error(key, "no such entry");
    if (d.isDict(key))
        std::cout << d.subDict(key).toString();
    else {
        std::string v;
        for (const auto& t : d.stream(key)) v += (v.empty() ? "" : " ") + t.text;
        std::cout << v << '\n';
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
