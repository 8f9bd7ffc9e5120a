// Expected<T>: a value or an Error, for operations at the edges (files,
// devices) that must report what went wrong instead of aborting.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace nadir {

// What went wrong, phrased for a person: "cloud.ppm: line 1042: expected 9
// numbers, found 7". Always names the thing (file, device) it is about.
struct Error {
  std::string message;
};

template <typename T>
class Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}
  Expected(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

// For operations that return nothing but can fail.
struct Ok {};
using Status = Expected<Ok>;

}  // namespace nadir
