#pragma once
// The one error channel of the public boundary: a typed error with where it happened.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace arcsweep {

struct Error {
  enum class Kind { Io, Syntax, Value, Degenerate, Unsupported, Internal };
  Kind kind = Kind::Internal;
  std::string message;  ///< what is wrong, without the location
  std::string file;     ///< file name or "<input>"; empty if not from a file
  long line = 0;        ///< 1-based line, 0 if not known

  /// "FILE:LINE: message" (or "FILE: message", or "message").
  std::string to_string() const {
    std::string s;
    if (!file.empty()) {
      s += file;
      if (line > 0) s += ":" + std::to_string(line);
      s += ": ";
    }
    return s + message;
  }
};

/// What value(), * and -> of a Result holding an error throw: a programming error (check ok()
/// first), carrying the error (what() is its to_string()).
class BadResultAccess : public std::logic_error {
 public:
  explicit BadResultAccess(Error e) : std::logic_error(e.to_string()), error_(std::move(e)) {}
  const Error& error() const noexcept { return error_; }

 private:
  Error error_;
};

/// Either a value or an Error: what every fallible entry point of the library returns (functions
/// with nothing to return on success return std::optional<Error>, empty on success). Minimal on
/// purpose (C++17 has no std::expected). value(), -> and * on an error throw BadResultAccess.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}      // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(checked()); }
  const T& value() const& { return std::get<0>(checked()); }
  T&& value() && { return std::get<0>(std::move(checked())); }
  const Error& error() const { return std::get<1>(v_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  /// The value, or `fallback` when this holds an error.
  template <class U>
  T value_or(U&& fallback) const& {
    return ok() ? value() : static_cast<T>(std::forward<U>(fallback));
  }

 private:
  std::variant<T, Error>& checked() {
    if (!ok()) throw BadResultAccess(error());
    return v_;
  }
  const std::variant<T, Error>& checked() const {
    if (!ok()) throw BadResultAccess(error());
    return v_;
  }
  std::variant<T, Error> v_;
};

}  // namespace arcsweep
