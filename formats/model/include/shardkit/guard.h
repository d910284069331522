// The one exception guard: every public entry point of a library runs its body
// through guard(), so no exception crosses a library boundary (DEVELOPERS.md) and
// every message has the same form.
#pragma once

#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <type_traits>

#include "shardkit/result.h"

namespace shardkit {

// An exception's text on one line: third-party libraries (OpenEXR, tinyobjloader)
// put newlines in theirs, and our errors are one line.
[[nodiscard]] inline std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

// Runs body (which returns a Result<T> or a Status) and turns what it throws into an
// error: "NAME: out of memory while DOING", "NAME: DOING failed: WHAT". kind says what
// an exception means here: Internal for our own code, Input where a third-party
// decoder throws on bad bytes. name may be empty (the caller adds it).
template <class Body>
[[nodiscard]] auto guard(std::string_view name, std::string_view doing, Body&& body,
                         ErrorKind kind = ErrorKind::Internal) -> std::invoke_result_t<Body> {
  const std::string prefix = name.empty() ? std::string() : std::string(name) + ": ";
  try {
    return body();
  } catch (const std::bad_alloc&) {
    // Every count was checked against its bytes before allocating (docs/robustness.md),
    // so running out is the machine's limit, not a bug: a resource error.
    return resource_error(prefix + "out of memory while " + std::string(doing));
  } catch (const std::exception& e) {
    return Error{kind, prefix + std::string(doing) + " failed: " + one_line(e.what())};
  } catch (...) {
    return Error{kind, prefix + std::string(doing) + " failed"};
  }
}

}  // namespace shardkit
