// A file's bytes as pieces in file order, pointing into storage that `storage` keeps
// alive. Large outputs (a GLB of ten thousand parts) are handed to the OS as they lie,
// with writev, instead of being joined into one fresh buffer first: on the measured
// machine every fresh megabyte costs about 0.7 ms of page faults before a byte is copied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace shardkit::io {

struct BytePieces {
  std::vector<std::span<const std::uint8_t>> pieces;
  std::shared_ptr<const void> storage;  // what the pieces point into (may be empty)

  void add(const void* data, std::size_t size) {
    if (size > 0) pieces.emplace_back(static_cast<const std::uint8_t*>(data), size);
  }
  void add(std::string_view text) { add(text.data(), text.size()); }
  // Zero bytes, fewer than four (alignment padding).
  void add_zeros(std::size_t count);

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] std::vector<std::uint8_t> joined() const;
};

}  // namespace shardkit::io
