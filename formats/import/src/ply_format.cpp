#include "ply_format.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace shardkit::io::detail {
namespace {

bool parse_type(std::string_view name, PlyType& type) {
  struct Name { const char* a; const char* b; PlyType type; };
  static const Name names[] = {
      {"char", "int8", PlyType::Int8},       {"uchar", "uint8", PlyType::UInt8},
      {"short", "int16", PlyType::Int16},    {"ushort", "uint16", PlyType::UInt16},
      {"int", "int32", PlyType::Int32},      {"uint", "uint32", PlyType::UInt32},
      {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64}};
  for (const Name& n : names) {
    if (name == n.a || name == n.b) {
      type = n.type;
      return true;
    }
  }
  return false;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool parse_property(TextCursor& words, PlyElement& element, std::string& error) {
  PlyProperty property;
  std::string_view type = words.token();
  if (type == "list") {
    property.is_list = true;
    if (!parse_type(words.token(), property.count_type) || property.count_type == PlyType::Float32 ||
        property.count_type == PlyType::Float64) {
      error = "bad list count type in property of element " + element.name;
      return false;
    }
    type = words.token();
  }
  if (!parse_type(type, property.type)) {
    error = "unknown property type '" + std::string(type) + "' in element " + element.name;
    return false;
  }
  property.name = std::string(words.token());
  element.properties.push_back(std::move(property));
  return true;
}

bool parse_format(TextCursor& words, PlyHeader& header, std::string& error) {
  std::string_view f = words.token();
  if (f == "ascii") header.encoding = PlyEncoding::Ascii;
  else if (f == "binary_little_endian") header.encoding = PlyEncoding::BinaryLittle;
  else if (f == "binary_big_endian") header.encoding = PlyEncoding::BinaryBig;
  else {
    error = "unknown PLY format '" + std::string(f) + "'";
    return false;
  }
  return true;
}

bool parse_line(std::string_view line, PlyHeader& header, std::string& error) {
  TextCursor words(line);
  std::string_view keyword = words.token();
  if (keyword.empty() || keyword == "comment" || keyword == "obj_info") return true;
  if (keyword == "format") return parse_format(words, header, error);
  if (keyword == "element") {
    PlyElement element;
    element.name = std::string(words.token());
    std::int64_t count = -1;
    if (!to_int(words.token(), count) || count < 0) {
      error = "bad count for element " + element.name;
      return false;
    }
    element.count = static_cast<std::uint64_t>(count);
    header.elements.push_back(std::move(element));
    return true;
  }
  if (keyword == "property") {
    if (header.elements.empty()) {
      error = "property before any element in the header";
      return false;
    }
    return parse_property(words, header.elements.back(), error);
  }
  error = "unknown header line '" + std::string(line.substr(0, 40)) + "'";
  return false;
}

}  // namespace

int PlyElement::find(const std::string& property) const {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property) return static_cast<int>(i);
  }
  return -1;
}

// The fewest bytes one element can take: its scalars and list counts in binary (a
// list may be empty), a digit and a separator per property in ASCII. At least 1, so
// an element without properties cannot claim a count that loops for ever.
std::uint64_t min_element_bytes(const PlyElement& e, PlyEncoding encoding) {
  std::uint64_t bytes = 0;
  for (const PlyProperty& p : e.properties) {
    bytes += encoding == PlyEncoding::Ascii ? 2 : type_size(p.is_list ? p.count_type : p.type);
  }
  return std::max<std::uint64_t>(bytes, 1);
}

// Every element count against the bytes after the header, before the reader reserves
// anything: a header that claims more than the body can hold is refused whole.
bool check_counts(const PlyHeader& header, std::size_t body_bytes, std::string& error) {
  // The last ASCII value may end the file without a separator.
  std::uint64_t left = body_bytes + (header.encoding == PlyEncoding::Ascii ? 1 : 0);
  for (const PlyElement& e : header.elements) {
    const std::uint64_t each = min_element_bytes(e, header.encoding);
    if (e.count > left / each) {
      error = "element " + e.name + " claims " + std::to_string(e.count) + " elements, more than the " +
              std::to_string(body_bytes) + " bytes after the header hold";
      return false;
    }
    left -= e.count * each;
  }
  return true;
}

