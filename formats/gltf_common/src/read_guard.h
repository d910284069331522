// What every reader's public entry point shares: no exception escapes, and each
// becomes an Internal error that names the input.
#pragma once

#include <exception>
#include <new>
#include <string>

#include "shardkit/result.h"

namespace shardkit::io::detail {

// what: the kind of thing being read ("mesh", "parts"), for the out-of-memory message.
template <class T, class Read>
Result<T> guarded_read(const std::string& name, const char* what, Read&& read) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    return internal_error(name + ": out of memory while reading the " + what);
  } catch (const std::exception& e) {
    return internal_error(name + ": internal error while reading: " + e.what());
  } catch (...) {
    return internal_error(name + ": internal error while reading");
  }
}

}  // namespace shardkit::io::detail
