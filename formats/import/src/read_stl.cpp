// STL, ASCII and binary. Positions are kept 3 per facet as stored (the library welds
// later). Facet normals are not kept: they repeat what the winding says and are
// often zero or stale in real files, so corner_normals stays empty.
#include <cstring>
#include <string>

#include "mesh_builder.h"
#include "readers.h"
#include "sniff.h"
#include "text_scan.h"

namespace shardkit::io::detail {
namespace {

float read_f32(const std::uint8_t* p) {
  float f;
  std::memcpy(&f, p, 4);  // binary STL is little endian, as is every target here
  return f;
}

Result<Model> read_binary(const Source& source) {
  const auto& bytes = source.bytes;
  if (bytes.size() < 84) {
    return file_error(source, "truncated binary STL: " + std::to_string(bytes.size()) +
                                  " bytes, shorter than the 84-byte header");
  }
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::uint64_t room = (bytes.size() - 84) / 50;
  if (room < n) {
    return file_error(source, "truncated binary STL: the header says " + std::to_string(n) +
                                  " triangles but the file holds " + std::to_string(room));
  }
  Model model;
  if (bytes.size() != 84 + 50 * static_cast<std::uint64_t>(n)) {
    model.warnings.push_back(source.name + ": " +
                             std::to_string(bytes.size() - 84 - 50 * std::uint64_t(n)) +
                             " bytes after the last triangle ignored");
  }
  MeshBuilder builder;
  builder.reserve(3 * std::size_t(n), n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::uint8_t* facet = bytes.data() + 84 + 50 * std::size_t(t) + 12;  // skip normal
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      const std::uint8_t* v = facet + 12 * k;
      tri[k] = builder.add_position({read_f32(v), read_f32(v + 4), read_f32(v + 8)});
    }
    builder.add_triangle(tri, 0, nullptr, nullptr);
  }
  model.mesh = builder.finish();
  add_default_material(model);
  return model;
}

// ASCII: solid NAME / facet normal ... / outer loop / vertex x y z (3 or more) /
// endloop / endfacet / endsolid NAME, possibly several solids in one file.
class AsciiStl {
 public:
  explicit AsciiStl(const Source& source)
      : source_(source),
        cursor_(reinterpret_cast<const char*>(source.bytes.data()),
                reinterpret_cast<const char*>(source.bytes.data()) + source.bytes.size()) {}

  Result<Model> read() {
    std::string_view word = cursor_.token();
    while (word == "solid") {
      cursor_.line();  // the solid's name
      for (word = cursor_.token(); word == "facet"; word = cursor_.token()) {
        if (!read_facet()) return file_error(source_, error_);
      }
      if (word != "endsolid") {
        return file_error(source_, "ASCII STL: " + expected("'facet' or 'endsolid'", word));
      }
      cursor_.line();
      word = cursor_.token();
    }
    if (!word.empty()) return file_error(source_, "ASCII STL: " + expected("'solid'", word));
    Model model;
    model.mesh = builder_.finish();
    add_default_material(model);
    return model;
  }

 private:
  bool read_facet() {
    cursor_.line();  // "normal nx ny nz": not kept (see the top of this file)
    if (!keyword("outer") || !keyword("loop")) return false;
    std::vector<std::uint32_t> corners;
    std::string_view word;
    while ((word = cursor_.token()) == "vertex") {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        std::string_view number = cursor_.token();
        if (!to_double(number, p[k])) return fail(expected("a coordinate", number));
      }
      corners.push_back(builder_.add_position(p));
    }
    if (word != "endloop") return fail(expected("'vertex' or 'endloop'", word));
    if (!keyword("endfacet")) return false;
    if (corners.size() < 3) return fail("a facet with fewer than 3 vertices");
    // A facet with more than 3 vertices is a convex polygon: fan it.
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      builder_.add_triangle({corners[0], corners[k], corners[k + 1]}, 0, nullptr, nullptr);
    }
    return true;
  }

  bool keyword(std::string_view want) {
    std::string_view word = cursor_.token();
    return word == want || fail(expected("'" + std::string(want) + "'", word));
  }
  std::string expected(const std::string& what, std::string_view got) const {
    return "expected " + what + (got.empty() ? " before the end of the file"
                                             : ", found '" + std::string(got.substr(0, 40)) + "'");
  }
  bool fail(std::string message) {
    error_ = "ASCII STL: " + std::move(message);
    return false;
  }

  const Source& source_;
  TextCursor cursor_;
  MeshBuilder builder_;
  std::string error_;
};

// "solid" opens ASCII files but also many binary headers: only trust it when a
// facet or endsolid follows the first line.
bool looks_ascii(const std::vector<std::uint8_t>& bytes) {
  TextCursor cursor(reinterpret_cast<const char*>(bytes.data()),
                    reinterpret_cast<const char*>(bytes.data()) + bytes.size());
  if (cursor.token() != "solid") return false;
  cursor.line();
  std::string_view next = cursor.token();
  return next == "facet" || next == "endsolid";
}

}  // namespace

Result<Model> read_stl(const Source& source) {
  if (!stl_binary_size_matches(source.bytes) && looks_ascii(source.bytes)) {
    return AsciiStl(source).read();
  }
  return read_binary(source);
}

}  // namespace shardkit::io::detail
