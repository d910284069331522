// The PLY header and a value stream over the body (ASCII, binary little or big
// endian). read_ply.cpp decides what the elements mean.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/result.h"
#include "text_scan.h"

namespace shardkit::io::detail {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyEncoding : std::uint8_t { Ascii, BinaryLittle, BinaryBig };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // of the values (of the items, for a list)
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int find(const std::string& property) const;  // -1 when absent
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // the first byte after end_header's line
};

// Parses the header; the message (without the file name) on failure.
bool parse_ply_header(const std::vector<std::uint8_t>& bytes, PlyHeader& header,
                      std::string& error);

// Reads the body value by value, every type as a double (exact for all PLY integer
// types). Fails on the end of the data or, in ASCII, on a token that is no number.
// A value read as double, for a message: %.17g (a cast to an integer type is undefined
// for NaN and values beyond it).
std::string number_text(double value);

class PlyValues {
 public:
  PlyValues(const std::vector<std::uint8_t>& bytes, const PlyHeader& header);
  bool read(PlyType type, double& out);
  // A list property's length: a whole number from 0 to 2^32-1 (an ASCII file or a float
  // count type can say -5, 2.5 or NaN). The entries are read from the bytes after it,
  // so a large length runs into the end of the data instead of allocating.
  bool read_list_length(const PlyProperty& property, std::uint64_t& length);
  // Skips one property (a list's count and items too).
  bool skip(const PlyProperty& property);
  // Why the last read failed: the end of the data, or (ASCII) a token that is no number.
  const std::string& failure() const { return failure_; }

 private:
  bool read_binary(PlyType type, double& out);
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  PlyEncoding encoding_;
  TextCursor text_;
  std::string failure_;
};

}  // namespace shardkit::io::detail
