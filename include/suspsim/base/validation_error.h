#pragma once
/// @file validation_error.h
/// The error every Validate() function throws: the key at fault, its value and what is wrong,
/// kept as separate parts. A caller that knows where the validated table sits adds its path
/// (WithPrefix, ValidateIn), so the scenario loader receives the full dotted file key and looks
/// up its line instead of reading the key back out of a message.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace suspsim {

/// A value that a Validate() function rejects. It is a std::invalid_argument, and what() is
/// composed once, when the error is made, from the parts:
///
///     k1_per_s = -5: must be finite and > 0                  (a requirement)
///     faults.heave[0].end_s = 5 is not after start_s = 10    (a clause)
///     sensors: noise and delay act on sampled measurements; ...   (no value)
class ValidationError : public std::invalid_argument {
 public:
  /// How the problem reads after the key and value.
  enum class Form {
    kRequirement,  ///< after a colon: "= -5: must be finite and > 0"
    kClause,       ///< going on with the sentence: "= 0 is invalid; allowed: finite and > 0"
  };

  struct Parts {
    /// Dotted, relative to the table validated ("k1_per_s", "heave.beta_lower", "pitch[1]");
    /// empty when the table as a whole is at fault.
    std::string key{};
    /// The offending value as text; empty when no single value is at fault.
    std::string value{};
    /// What is wrong and what is allowed ("must be finite and > 0").
    std::string problem{};
    Form form{Form::kRequirement};
    /// What what() puts before the key while no enclosing table has been named: a type
    /// ("Iso8608Spec") or the table's name in a scenario ("simulation"). WithPrefix drops it.
    std::string owner{};
  };

  explicit ValidationError(Parts parts);
  /// A requirement: "key = value: problem" (without a value, "key: problem").
  ValidationError(std::string key, std::string value, std::string problem);

  const std::string& key() const noexcept { return parts_.key; }
  const std::string& value() const noexcept { return parts_.value; }
  const std::string& problem() const noexcept { return parts_.problem; }
  Form form() const noexcept { return parts_.form; }
  const std::string& owner() const noexcept { return parts_.owner; }

  /// The same error seen from the table that holds the validated one under `table` (itself a
  /// dotted path, e.g. "controller.afppf_ftc"): the key becomes "table.key" ("table[1]" for a
  /// key "[1]", "table" for an empty key) and the owner is dropped. An empty `table` changes
  /// nothing.
  [[nodiscard]] ValidationError WithPrefix(std::string_view table) const;

  /// The message without its key, as "FILE:LINE: key: ..." ends: "value -5: must be finite and
  /// > 0", "value 5 is not after start_s = 10", or the problem alone when there is no value.
  std::string Detail() const;

 private:
  Parts parts_;
};

/// Calls `validate()`; a ValidationError it throws leaves under `table` (WithPrefix).
template <class F>
void ValidateIn(std::string_view table, F&& validate) {
  try {
    std::forward<F>(validate)();
  } catch (const ValidationError& e) {
    throw e.WithPrefix(table);
  }
}

}  // namespace suspsim
