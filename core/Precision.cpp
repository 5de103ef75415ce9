#include "Error.hpp"
#include "Real.hpp"

namespace jamscope {

Precision parsePrecision(const std::string& name) {
    if (name == "double")
        return Precision::Double;
    if (name == "long" || name == "long-double" || name == "longdouble")
        return Precision::LongDouble;
    throw BadInput("precision must be 'double' or 'long', got '" + name + "'");
}

} // namespace jamscope
