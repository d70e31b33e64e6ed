#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

/// `key` under `table`: "table.key", "table[1]" for an index, the one of them that is not empty.
std::string Join(std::string_view table, std::string_view key) {
  if (table.empty()) return std::string(key);
  if (key.empty()) return std::string(table);
  std::string out(table);
  if (key.front() != '[') out += '.';
  out += key;
  return out;
}

std::string_view Joint(ValidationError::Form form) {
  return form == ValidationError::Form::kClause ? " " : ": ";
}

std::string Compose(const ValidationError::Parts& p) {
  const std::string subject = Join(p.owner, p.key);
  std::string out = subject;
  if (!p.value.empty()) out = subject.empty() ? p.value : subject + " = " + p.value;
  if (out.empty()) return p.problem;
  out += Joint(p.form);
  out += p.problem;
  return out;
}

}  // namespace

ValidationError::ValidationError(Parts parts)
    : std::invalid_argument(Compose(parts)), parts_(std::move(parts)) {}

ValidationError::ValidationError(std::string key, std::string value, std::string problem)
    : ValidationError(Parts{.key = std::move(key),
                            .value = std::move(value),
                            .problem = std::move(problem),
                            .form = Form::kRequirement,
                            .owner = {}}) {}

ValidationError ValidationError::WithPrefix(std::string_view table) const {
  if (table.empty()) return *this;
  Parts parts = parts_;
  parts.key = Join(table, parts_.key);
  parts.owner.clear();
  return ValidationError(std::move(parts));
}

std::string ValidationError::Detail() const {
  if (parts_.value.empty()) return parts_.problem;
  std::string out = "value " + parts_.value;
  out += Joint(parts_.form);
  out += parts_.problem;
  return out;
}

}  // namespace suspsim
