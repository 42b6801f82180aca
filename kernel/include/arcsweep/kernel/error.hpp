#pragma once
// The one error channel of the public boundary: a typed error with where it happened.
#include <optional>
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

/// Either a value or an Error. Minimal on purpose (C++17 has no std::expected). value(), ->
/// and * on an error throw std::bad_variant_access.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}      // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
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
  std::variant<T, Error> v_;
};

}  // namespace arcsweep
