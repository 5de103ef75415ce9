#pragma once
// Minimal JSON output with full-precision numbers: 17 significant digits for double and 21 for
// long double round-trip exactly. Non-finite values are written as null (JSON has no NaN).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace jamscope {

inline std::string jsonNumber(double v) {
    if (!std::isfinite(v))
        return "null";
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

inline std::string jsonNumber(long double v) {
    if (!std::isfinite(v))
        return "null";
    char b[48];
    std::snprintf(b, sizeof b, "%.21Lg", v);
    return b;
}

inline std::string jsonNumber(int v) {
    return std::to_string(v);
}
inline std::string jsonNumber(long v) {
    return std::to_string(v);
}

inline std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

/// Keeps insertion order, so the output reads in the order the fields were added.
class JsonObject {
public:
    template <class T>
    JsonObject& number(const std::string& key, T v) {
        fields_.emplace_back(key, jsonNumber(v));
        return *this;
    }
    JsonObject& text(const std::string& key, const std::string& v) {
        fields_.emplace_back(key, jsonString(v));
        return *this;
    }
    JsonObject& boolean(const std::string& key, bool v) {
        fields_.emplace_back(key, v ? "true" : "false");
        return *this;
    }
    JsonObject& raw(const std::string& key, const std::string& json) {
        fields_.emplace_back(key, json);
        return *this;
    }
    std::string str(bool pretty = true) const {
        std::string out = "{";
        for (std::size_t k = 0; k < fields_.size(); ++k) {
            out += (pretty ? "\n  " : "") + jsonString(fields_[k].first) + ": " + fields_[k].second;
            if (k + 1 < fields_.size())
                out += ",";
        }
        return out + (pretty ? "\n}" : "}");
    }
    const std::vector<std::pair<std::string, std::string>>& fields() const { return fields_; }

private:
    std::vector<std::pair<std::string, std::string>> fields_;
};

} // namespace jamscope
