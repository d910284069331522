// Small text helpers every part of the project uses (written once here).
#pragma once

#include <cctype>
#include <string_view>

namespace shardkit {

// ASCII case-insensitive suffix test, for file extensions: "Model.GLB" ends in ".glb".
[[nodiscard]] inline bool ends_with_ignoring_case(std::string_view text, std::string_view suffix) {
  if (text.size() < suffix.size()) return false;
  const std::string_view tail = text.substr(text.size() - suffix.size());
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(tail[i])) != std::tolower(static_cast<unsigned char>(suffix[i])))
      return false;
  return true;
}

}  // namespace shardkit
