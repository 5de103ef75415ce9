#include "protocols/Preset.hpp"
#include "Error.hpp"
#include "io/TextFile.hpp"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace jamscope {

namespace fs = std::filesystem;

std::string presetFolder() {
    if (const char* root = std::getenv("JAMSCOPE_RESOURCES"))
        return (fs::path(root) / "presets").string();
    return JAMSCOPE_RESOURCE_DIR "/presets";
}

std::vector<std::string> presetNames(const std::string& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.path().extension() == ".preset")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    const auto b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

double number(const std::string& file, int line, const std::string& value) {
    std::istringstream in(value);
    in.imbue(std::locale::classic());
    double v = 0;
    if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v))
        throw BadInput(file + ":" + std::to_string(line) + ": not a number: '" + value + "'");
    return v;
}

} // namespace

Preset loadPreset(const std::string& name, const std::string& folder) {
    const fs::path path = fs::path(folder) / (name + ".preset");
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        std::string known;
        for (const auto& n : presetNames(folder))
            known += (known.empty() ? "" : ", ") + n;
        throw BadInput("unknown preset '" + name + "' (available: " +
                       (known.empty() ? "none found in " + folder : known) + ")");
    }
    Preset p;
    p.name = name;
    bool hasPacking = false, hasTo = false;
    // Read with the text formats' bounds: a device or a binary file named .preset is refused
    // after one long line instead of being read to the end.
    const text::Lines lines = text::Lines::read(path.string());
    std::set<std::string> seen;
    for (int lineNo = 1; lineNo <= static_cast<int>(lines.count()); ++lineNo) {
        const std::string text = trim(std::string(lines.line(static_cast<std::size_t>(lineNo))));
        if (text.empty() || text[0] == '#')
            continue;
        const auto eq = text.find('=');
        const std::string file = path.string();
        if (eq == std::string::npos)
            throw BadInput(file + ":" + std::to_string(lineNo) + ": expected key = value");
        const std::string key = trim(text.substr(0, eq)), value = trim(text.substr(eq + 1));
        if (key != "description" && !seen.insert(key).second)
            throw BadInput(file + ":" + std::to_string(lineNo) + ": '" + text::excerpt(key) +
                           "' is given twice");
        if (key == "title")
            p.title = value;
        else if (key == "figure")
            p.figure = value;
        else if (key == "description")
            p.description += (p.description.empty() ? "" : " ") + value;
        else if (key == "packing") {
            p.packingPath = (fs::path(folder) / value).string();
            hasPacking = true;
        } else if (key == "protocol")
            p.protocol = parseProtocol(value);
        else if (key == "ensemble")
            p.ensemble = parseEnsemble(value);
        else if (key == "pressure")
            p.pressure = number(file, lineNo, value);
        else if (key == "to") {
            p.to = number(file, lineNo, value);
            hasTo = true;
        } else if (key == "step")
            p.step = number(file, lineNo, value);
        else
            throw BadInput(file + ":" + std::to_string(lineNo) + ": unknown key '" +
                           text::excerpt(key) + "'");
    }
    if (!hasPacking || !hasTo)
        throw BadInput(path.string() + ": a preset needs 'packing' and 'to'");
    return p;
}

} // namespace jamscope
