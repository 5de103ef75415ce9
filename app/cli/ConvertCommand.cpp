#include "Arguments.hpp"
#include "Commands.hpp"
#include "OutputFiles.hpp"
#include "io/PackingFile.hpp"
#include <iostream>

namespace jamscope::cli {

int convertCommand(const std::vector<std::string>& args) {
    Arguments a("convert", args, {"help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << "Usage: jamscope-cli convert IN OUT [--precision double|long]\n\n"
                     "Converts a packing between H5MD (.h5, .h5md) and extended XYZ (.xyz), by "
                     "extension.\nEvery value is kept bit for bit in the file's precision unless "
                     "--precision is given. OUT may not be IN.\n";
        return Ok;
    }
    const auto precisionName = a.text("precision");
    a.finish();
    if (a.positional().size() != 2)
        throw UsageError("convert: give IN and OUT (see --help)");
    const std::string in = a.positional()[0], out = a.positional()[1];
    OutputFiles outputs("convert");
    outputs.input("the input IN", in);
    outputs.add("OUT", out, OutputFiles::Kind::Packing);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(in);
    withPrecision(precision, [&](auto zero) {
        const auto p = readPacking<decltype(zero)>(in);
        outputs.write(out, [&](const std::string& file) { writePacking(file, p); });
        return 0;
    });
    outputs.commit();
    return Ok;
}

} // namespace jamscope::cli
