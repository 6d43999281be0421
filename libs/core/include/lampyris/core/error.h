#pragma once
// Errors are values: readers and factories return Result<T>. apps/ turns an Error into one
// line on stderr ("file:line:col: what") and exit code 2. Assertions are for programmer bugs.
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace lampyris {

struct Error {
  std::string file;     // empty when the error is not about a file
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  std::string message;  // "found X, expected Y"

  // "file:line:col: message", omitting what is unknown.
  [[nodiscard]] std::string toString() const;
  // Prefix context as the error propagates outward ("while reading lamp.yaml: ...").
  [[nodiscard]] Error withContext(const std::string& context) const;
};

[[nodiscard]] Error makeError(std::string file, int line, std::string message);

// An option out of range, for the options structs' validate(): "found <field> <value>,
// expected <bound>".
[[nodiscard]] Error optionOutOfRange(const std::string& field, double value, const std::string& bound);

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  [[nodiscard]] const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  [[nodiscard]] bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace lampyris

// Propagate an error from an expression returning Result<T>/Status.
#define LAMPYRIS_TRY(expr)                                 \
  do {                                                     \
    auto&& lampyris_try_ = (expr);                         \
    if (!lampyris_try_.ok()) return lampyris_try_.error(); \
  } while (0)

// Declare-and-assign from a Result<T>, or return its error:
//   LAMPYRIS_ASSIGN_OR_RETURN(auto mesh, readMeshFile(path));   // mesh is the T, not the Result
// `decl` is any declaration or lvalue (`auto x`, `const double v`, `field.x`); the expression may
// hold commas. Expands to statements, so it cannot be the body of an unbraced `if`.
#define LAMPYRIS_ASSIGN_OR_RETURN(decl, ...) \
  LAMPYRIS_ASSIGN_OR_RETURN_IMPL_(LAMPYRIS_CONCAT_(lampyris_result_, __LINE__), decl, __VA_ARGS__)
#define LAMPYRIS_ASSIGN_OR_RETURN_IMPL_(tmp, decl, ...) \
  auto tmp = (__VA_ARGS__);                             \
  if (!tmp.ok()) return tmp.error();                    \
  decl = std::move(tmp).value()
#define LAMPYRIS_CONCAT_(a, b) LAMPYRIS_CONCAT_INNER_(a, b)
#define LAMPYRIS_CONCAT_INNER_(a, b) a##b
