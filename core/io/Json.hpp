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

/// The length of the well-formed UTF-8 sequence at s[k] (RFC 3629: no overlong forms, no
/// surrogates, at most U+10FFFF), or 0 if there is none.
inline std::size_t utf8Length(const std::string& s, std::size_t k) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = byte(k);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF; // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80;
        hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        lo = c == 0xF0 ? 0x90 : 0x80;
        hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (k + n > s.size() || byte(k + 1) < lo || byte(k + 1) > hi)
        return 0;
    for (std::size_t i = 2; i < n; ++i)
        if (byte(k + i) < 0x80 || byte(k + i) > 0xBF)
            return 0;
    return n;
}

/// A JSON string (RFC 8259 section 7): quote, backslash and the control characters below U+0020
/// escaped, well-formed UTF-8 kept as it is. A byte that is not part of well-formed UTF-8 (a file
/// name on Linux may hold any byte) becomes U+FFFD, so the output is always valid JSON.
inline std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (std::size_t k = 0; k < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[k]);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
            ++k;
        } else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            out += b;
            ++k;
        } else if (c < 0x80) {
            out += static_cast<char>(c);
            ++k;
        } else if (const std::size_t n = utf8Length(s, k)) {
            out.append(s, k, n);
            k += n;
        } else {
            out += "\\ufffd";
            ++k;
        }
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
