// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/Json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <system_error>

namespace pibm {

namespace {

const char* typeName(Json::Type type) {
    switch (type) {
        case Json::Type::Null:
            return "null";
        case Json::Type::Bool:
            return "bool";
        case Json::Type::Number:
            return "number";
        case Json::Type::String:
            return "string";
        case Json::Type::Array:
            return "array";
        case Json::Type::Object:
            return "object";
    }
    return "unknown";
}

[[noreturn]] void throwWrongType(Json::Type actual, const char* wanted) {
    throw std::runtime_error(std::string("Json: value is a ") + typeName(actual) + ", not a " + wanted);
}

void checkIndex(std::size_t index, std::size_t size) {
    if (index >= size) {
        throw std::out_of_range("Json: index " + std::to_string(index) + " out of range (size " +
                                std::to_string(size) + ")");
    }
}

void appendEscaped(std::string& out, const std::string& text) {
    static const char hexDigits[] = "0123456789abcdef";
    out += '"';
    for (const char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default: {
                const auto byte = static_cast<unsigned char>(c);
                if (byte < 0x20) {
                    out += "\\u00";
                    out += hexDigits[byte >> 4];
                    out += hexDigits[byte & 0xF];
                } else {
                    out += c;  // UTF-8 passes through unchanged
                }
            }
        }
    }
    out += '"';
}

void appendNumber(std::string& out, double value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    char buffer[32];
    // Shortest representation that reads back to the same double.
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
}

void appendNewline(std::string& out, int indent, int depth) {
    if (indent > 0) {
        out += '\n';
        out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
    }
}

// Recursive-descent parser over the whole text; positions are byte offsets.
class Parser {
public:
    explicit Parser(const std::string& text) : text_(text) {}

    Json parseDocument() {
        skipWhitespace();
        Json value = parseValue(0);
        skipWhitespace();
        if (pos_ != text_.size()) fail("unexpected characters after the JSON value");
        return value;
    }

private:
    static constexpr int maxDepth = 512;

