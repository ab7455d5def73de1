// Status and StatusOr: errors as values for the tltl runtime API.
#ifndef TLTL_RUNTIME_STATUS_H_
#define TLTL_RUNTIME_STATUS_H_

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace tltl::rt {

/// The outcome of an operation: ok, or an error with a human-readable message.
class Status {
 public:
  /// An ok status.
  Status() = default;

  /// Returns an ok status.
  static Status Ok() { return Status(); }
  /// Returns an error status carrying `message` (which must not be empty).
  static Status Error(std::string message) { return Status(std::move(message)); }

  /// Returns true when there is no error.
  bool ok() const { return !error_; }
  /// Returns the error message; empty when ok().
  const std::string& message() const { return message_; }

 private:
  explicit Status(std::string message) : error_(true), message_(std::move(message)) {}

  bool error_ = false;
  std::string message_;
};

/// A value of type T, or the error that prevented producing it.
template <class T>
class StatusOr {
 public:
  /// Holds `value`.
  StatusOr(T value) : value_(std::move(value)) {}  // NOLINT(runtime/explicit)
  /// Holds the error `status`; `status` must not be ok.
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT(runtime/explicit)
    assert(!status_.ok());
  }

  /// Returns true when a value is held.
  bool ok() const { return value_.has_value(); }
  /// Returns the error (an ok status when a value is held).
  const Status& status() const { return status_; }

  /// Returns the held value; must only be called when ok().
  const T& value() const& {
    assert(ok());
    return *value_;
  }
  /// Returns the held value; must only be called when ok().
  T& value() & {
    assert(ok());
    return *value_;
  }
  /// Moves the held value out; must only be called when ok().
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_STATUS_H_
