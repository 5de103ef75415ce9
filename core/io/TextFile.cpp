#include "io/TextFile.hpp"
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace jamscope::text {

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string excerpt(std::string_view text) {
    std::string out;
    for (char c : text.substr(0, 40))
        out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return text.size() > 40 ? out + "..." : out;
}

std::vector<std::string_view> splitWhitespace(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
            ++i;
        const std::size_t start = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])))
            ++i;
        if (i > start)
            out.push_back(s.substr(start, i - start));
    }
    return out;
}

Lines::Lines(std::string name, std::string bytes)
    : name_(std::move(name)), text_(std::move(bytes)) {
    const std::string_view all(text_);
    std::size_t start = 0;
    while (start < all.size()) {
        std::size_t end = all.find('\n', start);
        if (end == std::string_view::npos)
            end = all.size();
        if (end - start > kMaxLine)
            fail(lines_.size() + 1, "line longer than " + std::to_string(kMaxLine) +
                                        " characters; this is not a text file of this format");
        std::string_view line = all.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') // files written on Windows
            line.remove_suffix(1);
        lines_.push_back(line);
        start = end + 1;
    }
}

std::string readFile(const std::string& path, std::size_t maxLine) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw BadInput("'" + path + "': is a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw BadInput("'" + path + "': cannot open (" + std::strerror(errno) + ")");
    std::string out;
    std::size_t line = 0; // length of the line being read
    char block[1 << 16];
    while (in) {
        in.read(block, sizeof block);
        const std::size_t got = static_cast<std::size_t>(in.gcount());
        for (std::size_t k = 0; k < got; ++k)
            line = block[k] == '\n' ? 0 : line + 1;
        if (line > maxLine)
            throw BadInput("'" + path + "': a line longer than " + std::to_string(maxLine) +
                           " characters; this is not a text file of this format");
        if (out.size() + got > kMaxFile)
            throw BadInput("'" + path + "': larger than " + std::to_string(kMaxFile >> 20) +
                           " MiB; this is not a packing file");
        out.append(block, got);
    }
    if (in.bad())
        throw BadInput("'" + path + "': cannot read (" + std::strerror(errno) + ")");
    return out;
}

Lines Lines::read(const std::string& path) {
    return Lines(path, readFile(path, kMaxLine));
}

void Lines::fail(std::size_t lineNo, const std::string& why) const {
    throw BadInput("'" + name_ + "' line " + std::to_string(lineNo) + ": " + why);
}

void Lines::fail(const std::string& why) const {
    throw BadInput("'" + name_ + "': " + why);
}

} // namespace jamscope::text
