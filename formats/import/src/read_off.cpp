// OFF (Geomview): [ST][C][N][4][n]OFF header, then counts, one vertex per line, then
// one face per line ("n i0 i1 ... [colour]"). '#' starts a comment anywhere.
// Colours (vertex or face) are skipped; NOFF normals and STOFF texture coordinates
// are kept. Polygons are fan-triangulated, which is right for the convex faces OFF
// files hold (a concave polygon would need ear cutting).
#include <algorithm>
#include <string>
#include <vector>

#include "mesh_builder.h"
#include "readers.h"
#include "text_scan.h"

namespace shardkit::io::detail {
namespace {

struct Header {
  bool normals = false;
  bool texcoords = false;
  std::int64_t vertices = 0, faces = 0;
};

class OffReader {
 public:
  explicit OffReader(const Source& source)
      : source_(source),
        cursor_(reinterpret_cast<const char*>(source.bytes.data()),
                reinterpret_cast<const char*>(source.bytes.data()) + source.bytes.size()) {}

  Result<Model> read() {
    if (!read_header() || !read_vertices() || !read_faces()) return file_error(source_, error_);
    Model model;
    model.mesh = builder_.finish();
    add_default_material(model);
    return model;
  }

 private:
  // The next line with something on it, comment removed, split into tokens.
  bool next_line(const char* what) {
    tokens_.clear();
    while (tokens_.empty()) {
      if (cursor_.at_end()) return fail("unexpected end of file in " + std::string(what));
      ++line_number_;
      std::string_view line = cursor_.line();
      line = line.substr(0, line.find('#'));
      TextCursor words(line);
      for (std::string_view w = words.token(); !w.empty(); w = words.token()) tokens_.push_back(w);
    }
    return true;
  }

  bool read_header() {
    if (!next_line("the header")) return false;
    std::string_view keyword = tokens_[0];
    std::size_t n = keyword.size();
    if (n < 3 || keyword.substr(n - 3) != "OFF" ||
        keyword.find_first_not_of("STCN4n") != n - 3) {
      return fail("not an OFF file (the first word is '" + std::string(keyword.substr(0, 40)) +
                  "', expected OFF, COFF, NOFF, STOFF, ...)");
    }
    if (keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
      return fail("only 3D OFF files are supported");
    header_.normals = keyword.find('N') != std::string_view::npos;
    header_.texcoords = keyword.substr(0, 2) == "ST";
    tokens_.erase(tokens_.begin());
    if (!tokens_.empty() && tokens_[0] == "BINARY") return fail("binary OFF is not supported");
    // The counts may share the keyword's line.
    if (tokens_.empty() && !next_line("the header")) return false;
    if (tokens_.size() < 2 || !to_int(tokens_[0], header_.vertices) ||
        !to_int(tokens_[1], header_.faces) || header_.vertices < 0 || header_.faces < 0 ||
        header_.vertices > 0xffffffffLL) {
      return fail("line " + std::to_string(line_number_) +
                  ": expected the vertex and face counts");
    }
    return counts_fit();
  }

  // Every vertex and face takes at least one byte after the counts: a header that
  // claims more is refused before anything is reserved. A merely short file is
  // reported where it ends ("unexpected end of file in the vertices").
  bool counts_fit() {
    const auto left = static_cast<std::uint64_t>(source_.bytes.data() + source_.bytes.size() -
                                                 reinterpret_cast<const std::uint8_t*>(cursor_.position()));
    const auto claimed = static_cast<std::uint64_t>(header_.vertices) + static_cast<std::uint64_t>(header_.faces);
    if (claimed <= left) return true;
    return fail("the header claims " + std::to_string(header_.vertices) + " vertices and " +
                std::to_string(header_.faces) + " faces, more than the " + std::to_string(left) +
                " bytes after it hold");
  }

  bool read_vertices() {
    std::size_t need = 3 + (header_.normals ? 3 : 0) + (header_.texcoords ? 2 : 0);
    // A vertex line takes at least 6 bytes: a lying header must not allocate.
    std::size_t room = source_.bytes.size() / 6;
    builder_.reserve(std::min<std::size_t>(header_.vertices, room),
                     std::min<std::size_t>(2 * header_.faces, room));
    for (std::int64_t i = 0; i < header_.vertices; ++i) {
      if (!next_line("the vertices")) return false;
      if (tokens_.size() < need) return fail(bad_line("a vertex"));
      double v[8];
      for (std::size_t k = 0; k < 3 + (header_.normals ? 3 : 0); ++k) {
        if (!to_double(tokens_[k], v[k])) return fail(bad_line("a vertex"));
      }
      builder_.add_position({v[0], v[1], v[2]});
      if (header_.normals) normals_.push_back({v[3], v[4], v[5]});
      // Texture coordinates end the line, after any colour.
      if (header_.texcoords) {
        double s, t;
        if (!to_double(tokens_[tokens_.size() - 2], s) || !to_double(tokens_.back(), t))
          return fail(bad_line("a vertex"));
        uvs_.push_back(flip_v({s, t}));
      }
    }
    return true;
  }

  bool read_faces() {
    std::vector<std::uint32_t> polygon;
    for (std::int64_t f = 0; f < header_.faces; ++f) {
      if (!next_line("the faces")) return false;
      std::int64_t n = 0;
      if (!to_int(tokens_[0], n) || n < 0 || std::size_t(n) + 1 > tokens_.size())
        return fail(bad_line("a face"));
      polygon.clear();
      for (std::int64_t k = 1; k <= n; ++k) {
        std::int64_t index = 0;
        if (!to_int(tokens_[k], index)) return fail(bad_line("a face"));
        if (index < 0 || index >= header_.vertices) {
          return fail("vertex index " + std::to_string(index) + " out of range (" +
                      std::to_string(header_.vertices) + " vertices) in face " +
                      std::to_string(f));
        }
        polygon.push_back(static_cast<std::uint32_t>(index));
      }
      add_polygon(polygon);  // fewer than 3 corners: a point or edge, no triangle
    }
    return true;
  }

  void add_polygon(const std::vector<std::uint32_t>& polygon) {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      Tri tri{polygon[0], polygon[k], polygon[k + 1]};
      CornerNormals n;
      CornerUvs uv;
      for (int c = 0; c < 3; ++c) {
        if (header_.normals) n[c] = normals_[tri[c]];
        if (header_.texcoords) uv[c] = uvs_[tri[c]];
      }
      builder_.add_triangle(tri, 0, header_.normals ? &n : nullptr,
                            header_.texcoords ? &uv : nullptr);
    }
  }

  std::string bad_line(const char* what) const {
    return "line " + std::to_string(line_number_) + ": cannot read " + what;
  }
  bool fail(std::string message) {
    error_ = std::move(message);
    return false;
  }

  const Source& source_;
  TextCursor cursor_;
  Header header_;
  std::vector<std::string_view> tokens_;
  std::size_t line_number_ = 0;
  std::vector<Vec3> normals_;
  std::vector<Vec2> uvs_;
  MeshBuilder builder_;
  std::string error_;
};

}  // namespace

Result<Model> read_off(const Source& source) { return OffReader(source).read(); }

}  // namespace shardkit::io::detail
