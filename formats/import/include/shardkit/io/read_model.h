// Mesh readers: OBJ (+MTL), PLY, STL, OFF, glTF/GLB (Draco too), Draco .drc.
// Every reader returns one world-space Model (node transforms applied) in double
// precision, triangulated, with at least one material. Errors are one line that
// names the file: "FILE: what is wrong".
// UVs follow glTF's convention (v down, origin at the image's top left): glTF UVs are
// kept as they are, OBJ / PLY / OFF / Draco UVs (v up) become (u, 1 - v).
// Positions are kept as given: nothing is welded or dropped here. Values are checked
// against the ranges in shardkit/value_range.h (positions finite and within 1e18,
// texture coordinates finite floats, glTF node transforms finite and invertible), and
// every count in a file against the bytes that back it before anything is allocated;
// a failure is an input error naming the file and the element.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/io/read_file.h"  // read_file_bytes, input_location: callers of read_model use them
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io {

// Format names: "obj", "ply", "stl", "off", "gltf", "glb", "drc".
struct ReadOptions {
  std::string format;  // empty: from the file extension, else sniffed from the bytes
};

// Reads a file; path "-" reads standard input (then the format is sniffed unless given).
Result<Model> read_model(const std::string& path, const ReadOptions& options = {});

// Reads from memory. display_name is used in messages and for Model::name; base_dir
// resolves side files (MTL, textures, .bin buffers).
Result<Model> read_model_bytes(const std::vector<std::uint8_t>& bytes, const std::string& display_name,
                               const std::string& base_dir, const std::string& format);

// The format a file name or content implies ("" when unknown).
std::string format_from_extension(const std::string& path);
std::string sniff_format(const std::vector<std::uint8_t>& bytes);

}  // namespace shardkit::io
