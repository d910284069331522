// Render's frames as OpenEXR files (scanline, single part; ZIP compression, deflate
// level 1 by ISA-L, unless ExrCompression says otherwise).
//
// Channel layout (only the channels whose FrameImage arrays are non-empty):
//   R, G, B, A      HALF   linear, premultiplied alpha (rgba)
//   Z               FLOAT  depth along the viewing axis (camera-space z), +inf for background
//   P.X, P.Y, P.Z   FLOAT  world position of the surface seen, 0 for background
//   N.X, N.Y, N.Z   HALF   world-space normals (normal): 11 significant bits, an error
//                          below 2.5e-4 per component, as Blender writes them by
//                          default. FLOAT doubled the file and a third of its writing time.
//   Vector.X, .Y, .Z, .W  FLOAT  screen motion in pixels, x right, y up (motion):
//                          X, Y from the previous frame, Z, W to the next, as
//                          Blender's vector pass (a file of them reads as its
//                          "Vector" pass). With them, for Nuke's VectorBlur:
//   forward.u, forward.v    FLOAT  = Vector.Z, W (motion to the next frame)
//   backward.u, backward.v  FLOAT  = -Vector.X, -Y (motion toward the previous frame)
//   id              UINT   the glTF node index of the part seen, 0 for background (id)
// Header attributes, besides OpenEXR's required ones:
//   worldToCamera, worldToNDC  m44f  the standard attributes. OpenEXR's Imath uses
//                                    row vectors (p' = p * M), so the file holds the
//                                    transpose of FrameImage's column-vector matrix,
//                                    rounded to float.
//   frame                      int   FrameImage::frame
//   software                   string FrameImage::software
// The same FrameImage always gives the same bytes. Row 0 is the top row (INCREASING_Y,
// data window origin 0, 0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/image.h"
#include "shardkit/io/output_set.h"
#include "shardkit/result.h"

namespace shardkit::io {

// OpenEXR's compressions render offers. All are lossless but DWAA, which OpenEXR
// makes lossy (a DCT) on R, G, B and on every channel named *.Y, taken for
// luminance: N.Y, P.Y and Vector.Y too. A, Z, id and the other N and P channels stay exact.
enum class ExrCompression { Zip, Zips, Piz, Rle, None, Dwaa };

// "zip", "zips", "piz", "rle", "none", "dwaa"; false for anything else.
[[nodiscard]] bool parse_exr_compression(const std::string& name, ExrCompression& out);
[[nodiscard]] const char* exr_compression_name(ExrCompression compression);

// The threads OpenEXR compresses a frame's blocks of lines on (0 = every hardware
// thread). The first call wins, and it must come before the first encode_exr, which
// otherwise starts two. The bytes are the same for any number.
void set_exr_threads(unsigned threads);

// Serialises to memory. Internal error when the arrays do not match width * height or
// no channel is present.
Result<std::vector<std::uint8_t>> encode_exr(const FrameImage& image, ExrCompression compression = ExrCompression::Zip);

// Writes whole or not at all (a temporary file renamed over `path`).
Status write_exr(const FrameImage& image, const std::string& path);
// The same as one file of a set: nothing reaches `path` before outputs.commit().
Status write_exr(const FrameImage& image, const std::string& path, OutputSet& outputs,
                 ExrCompression compression = ExrCompression::Zip);

// Reads the channels above back; a channel group missing from the file leaves its
// array empty (a partial group is filled: R, G, B with 0, A with 1, N.* with 0). A
// file with a data window not at 0, 0 is read from its window's origin. Matrices come
// back transposed to FrameImage's convention; missing attributes stay zero / empty.
// Errors are one line, "PATH: message", ErrorKind::Input.
Result<FrameImage> read_exr(const std::string& path);
Result<FrameImage> decode_exr(const std::vector<std::uint8_t>& bytes, const std::string& display_name);

}  // namespace shardkit::io
