#pragma once
// The extension of a file name, lower case and without the dot ("" if it has none), which chooses
// the format of a picture or a movie.
#include <algorithm>
#include <cctype>
#include <string>

namespace jamscope {

inline std::string extensionOf(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace jamscope
