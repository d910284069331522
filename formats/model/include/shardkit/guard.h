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

// The first line of an exception's text: third-party libraries put newlines in
// theirs, and our errors are one line.
[[nodiscard]] inline std::string first_line(std::string_view text) {
  return std::string(text.substr(0, text.find('\n')));
}

// Runs body (which returns a Result<T> or a Status) and turns what it throws into an
// error: "NAME: out of memory while DOING", "NAME: DOING failed: WHAT". kind says what
// an exception means here: Internal for our own code, Input where a third-party
// decoder throws on bad bytes. name may be empty (the caller adds it).
template <class Body>
[[nodiscard]] auto guard(std::string_view name, std::string_view doing, Body&& body,
                         ErrorKind kind = ErrorKind::Internal) -> std::invoke_result_t<Body> {
  const auto message = [&](std::string_view what) {
    std::string m = name.empty() ? std::string() : std::string(name) + ": ";
    return m + std::string(doing) + std::string(what);
  };
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return internal_error(message(" ran out of memory"));
  } catch (const std::exception& e) {
    return Error{kind, message(" failed: " + first_line(e.what()))};
  } catch (...) {
    return Error{kind, message(" failed")};
  }
}

}  // namespace shardkit
