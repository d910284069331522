// How long work reports how far it got, for a progress bar: (done, total), called
// on the caller's thread or under the caller's lock, never for the bytes' sake.
#pragma once

#include <cstddef>
#include <functional>

namespace shardkit {

using Progress = std::function<void(std::size_t done, std::size_t total)>;

}  // namespace shardkit
