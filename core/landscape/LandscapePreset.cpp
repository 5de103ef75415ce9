#include "landscape/LandscapePreset.hpp"
#include "Error.hpp"
#include "protocols/Preset.hpp"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace jamscope {

namespace fs = std::filesystem;

std::string landscapePresetFolder() {
    return (fs::path(presetFolder()).parent_path() / "landscapes").string();
}

std::vector<std::string> landscapePresetNames(const std::string& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.path().extension() == ".landscape")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

namespace {

/// One "key = value" line of a preset file, with where it came from for the messages.
struct Line {
    std::string where, key, value;
    [[noreturn]] void fail(const std::string& why) const { throw BadInput(where + ": " + why); }
};

std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    const auto b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

double number(const Line& l) {
    std::istringstream in(l.value);
    in.imbue(std::locale::classic());
    double v = 0;
    if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v))
        l.fail("not a number: '" + l.value + "'");
    return v;
}

void apply(const Line& l, const std::string& folder, LandscapePreset& p, bool& hasBelow) {
    try {
        if (l.key == "title")
            p.title = l.value;
        else if (l.key == "figure")
            p.figure = l.value;
        else if (l.key == "description")
            p.description += (p.description.empty() ? "" : " ") + l.value;
        else if (l.key == "packing")
            p.packingPath = (fs::path(folder) / l.value).string();
        else if (l.key == "kind")
            p.spec.strain = parseLandscapeKind(l.value);
        else if (l.key == "strain")
            p.spec.strainAxis = parseAxis(l.value, "strain");
        else if (l.key == "phi")
            p.spec.phiAxis = parseAxis(l.value, "phi");
        else if (l.key == "below") {
            p.spec.below = number(l);
            hasBelow = true;
        } else
            l.fail("unknown key '" + l.key + "'");
    } catch (const BadInput& e) {
        if (std::string(e.what()).rfind(l.where, 0) == 0)
            throw;
        l.fail(e.what());
    }
}

} // namespace

LandscapePreset loadLandscapePreset(const std::string& name, const std::string& folder) {
    const fs::path path = fs::path(folder) / (name + ".landscape");
    std::ifstream in(path);
    if (!in) {
        std::string known;
        for (const auto& n : landscapePresetNames(folder))
            known += (known.empty() ? "" : ", ") + n;
        throw BadInput("unknown landscape preset '" + name + "' (available: " +
                       (known.empty() ? "none found in " + folder : known) + ")");
    }
    LandscapePreset p;
    p.name = name;
    bool hasBelow = false;
    std::set<std::string> seen;
    std::string text;
    for (int lineNo = 1; std::getline(in, text); ++lineNo) {
        text = trimmed(text);
        if (text.empty() || text[0] == '#')
            continue;
        const auto eq = text.find('=');
        const std::string where = path.string() + ":" + std::to_string(lineNo);
        if (eq == std::string::npos)
            throw BadInput(where + ": expected key = value");
        const Line line{where, trimmed(text.substr(0, eq)), trimmed(text.substr(eq + 1))};
        if (line.key != "description" && !seen.insert(line.key).second)
            line.fail("'" + line.key + "' given twice");
        apply(line, path.parent_path().string(), p, hasBelow);
    }
    for (const char* key : {"packing", "kind", "strain", "phi"})
        if (!seen.count(key))
            throw BadInput(path.string() + ": a landscape preset needs '" + key + "'");
    if (!hasBelow)
        p.spec.below = p.spec.phiAxis.start;
    try {
        p.spec.validate();
    } catch (const BadInput& e) {
        throw BadInput(path.string() + ": " + e.what());
    }
    return p;
}

} // namespace jamscope
