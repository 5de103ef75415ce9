#include "InputOptions.hpp"
#include "Error.hpp"

namespace jamscope::cli {

const char* const inputOptionsHelp =
    R"(--frame K         the state to read from a file of several (an H5MD trajectory, multi-frame
                  XYZ, a LAMMPS dump): 0 is the first, -1 the last (the default)
--type-diameter T:D,...
                  diameters by atom type for a LAMMPS file without per-atom sizes, e.g.
                  1:1.0,2:1.4
--atom-style S    the atom style of a LAMMPS data file whose Atoms line does not name it in
                  full, e.g. "hybrid sphere bond" (LAMMPS's write_data writes "Atoms # hybrid")
)";

PackingReadOptions inputOptions(Arguments& a, const std::string& input) {
    PackingReadOptions o;
    o.frame = a.integer("frame", -1000000000L, 1000000000L).value_or(-1);
    const FileFormat f = packingFormatOf(input);
    if (const auto style = a.text("atom-style")) {
        if (f != FileFormat::LammpsData)
            throw UsageError(a.command() + ": --atom-style is for LAMMPS data files (.data, " +
                             ".lmp); '" + input + "' is " + formatName(f));
        o.lammps.atomStyle = *style;
    }
    if (const auto spec = a.text("type-diameter")) {
        if (f != FileFormat::LammpsData && f != FileFormat::LammpsDump)
            throw UsageError(a.command() +
                             ": --type-diameter is for LAMMPS files (.data, .lmp, .dump, "
                             ".lammpstrj); '" +
                             input + "' is " + formatName(f));
        try {
            o.lammps.typeDiameters = parseTypeDiameters(*spec);
        } catch (const BadInput& e) {
            throw UsageError(a.command() + ": --type-diameter " + e.what());
        }
    }
    return o;
}

} // namespace jamscope::cli
