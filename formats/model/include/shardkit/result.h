// Result<T>: a value or an error message. No exception crosses a library boundary;
// every public entry point of formats/, libfracture/ and libsim/ returns one of these.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace shardkit {

enum class ErrorKind {
  Input,     // the user's file or arguments are wrong: exit code 2
  Internal,  // a bug in our code: exit code 1
  Resource,  // the machine ran out of something (memory) for a sane request: exit code 3
};

struct Error {
  ErrorKind kind = ErrorKind::Input;
  std::string message;  // one line, names the file where there is one
};

inline Error input_error(std::string message) { return {ErrorKind::Input, std::move(message)}; }
inline Error internal_error(std::string message) {
  return {ErrorKind::Internal, std::move(message)};
}
inline Error resource_error(std::string message) { return {ErrorKind::Resource, std::move(message)}; }

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(state_); }
  const T& value() const { return std::get<0>(state_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

// A Result with no value.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace shardkit