bool parse_ply_header(const std::vector<std::uint8_t>& bytes, PlyHeader& header,
                      std::string& error) {
  const char* begin = reinterpret_cast<const char*>(bytes.data());
  TextCursor cursor(begin, begin + bytes.size());
  if (cursor.line() != "ply") {
    error = "not a PLY file (no 'ply' line)";
    return false;
  }
  while (!cursor.at_end()) {
    std::string_view line = cursor.line();
    if (line == "end_header" || line.substr(0, 11) == "end_header ") {
      header.body_offset = static_cast<std::size_t>(cursor.position() - begin);
      return check_counts(header, bytes.size() - header.body_offset, error);
    }
    if (!parse_line(line, header, error)) return false;
  }
  error = "unexpected end of file in the header (no end_header)";
  return false;
}

PlyValues::PlyValues(const std::vector<std::uint8_t>& bytes, const PlyHeader& header)
    : p_(bytes.data() + header.body_offset),
      end_(bytes.data() + bytes.size()),
      encoding_(header.encoding),
      text_(reinterpret_cast<const char*>(p_), reinterpret_cast<const char*>(end_)) {}

template <class T>
static T load(const std::uint8_t* p, bool swap) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, p, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

bool PlyValues::read_binary(PlyType type, double& out) {
  std::size_t size = type_size(type);
  if (static_cast<std::size_t>(end_ - p_) < size) {
    failure_ = "unexpected end of file";
    return false;
  }
  bool swap = (encoding_ == PlyEncoding::BinaryBig) != (std::endian::native == std::endian::big);
  switch (type) {
    case PlyType::Int8: out = load<std::int8_t>(p_, false); break;
    case PlyType::UInt8: out = load<std::uint8_t>(p_, false); break;
    case PlyType::Int16: out = load<std::int16_t>(p_, swap); break;
    case PlyType::UInt16: out = load<std::uint16_t>(p_, swap); break;
    case PlyType::Int32: out = load<std::int32_t>(p_, swap); break;
    case PlyType::UInt32: out = load<std::uint32_t>(p_, swap); break;
    case PlyType::Float32: out = load<float>(p_, swap); break;
    case PlyType::Float64: out = load<double>(p_, swap); break;
  }
  p_ += size;
  return true;
}

bool PlyValues::read(PlyType type, double& out) {
  if (encoding_ != PlyEncoding::Ascii) return read_binary(type, out);
  std::string_view token = text_.token();
  if (to_double(token, out)) return true;
  failure_ = token.empty() ? "unexpected end of file"
                           : "'" + std::string(token.substr(0, 40)) + "' is not a number";
  return false;
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

bool PlyValues::read_list_length(const PlyProperty& property, std::uint64_t& length) {
  double value = 0;
  if (!read(property.count_type, value)) return false;
  if (!(value >= 0 && value <= 4294967295.0 && value == std::floor(value))) {
    failure_ = "list " + property.name + " has length " + number_text(value) + ", not a whole number from 0 to 2^32-1";
    return false;
  }
  length = static_cast<std::uint64_t>(value);
  return true;
}

bool PlyValues::skip(const PlyProperty& property) {
  double value = 0;
  if (!property.is_list) return read(property.type, value);
  std::uint64_t n = 0;
  if (!read_list_length(property, n)) return false;
  if (encoding_ != PlyEncoding::Ascii) {
    std::uint64_t bytes = n * type_size(property.type);
    if (static_cast<std::uint64_t>(end_ - p_) < bytes) {
      failure_ = "unexpected end of file";
      return false;
    }
    p_ += bytes;
    return true;
  }
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!read(property.type, value)) return false;
  }
  return true;
}

}  // namespace shardkit::io::detail
