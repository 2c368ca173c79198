// One list of a part's state. A solver keeps what evolves from step to step in
// one aggregate struct and names its members once, in a visit function found
// by argument-dependent lookup:
//
//   struct FlowState { std::vector<double> u, v; double t = 0; };
//   template <class Field> void visit_state(FlowState& s, Field&& field) {
//     field("u", s.u), field("v", s.v), field("t_s", s.t);
//   }
//
// Everything that saves the state then follows from it:
// - the in-memory checkpoint of implicit coupling, and the repeat of a step,
//   are a copy of the struct and its assignment back (all members, by
//   construction; vectors reuse their storage);
// - the restart archive is archive_fields(a, s): the same visit with a
//   StateArchive, saving or loading each member under its name. A member that
//   is itself a struct with a visit_state, or a class with its own
//   archive(StateArchive&), is a scope of its own; enums are archived as
//   integers, std::arrays element by element.
//
// aggregate_field_count<S>() counts S's members at compile time, so a test
// asserts that the visit names every one: a member added to the struct and
// not to its visit is a failing test, not a restart that silently loses it.
#pragma once

#include "cosim/common/state_archive.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

namespace cosim {

namespace state_fields_detail {

// Converts to any member type in an unevaluated brace initialisation.
struct AnyMember {
  template <class T>
  operator T() const;  // never defined: only named in decltype
};
template <std::size_t>
using Any = AnyMember;

template <class T, class Indices, class = void>
struct BraceInitialisable : std::false_type {};
template <class T, std::size_t... I>
struct BraceInitialisable<T, std::index_sequence<I...>, std::void_t<decltype(T{Any<I>{}...})>> : std::true_type {};

template <class T, class = void>
struct IsArchiveField : std::false_type {};
template <class T>
struct IsArchiveField<T, std::void_t<decltype(std::declval<StateArchive&>().field(std::string(), std::declval<T&>()))>>
    : std::true_type {};

template <class T, class = void>
struct IsSelfArchiving : std::false_type {};
template <class T>
struct IsSelfArchiving<T, std::void_t<decltype(std::declval<T&>().archive(std::declval<StateArchive&>()))>>
    : std::true_type {};

template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};

}  // namespace state_fields_detail

// The number of members of the aggregate T (no base classes).
template <class T, std::size_t N = 0>
constexpr std::size_t aggregate_field_count() {
  static_assert(std::is_aggregate_v<T>, "aggregate_field_count: T must be an aggregate struct");
  if constexpr (state_fields_detail::BraceInitialisable<T, std::make_index_sequence<N + 1>>::value)
    return aggregate_field_count<T, N + 1>();
  else
    return N;
}

// The number of members visit_state(s, ...) names.
template <class S>
std::size_t visited_field_count(S& s) {
  std::size_t n = 0;
  visit_state(s, [&n](const char*, auto&) { ++n; });
  return n;
}

// One member saved into or loaded from `a` under `name` (see the top).
template <class T>
void archive_member(StateArchive& a, const std::string& name, T& member) {
  if constexpr (std::is_enum_v<T>) {
    long value = static_cast<long>(member);
    a.field(name, value);
    if (!a.saving()) member = static_cast<T>(value);
  } else if constexpr (state_fields_detail::IsArchiveField<T>::value) {
    a.field(name, member);
  } else if constexpr (state_fields_detail::IsStdArray<T>::value) {
    auto scope = a.scope(name);
    for (std::size_t k = 0; k < member.size(); ++k) archive_member(a, std::to_string(k), member[k]);
  } else if constexpr (state_fields_detail::IsSelfArchiving<T>::value) {
    auto scope = a.scope(name);
    member.archive(a);
  } else {
    auto scope = a.scope(name);
    visit_state(member, [&a](const char* n, auto& m) { archive_member(a, n, m); });
  }
}

// Every member of `s` that visit_state names, saved or loaded (a.saving()).
template <class S>
void archive_fields(StateArchive& a, S& s) {
  visit_state(s, [&a](const char* n, auto& m) { archive_member(a, n, m); });
}

}  // namespace cosim
