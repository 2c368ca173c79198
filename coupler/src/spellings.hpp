// The spellings of an enum's values in the case file, on the wire or in a
// status report: a table of (spelling, value) pairs, looked up both ways. The
// edges (settings parse, message encode/decode) convert through these; the
// code between them compares enums.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace cosim {

template <class E>
using Spelling = std::pair<const char*, E>;

// The spelling of `value` in `table`; `otherwise` for a value it lacks.
template <class Table, class E>
const char* spelling_of(const Table& table, E value, const char* otherwise = "") {
  for (const auto& [name, v] : table)
    if (v == value) return name;
  return otherwise;
}

// The value `name` spells in `table`; nullopt for a name it lacks.
template <class Table>
auto value_of(const Table& table, const std::string& name) -> std::optional<decltype(std::begin(table)->second)> {
  for (const auto& [spelling, value] : table)
    if (name == spelling) return value;
  return std::nullopt;
}

}  // namespace cosim
