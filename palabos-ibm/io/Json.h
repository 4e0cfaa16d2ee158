// SPDX-License-Identifier: AGPL-3.0-or-later
// A small JSON value for run summaries and metadata: null, bool, number, string, array and object
// (keys kept in insertion order). dump() writes standard JSON; parse() is a strict RFC 8259 reader.
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace pibm {

class Json {
public:
    enum class Type { Null, Bool, Number, String, Array, Object };
    using ArrayItems = std::vector<Json>;
    using ObjectMembers = std::vector<std::pair<std::string, Json>>;

    Json() = default;  // null
    Json(std::nullptr_t) {}
    Json(bool value) : value_(value) {}
    Json(double value) : value_(value) {}
    // Every integer type (int, long, std::size_t, ...) but bool and char; stored as a double, exact up
    // to 2^53.
    template <typename Integer,
              std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool> &&
                                   !std::is_same_v<Integer, char>,
                               int> = 0>
    Json(Integer value) : value_(static_cast<double>(value)) {}
    Json(std::string value) : value_(std::move(value)) {}
    Json(const char* value) : value_(std::string(value)) {}

    static Json object() { return Json(ObjectMembers{}); }
    static Json array() { return Json(ArrayItems{}); }
    // Strict parser: one JSON value, optionally surrounded by whitespace. Throws std::runtime_error
    // with line and column on malformed input, numbers out of double range and duplicate keys.
    static Json parse(const std::string& text);

    Type type() const { return static_cast<Type>(value_.index()); }
    bool isNull() const { return type() == Type::Null; }
    bool isBool() const { return type() == Type::Bool; }
    bool isNumber() const { return type() == Type::Number; }
    bool isString() const { return type() == Type::String; }
    bool isArray() const { return type() == Type::Array; }
    bool isObject() const { return type() == Type::Object; }

    // Typed access; each throws std::runtime_error when the value holds another type.
    bool asBool() const;
    double asNumber() const;
    const std::string& asString() const;
    const ArrayItems& items() const;
    const ObjectMembers& members() const;

    // Object access. operator[] turns a null value into an object and creates a missing key (as null).
    Json& operator[](const std::string& key);
    const Json& operator[](const std::string& key) const { return at(key); }
    const Json& at(const std::string& key) const;  // throws std::out_of_range for a missing key
    bool contains(const std::string& key) const;

    // Array access. push_back turns a null value into an array.
    void push_back(Json item);
    const Json& at(std::size_t index) const;  // throws std::out_of_range
    Json& at(std::size_t index);
    const Json& operator[](std::size_t index) const { return at(index); }  // checked, like at()
    Json& operator[](std::size_t index) { return at(index); }

    // Number of array items or object members; 0 for scalars.
    std::size_t size() const;

    // indent > 0: pretty-printed with that many spaces per level; indent <= 0: one line.
    // Non-finite numbers are written as null.
    std::string dump(int indent = 2) const;

    friend bool operator==(const Json& a, const Json& b) { return a.value_ == b.value_; }
    friend bool operator!=(const Json& a, const Json& b) { return !(a == b); }

private:
    explicit Json(ArrayItems items) : value_(std::move(items)) {}
    explicit Json(ObjectMembers members) : value_(std::move(members)) {}

    void dumpTo(std::string& out, int indent, int depth) const;

    std::variant<std::nullptr_t, bool, double, std::string, ArrayItems, ObjectMembers> value_;
};

}  // namespace pibm
