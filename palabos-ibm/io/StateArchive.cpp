// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/StateArchive.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pibm {
namespace {

constexpr char magic[8] = {'P', 'I', 'B', 'M', 'S', 'T', '0', '1'};

template <typename T>
void append(std::string& bytes, const T& value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

// Layout: magic, then per section: kind ('d' doubles, 'i' integer), name length (uint32), name,
// count (uint64), the values (native byte order: a checkpoint is read on the machine type it came from).
void StateWriter::put(const std::string& name, const double* values, std::size_t count) {
    bytes_.push_back('d');
    append(bytes_, static_cast<std::uint32_t>(name.size()));
    bytes_ += name;
    append(bytes_, static_cast<std::uint64_t>(count));
    if (count > 0) bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(double));
}

void StateWriter::put(const std::string& name, const std::vector<double>& values) {
    put(name, values.data(), values.size());
}

void StateWriter::putInteger(const std::string& name, long value) {
    bytes_.push_back('i');
    append(bytes_, static_cast<std::uint32_t>(name.size()));
    bytes_ += name;
    append(bytes_, static_cast<std::int64_t>(value));
}

void StateWriter::save(const std::string& path) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(magic, sizeof(magic));
    out.write(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the state archive " + path);
}

StateReader::StateReader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the state archive " + path_);
    std::ostringstream content;
    content << in.rdbuf();
    bytes_ = content.str();
    if (bytes_.size() < sizeof(magic) || std::memcmp(bytes_.data(), magic, sizeof(magic)) != 0)
        fail("not a palabos-ibm state archive");
    offset_ = sizeof(magic);
}

void StateReader::fail(const std::string& what) const {
    throw std::runtime_error("state archive " + path_ + ": " + what);
}

std::size_t StateReader::readHeader(const std::string& name, char kind) {
    auto take = [&](void* out, std::size_t size) {
        if (offset_ + size > bytes_.size()) fail("truncated at section '" + name + "'");
        std::memcpy(out, bytes_.data() + offset_, size);
        offset_ += size;
    };
    char found = 0;
    take(&found, 1);
    std::uint32_t length = 0;
    take(&length, sizeof(length));
    if (offset_ + length > bytes_.size()) fail("truncated at section '" + name + "'");
    const std::string stored = bytes_.substr(offset_, length);
    offset_ += length;
    if (found != kind || stored != name)
        fail("expected section '" + name + "', found '" + stored + "' (a checkpoint of another scene?)");
    if (kind == 'i') return 1;
    std::uint64_t count = 0;
    take(&count, sizeof(count));
    if (count > (bytes_.size() - offset_) / sizeof(double)) fail("truncated in section '" + name + "'");
    return static_cast<std::size_t>(count);
}

std::vector<double> StateReader::get(const std::string& name) {
    const std::size_t count = readHeader(name, 'd');
    std::vector<double> values(count);
    if (count > 0) std::memcpy(values.data(), bytes_.data() + offset_, count * sizeof(double));
    offset_ += count * sizeof(double);
    return values;
}

void StateReader::get(const std::string& name, double* values, std::size_t count) {
    const std::size_t stored = readHeader(name, 'd');
    if (stored != count)
        fail("section '" + name + "' holds " + std::to_string(stored) + " values, expected " +
             std::to_string(count) + " (a checkpoint of another scene?)");
    if (count > 0) std::memcpy(values, bytes_.data() + offset_, count * sizeof(double));
    offset_ += count * sizeof(double);
}

double StateReader::getValue(const std::string& name) {
    double value = 0.0;
    get(name, &value, 1);
    return value;
}

long StateReader::getInteger(const std::string& name) {
    readHeader(name, 'i');
    std::int64_t value = 0;
    if (offset_ + sizeof(value) > bytes_.size()) fail("truncated in section '" + name + "'");
    std::memcpy(&value, bytes_.data() + offset_, sizeof(value));
    offset_ += sizeof(value);
    return static_cast<long>(value);
}

void StateReader::finish() const {
    if (offset_ != bytes_.size())
        fail(std::to_string(bytes_.size() - offset_) + " bytes left over (a checkpoint of another scene?)");
}

}  // namespace pibm
