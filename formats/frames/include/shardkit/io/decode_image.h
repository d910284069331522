// Decoding embedded texture images (PNG or JPEG bytes, as Model / PartsScene keep
// them) to 8-bit RGBA for render's texture upload.
#pragma once

#include "shardkit/image.h"
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io {

// Any channel count becomes RGBA (grey is replicated, missing alpha is 255); 16-bit
// PNGs are reduced to 8 bits. Row 0 is the image's top row. Input error naming the
// image ("image 'stone_albedo': cannot decode: ...") for bytes stb_image rejects.
Result<DecodedImage> decode_image(const Image& image);

}  // namespace shardkit::io
