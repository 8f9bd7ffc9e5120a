// Little-endian field access at the offsets the message table derived.
#include "mission/mavlink/payload.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace nadir::mavlink {
namespace {

const MessageDef& definition(std::uint32_t id) {
  const MessageDef* m = find_message(id);
  if (!m) throw std::logic_error("MAVLink message " + std::to_string(id) + " is not in the table");
  return *m;
}

const WireField& field_of(const MessageDef& m, std::string_view name, bool text) {
  const WireField* f = find_field(m, name);
  if (!f) throw std::logic_error(std::string(m.name) + " has no field " + std::string(name));
  if ((f->def.type == FieldType::Char) != text)
    throw std::logic_error(std::string(m.name) + "." + std::string(name) +
                           (text ? " is not text" : " is text"));
  return *f;
}

template <typename I>
I saturate(double v) {
  if (std::isnan(v)) return 0;
  if (v <= double(std::numeric_limits<I>::min())) return std::numeric_limits<I>::min();
  if (v >= double(std::numeric_limits<I>::max())) return std::numeric_limits<I>::max();
  if constexpr (std::is_same_v<I, std::uint64_t>)
    return I(std::floor(v + 0.5));  // beyond long long's range
  else
    return I(std::llround(v));
}

void store(std::uint8_t* at, std::uint64_t bits, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) at[i] = std::uint8_t(bits >> (8 * i));
}

std::uint64_t load(const std::uint8_t* at, std::size_t size) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < size; ++i) bits |= std::uint64_t(at[i]) << (8 * i);
  return bits;
}

void put(std::uint8_t* at, FieldType type, double v) {
  switch (type) {
    case FieldType::U8:
    case FieldType::Char:
      return store(at, saturate<std::uint8_t>(v), 1);
    case FieldType::I8:
      return store(at, std::uint8_t(saturate<std::int8_t>(v)), 1);
    case FieldType::U16:
      return store(at, saturate<std::uint16_t>(v), 2);
    case FieldType::I16:
      return store(at, std::uint16_t(saturate<std::int16_t>(v)), 2);
    case FieldType::U32:
      return store(at, saturate<std::uint32_t>(v), 4);
    case FieldType::I32:
      return store(at, std::uint32_t(saturate<std::int32_t>(v)), 4);
    case FieldType::U64:
      return store(at, saturate<std::uint64_t>(v), 8);
    case FieldType::I64:
      return store(at, std::uint64_t(saturate<std::int64_t>(v)), 8);
    case FieldType::F32: {
      const float f = float(v);
      std::uint32_t bits;
      std::memcpy(&bits, &f, 4);
      return store(at, bits, 4);
    }
    case FieldType::F64: {
      std::uint64_t bits;
      std::memcpy(&bits, &v, 8);
      return store(at, bits, 8);
    }
  }
}

double get_value(const std::uint8_t* at, FieldType type) {
  switch (type) {
    case FieldType::U8:
    case FieldType::Char:
      return double(load(at, 1));
    case FieldType::I8:
      return double(std::int8_t(load(at, 1)));
    case FieldType::U16:
      return double(load(at, 2));
    case FieldType::I16:
      return double(std::int16_t(load(at, 2)));
    case FieldType::U32:
      return double(load(at, 4));
    case FieldType::I32:
      return double(std::int32_t(load(at, 4)));
    case FieldType::U64:
      return double(load(at, 8));
    case FieldType::I64:
      return double(std::int64_t(load(at, 8)));
    case FieldType::F32: {
      const std::uint32_t bits = std::uint32_t(load(at, 4));
      float f;
      std::memcpy(&f, &bits, 4);
      return f;
    }
    case FieldType::F64: {
      const std::uint64_t bits = load(at, 8);
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
  }
  return 0;
}

std::size_t element_offset(const WireField& f, std::size_t index) {
  const std::size_t count = std::max<std::size_t>(1, f.def.array_length);
  if (index >= count)
    throw std::logic_error(std::string(f.def.name) + ": element " + std::to_string(index) + " of " +
                           std::to_string(count));
  return f.offset + index * field_type_size(f.def.type);
}

}  // namespace

PayloadWriter::PayloadWriter(std::uint32_t message_id) : message_(definition(message_id)) {
  payload_.message_id = message_id;
  payload_.length = message_.max_length;
}

PayloadWriter& PayloadWriter::set(std::string_view field, double value) {
  return set_element(field, 0, value);
}

PayloadWriter& PayloadWriter::set_element(std::string_view field, std::size_t index, double value) {
  const WireField& f = field_of(message_, field, false);
  put(payload_.bytes.data() + element_offset(f, index), f.def.type, value);
  return *this;
}

PayloadWriter& PayloadWriter::set_u64(std::string_view field, std::uint64_t value) {
  const WireField& f = field_of(message_, field, false);
  if (f.def.type != FieldType::U64) throw std::logic_error(std::string(field) + " is not uint64_t");
  store(payload_.bytes.data() + f.offset, value, 8);
  return *this;
}

PayloadWriter& PayloadWriter::set_text(std::string_view field, std::string_view text) {
  const WireField& f = field_of(message_, field, true);
  std::uint8_t* at = payload_.bytes.data() + f.offset;
  std::memset(at, 0, f.size);
  std::memcpy(at, text.data(), std::min(text.size(), f.size));  // NUL only if it fits
  return *this;
}

PayloadReader::PayloadReader(std::uint32_t message_id, const std::uint8_t* bytes, std::size_t size)
    : message_(definition(message_id)) {
  std::memcpy(bytes_.data(), bytes, std::min(size, message_.max_length));
}

double PayloadReader::get(std::string_view field) const { return get_element(field, 0); }

double PayloadReader::get_element(std::string_view field, std::size_t index) const {
  const WireField& f = field_of(message_, field, false);
  return get_value(bytes_.data() + element_offset(f, index), f.def.type);
}

std::uint64_t PayloadReader::get_u64(std::string_view field) const {
  const WireField& f = field_of(message_, field, false);
  if (f.def.type != FieldType::U64) throw std::logic_error(std::string(field) + " is not uint64_t");
  return load(bytes_.data() + f.offset, 8);
}

std::string PayloadReader::get_text(std::string_view field) const {
  const WireField& f = field_of(message_, field, true);
  const char* at = reinterpret_cast<const char*>(bytes_.data() + f.offset);
  return std::string(at, strnlen(at, f.size));
}

}  // namespace nadir::mavlink