    [[noreturn]] void fail(const std::string& what) const {
        std::size_t line = 1;
        std::size_t column = 1;
        for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
            if (text_[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        throw std::runtime_error("Json::parse: " + what + " at line " + std::to_string(line) + ", column " +
                                 std::to_string(column));
    }

    bool atEnd() const { return pos_ >= text_.size(); }
    char peek() const { return atEnd() ? '\0' : text_[pos_]; }

    void skipWhitespace() {
        while (!atEnd()) {
            const char c = text_[pos_];
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
            ++pos_;
        }
    }

    void expect(char c) {
        if (peek() != c || atEnd()) fail(std::string("expected '") + c + "'");
        ++pos_;
    }

    void expectLiteral(const char* literal) {
        const std::string word(literal);
        if (text_.compare(pos_, word.size(), word) != 0) fail("invalid literal");
        pos_ += word.size();
    }

    Json parseValue(int depth) {
        if (depth > maxDepth) fail("nesting deeper than " + std::to_string(maxDepth) + " levels");
        if (atEnd()) fail("unexpected end of input");
        switch (peek()) {
            case '{':
                return parseObject(depth);
            case '[':
                return parseArray(depth);
            case '"':
                return Json(parseString());
            case 't':
                expectLiteral("true");
                return Json(true);
            case 'f':
                expectLiteral("false");
                return Json(false);
            case 'n':
                expectLiteral("null");
                return Json();
            default:
                return Json(parseNumber());
        }
    }

    Json parseObject(int depth) {
        expect('{');
        Json object = Json::object();
        skipWhitespace();
        if (peek() == '}') {
            ++pos_;
            return object;
        }
        while (true) {
            skipWhitespace();
            if (peek() != '"') fail("expected a string key");
            const std::size_t keyPos = pos_;
            std::string key = parseString();
            if (object.contains(key)) {
                pos_ = keyPos;
                fail("duplicate key \"" + key + "\"");
            }
            skipWhitespace();
            expect(':');
            skipWhitespace();
            object[key] = parseValue(depth + 1);
            skipWhitespace();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect('}');
            return object;
        }
    }

    Json parseArray(int depth) {
        expect('[');
        Json array = Json::array();
        skipWhitespace();
        if (peek() == ']') {
            ++pos_;
            return array;
        }
        while (true) {
            skipWhitespace();
            array.push_back(parseValue(depth + 1));
            skipWhitespace();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect(']');
            return array;
        }
    }

    unsigned parseHex4() {
        if (pos_ + 4 > text_.size()) fail("truncated \\u escape");
        unsigned value = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = text_[pos_++];
            value <<= 4;
            if (c >= '0' && c <= '9') {
                value |= static_cast<unsigned>(c - '0');
            } else if (c >= 'a' && c <= 'f') {
                value |= static_cast<unsigned>(c - 'a' + 10);
            } else if (c >= 'A' && c <= 'F') {
                value |= static_cast<unsigned>(c - 'A' + 10);
            } else {
                --pos_;
                fail("invalid hex digit in \\u escape");
            }
        }
        return value;
    }

    static void appendUtf8(std::string& out, std::uint32_t codePoint) {
        if (codePoint < 0x80) {
            out += static_cast<char>(codePoint);
        } else if (codePoint < 0x800) {
            out += static_cast<char>(0xC0 | (codePoint >> 6));
            out += static_cast<char>(0x80 | (codePoint & 0x3F));
        } else if (codePoint < 0x10000) {
            out += static_cast<char>(0xE0 | (codePoint >> 12));
            out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (codePoint & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (codePoint >> 18));
            out += static_cast<char>(0x80 | ((codePoint >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (codePoint & 0x3F));
        }
    }

    std::uint32_t parseUnicodeEscape() {
        const unsigned high = parseHex4();
        if (high >= 0xDC00 && high <= 0xDFFF) fail("unpaired low surrogate in \\u escape");
        if (high < 0xD800 || high > 0xDBFF) return high;
        if (text_.compare(pos_, 2, "\\u") != 0) fail("unpaired high surrogate in \\u escape");
        pos_ += 2;
        const unsigned low = parseHex4();
        if (low < 0xDC00 || low > 0xDFFF) fail("invalid low surrogate in \\u escape");
        return 0x10000 + ((high - 0xD800) << 10) + (low - 0xDC00);
    }

    std::string parseString() {
        expect('"');
        std::string out;
        while (true) {
            if (atEnd()) fail("unterminated string");
            const char c = text_[pos_];
            if (c == '"') {
                ++pos_;
                return out;
            }
            if (static_cast<unsigned char>(c) < 0x20) fail("unescaped control character in string");
            if (c != '\\') {
                out += c;
                ++pos_;
                continue;
            }
            ++pos_;
            if (atEnd()) fail("unterminated escape");
            const char escape = text_[pos_++];
            switch (escape) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u':
                    appendUtf8(out, parseUnicodeEscape());
                    break;
                default:
                    --pos_;
                    fail("invalid escape sequence");
            }
        }
    }

    bool isDigit(char c) const { return c >= '0' && c <= '9'; }

    double parseNumber() {
        const std::size_t start = pos_;
        if (peek() == '-') ++pos_;
        if (peek() == '0') {
            ++pos_;
        } else if (isDigit(peek()) && !atEnd()) {
            while (!atEnd() && isDigit(peek())) ++pos_;
        } else {
            fail("invalid value");
        }
        if (peek() == '.') {
            ++pos_;
            if (atEnd() || !isDigit(peek())) fail("expected a digit after the decimal point");
            while (!atEnd() && isDigit(peek())) ++pos_;
        }
        if (peek() == 'e' || peek() == 'E') {
            ++pos_;
            if (peek() == '+' || peek() == '-') ++pos_;
            if (atEnd() || !isDigit(peek())) fail("expected a digit in the exponent");
            while (!atEnd() && isDigit(peek())) ++pos_;
        }
        double value = 0.0;
        const char* first = text_.data() + start;
        const char* last = text_.data() + pos_;
        const auto result = std::from_chars(first, last, value);
        if (result.ec == std::errc::result_out_of_range) {
            pos_ = start;
            fail("number out of range");
        }
        if (result.ec != std::errc() || result.ptr != last) {
            pos_ = start;
            fail("invalid number");
        }
        return value;
    }

    const std::string& text_;
    std::size_t pos_ = 0;
};

}  // namespace

Json Json::parse(const std::string& text) {
    return Parser(text).parseDocument();
}

bool Json::asBool() const {
    if (!isBool()) throwWrongType(type(), "bool");
    return std::get<bool>(value_);
}

double Json::asNumber() const {
    if (!isNumber()) throwWrongType(type(), "number");
    return std::get<double>(value_);
}

const std::string& Json::asString() const {
    if (!isString()) throwWrongType(type(), "string");
    return std::get<std::string>(value_);
}

const Json::ArrayItems& Json::items() const {
    if (!isArray()) throwWrongType(type(), "array");
    return std::get<ArrayItems>(value_);
}

const Json::ObjectMembers& Json::members() const {
    if (!isObject()) throwWrongType(type(), "object");
    return std::get<ObjectMembers>(value_);
}

Json& Json::operator[](const std::string& key) {
    if (isNull()) value_ = ObjectMembers{};
    if (!isObject()) throwWrongType(type(), "object");
    auto& members = std::get<ObjectMembers>(value_);
    for (auto& member : members) {
        if (member.first == key) return member.second;
    }
    members.emplace_back(key, Json());
    return members.back().second;
}

const Json& Json::at(const std::string& key) const {
    for (const auto& member : members()) {
        if (member.first == key) return member.second;
    }
    throw std::out_of_range("Json: no key \"" + key + "\"");
}

bool Json::contains(const std::string& key) const {
    if (!isObject()) return false;
    for (const auto& member : std::get<ObjectMembers>(value_)) {
        if (member.first == key) return true;
    }
    return false;
}

void Json::push_back(Json item) {
    if (isNull()) value_ = ArrayItems{};
    if (!isArray()) throwWrongType(type(), "array");
    std::get<ArrayItems>(value_).push_back(std::move(item));
}

const Json& Json::at(std::size_t index) const {
    const auto& array = items();
    checkIndex(index, array.size());
    return array[index];
}

Json& Json::at(std::size_t index) {
    if (!isArray()) throwWrongType(type(), "array");
    auto& array = std::get<ArrayItems>(value_);
    checkIndex(index, array.size());
    return array[index];
}

std::size_t Json::size() const {
    if (isArray()) return std::get<ArrayItems>(value_).size();
    if (isObject()) return std::get<ObjectMembers>(value_).size();
    return 0;
}

std::string Json::dump(int indent) const {
    std::string out;
    dumpTo(out, indent, 0);
    return out;
}

void Json::dumpTo(std::string& out, int indent, int depth) const {
    switch (type()) {
        case Type::Null:
            out += "null";
            return;
        case Type::Bool:
            out += std::get<bool>(value_) ? "true" : "false";
            return;
        case Type::Number:
            appendNumber(out, std::get<double>(value_));
            return;
        case Type::String:
            appendEscaped(out, std::get<std::string>(value_));
            return;
        case Type::Array: {
            const auto& array = std::get<ArrayItems>(value_);
            if (array.empty()) {
                out += "[]";
                return;
            }
            out += '[';
            for (std::size_t i = 0; i < array.size(); ++i) {
                if (i > 0) out += ',';
                appendNewline(out, indent, depth + 1);
                array[i].dumpTo(out, indent, depth + 1);
            }
            appendNewline(out, indent, depth);
            out += ']';
            return;
        }
        case Type::Object: {
            const auto& members = std::get<ObjectMembers>(value_);
            if (members.empty()) {
                out += "{}";
                return;
            }
            out += '{';
            for (std::size_t i = 0; i < members.size(); ++i) {
                if (i > 0) out += ',';
                appendNewline(out, indent, depth + 1);
                appendEscaped(out, members[i].first);
                out += indent > 0 ? ": " : ":";
                members[i].second.dumpTo(out, indent, depth + 1);
            }
            appendNewline(out, indent, depth);
            out += '}';
            return;
        }
    }
}

}  // namespace pibm
