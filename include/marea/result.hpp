// marea/result.hpp -- recoverable failures as values (tier 2 of the house
// error style): a Result<T> holds either a T or an Error saying why.
//
// What it does NOT do: it never throws and never logs by itself; functions
// that return a Result also log the same Error through their Logger.
//
// Usage:
//   marea::Result<marea::Ocean> r = marea::Ocean::create(desc, log);
//   if (!r) { show(r.error().message); return; }
//   r->update(t);                                   // the value, once checked
//   marea::Result<void> ok = marea::validate(desc.spectrum);  // success or an Error
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace marea {

struct Error {
  std::string id;       // stable id, same as the log message id
  std::string message;  // names the input and the reason
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}      // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { assert(ok() && "Result::value() on an error"); return std::get<T>(state_); }
  const T& value() const& { assert(ok() && "Result::value() on an error"); return std::get<T>(state_); }
  T&& value() && { assert(ok() && "Result::value() on an error"); return std::get<T>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { assert(!ok() && "Result::error() on a value"); return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit by design
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { assert(!ok_ && "Result::error() on success"); return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace marea
