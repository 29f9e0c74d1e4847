// Status and Result<T>: how core reports failure. No exception crosses the core API.
//
// A Status is a code plus a message that says what was expected and where, e.g.
// "decode: CLERS section claims 9000000 symbols, 1200 bytes remain".
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace sww {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // a caller's parameter is out of range
  kIoError,          // a file could not be opened, read or written
  kParseError,       // a mesh file is malformed
  kInvalidMesh,      // the mesh breaks a requirement (NaN, empty, non-manifold, ...)
  kCorruptData,      // an encoded stream fails a check (CRC, counts, symbols)
  kTruncated,        // an encoded stream ends early
  kUnsupported,      // unknown magic, future version or mode
  kRetileFailure,    // the retiler cannot continue at this edge length
  kCancelled,        // the caller asked to stop
  kInternal,         // a broken invariant of our own
};

const char* status_code_name(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return is_ok(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // Returns a copy whose message is prefixed with `context: `.
  Status with_context(const std::string& context) const {
    if (is_ok()) return *this;
    return Status(code_, context + ": " + message_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// A value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {}  // NOLINT: implicit by design

  bool is_ok() const { return value_.has_value(); }
  explicit operator bool() const { return is_ok(); }
  const Status& status() const { return status_; }

  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() & { return *value_; }
  const T& operator*() const& { return *value_; }

 private:
  std::optional<T> value_;
  Status status_ = Status(StatusCode::kInternal, "empty result");
};

}  // namespace sww

// Returns early from the enclosing function when `expr` (a Status) is not ok.
#define SWW_RETURN_IF_ERROR(expr)                 \
  do {                                            \
    ::sww::Status sww_status_ = (expr);           \
    if (!sww_status_.is_ok()) return sww_status_; \
  } while (false)
