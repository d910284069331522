// CSV and JSON-lines tables of a Track. Both are built from the same rows and column
// names, so the two formats cannot drift apart.
#include "shardkit/io/write_track.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shardkit/io/atomic_file.h"
#include "shardkit/guard.h"
#include "shardkit/text.h"
#include "track_check.h"

namespace shardkit::io {
namespace {

// Shortest round-trip form ("0.1", "1e+300", "-0"); std::to_chars never depends on
// the locale, unlike printf.
std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string number(std::uint64_t v) { return std::to_string(v); }

const std::vector<const char*> kPieceColumns = {"frame", "time", "node", "tx", "ty",
                                                "tz",    "qx",   "qy",   "qz", "qw"};
const std::vector<const char*> kParticleColumns = {"frame", "time", "group", "id", "px", "py",
                                                   "pz",    "vx",   "vy",    "vz", "age"};

// One row's cells in column order: formatted text, and whether it is a string.
struct Cell {
  std::string text;
  bool quoted = false;
};
using Row = std::vector<Cell>;

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const Cell& cell) {
  if (!cell.quoted || cell.text.find_first_of(",\"\r\n") == std::string::npos) return cell.text;
  std::string out = "\"";
  for (char c : cell.text) {
    out += c;
    if (c == '"') out += c;
  }
  out += '"';
  return out;
}

void append_json_string(std::string& out, const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
}

// CSV gets its header line even when there are no rows.
class Table {
 public:
  Table(TrackFormat format, const std::vector<const char*>& columns)
      : format_(format), columns_(columns) {
    if (format_ != TrackFormat::Csv) return;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i) text_ += ',';
      text_ += columns_[i];
    }
    text_ += '\n';
  }

  void add(const Row& row) {
    if (format_ == TrackFormat::Csv) {
      add_csv(row);
    } else {
      add_json(row);
    }
  }

  std::string finish() { return std::move(text_); }

 private:
  void add_csv(const Row& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) text_ += ',';
      text_ += csv_field(row[i]);
    }
    text_ += '\n';
  }
  void add_json(const Row& row) {
    text_ += '{';
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) text_ += ',';
      append_json_string(text_, columns_[i]);
      text_ += ':';
      if (row[i].quoted) {
        append_json_string(text_, row[i].text);
      } else {
        text_ += row[i].text;
      }
    }
    text_ += "}\n";
  }

  TrackFormat format_;
  const std::vector<const char*>& columns_;
  std::string text_;
};

double frame_time(const Track& track, int frame) { return double(frame) / track.fps; }

Row piece_row(const Track& track, int f, const PieceTrack& piece) {
  const Vec3& t = piece.translation[f];
  const Quat& q = piece.rotation[f];
  return {{std::to_string(f)}, {number(frame_time(track, f))}, {piece.node, true},
          {number(t.x)},       {number(t.y)},                  {number(t.z)},
          {number(q.x)},       {number(q.y)},                  {number(q.z)},
          {number(q.w)}};
}

Row particle_row(const Track& track, int f, const ParticleTrack& group, std::size_t i) {
  const ParticleSnapshot& s = group.frames[f];
  const Vec3 p = s.position[i], v = s.velocity[i];
  return {{std::to_string(f)}, {number(frame_time(track, f))}, {group.group, true},
          {number(s.id[i])},   {number(p.x)},                  {number(p.y)},
          {number(p.z)},       {number(v.x)},                  {number(v.y)},
          {number(v.z)},       {number(s.age[i])}};
}

std::string piece_text(const Track& track, TrackFormat format) {
  Table table(format, kPieceColumns);
  for (int f = 0; f < track.frames; ++f) {
    for (const PieceTrack& piece : track.pieces) table.add(piece_row(track, f, piece));
  }
  return table.finish();
}

std::string particle_text(const Track& track, TrackFormat format) {
  Table table(format, kParticleColumns);
  for (int f = 0; f < track.frames; ++f) {
    for (const ParticleTrack& group : track.groups) {
      for (std::size_t i = 0; i < group.frames[f].id.size(); ++i) {
        table.add(particle_row(track, f, group, i));
      }
    }
  }
  return table.finish();
}

template <class Text>
Result<std::string> checked(const Track& track, Text text) {
  return guard("", "formatting the track", [&]() -> Result<std::string> {
    if (Status s = detail::check_track(track); !s) return s.error();
    return text();
  });
}

TrackFormat format_for_path(const std::string& path) {
  return ends_with_ignoring_case(path, ".jsonl") ? TrackFormat::JsonLines : TrackFormat::Csv;
}

Status write_text(const std::string& path, const Result<std::string>& text, OutputSet& outputs) {
  if (!text) {
    const std::string name = path == "-" ? "<stdout>" : path;
    return Error{text.error().kind, name + ": " + text.error().message};
  }
  return outputs.stage(path, std::string_view(text.value()));
}

}  // namespace

Result<std::string> format_piece_track(const Track& track, TrackFormat format) {
  return checked(track, [&] { return piece_text(track, format); });
}

Result<std::string> format_particle_track(const Track& track, TrackFormat format) {
  return checked(track, [&] { return particle_text(track, format); });
}

Status write_piece_track(const Track& track, const std::string& path, OutputSet& outputs) {
  return guard(path, "writing",
               [&] { return write_text(path, format_piece_track(track, format_for_path(path)), outputs); });
}

Status write_particle_track(const Track& track, const std::string& path, OutputSet& outputs) {
  return guard(path, "writing",
               [&] { return write_text(path, format_particle_track(track, format_for_path(path)), outputs); });
}

Status write_piece_track(const Track& track, const std::string& path) {
  return write_alone([&](OutputSet& outputs) { return write_piece_track(track, path, outputs); });
}

Status write_particle_track(const Track& track, const std::string& path) {
  return write_alone([&](OutputSet& outputs) { return write_particle_track(track, path, outputs); });
}

}  // namespace shardkit::io
