#pragma once
// What every operator value shares: a name (for study files and command lines), parameters
// listed once as (key, member) pairs so readers and writers need no per-operator code, and a
// validate() that names the bad parameter. Each family is a std::variant of its operators
// (selection.hpp, replacement.hpp, crossover.hpp, mutation.hpp): a new operator is one struct
// and one more alternative.
#include <array>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

namespace genetic {

// One parameter of operator Op: its key (a study file's key too) and the member holding it.
template <class Op, class T>
struct Parameter {
  constexpr Parameter(std::string_view k, T Op::*m) : key(k), member(m) {}
  std::string_view key;
  T Op::*member;
};

// Calls f(key, value) for every parameter of op (const or not).
template <class Op, class F>
void for_each_parameter(Op& op, F&& f) {
  std::apply([&](const auto&... p) { (f(p.key, op.*(p.member)), ...); }, std::remove_const_t<Op>::parameters());
}

// Throws std::invalid_argument "genetic::Options: FIELD must be EXPECTED, got GOT".
template <class T>
void require(bool ok, std::string_view field, std::string_view expected, const T& got) {
  if (ok) return;
  std::ostringstream message;
  message << "genetic::Options: " << field << " must be " << expected << ", got " << got;
  throw std::invalid_argument(message.str());
}

inline std::string up_to(std::size_t population) {
  return "between 1 and population_size (" + std::to_string(population) + ")";
}

// false for NaN and infinities.
inline bool finite_non_negative(double x) { return x >= 0.0 && x <= 1e300; }

template <class T>
struct is_variant : std::false_type {};
template <class... Ts>
struct is_variant<std::variant<Ts...>> : std::true_type {};

// The name of an operator value, e.g. name(Crossover{Sbx{}}) == "sbx".
template <class... Ops>
constexpr std::string_view name(const std::variant<Ops...>& op) {
  return std::visit([](const auto& o) { return o.name; }, op);
}

// The names of a family's operators, in the variant's order.
template <class Variant>
constexpr auto operator_names() {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    return std::array<std::string_view, sizeof...(I)>{std::variant_alternative_t<I, Variant>::name...};
  }(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// The value called `text` of an operator family (default parameters) or of an enumeration with
// a names() list; `what` names the setting in the error, e.g. parse<Crossover>("sbx",
// "crossover"). Throws std::invalid_argument listing the valid names.
template <class T>
T parse(std::string_view text, std::string_view what) {
  std::string valid;
  if constexpr (is_variant<T>::value) {
    T found;
    bool ok = false;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((text == std::variant_alternative_t<I, T>::name ? (found = std::variant_alternative_t<I, T>{}, ok = true)
                                                         : false),
       ...);
    }(std::make_index_sequence<std::variant_size_v<T>>{});
    if (ok) return found;
    for (std::string_view n : operator_names<T>()) valid += (valid.empty() ? "" : ", ") + std::string(n);
  } else {
    for (const auto& [n, v] : names(T{})) {
      if (n == text) return v;
      valid += (valid.empty() ? "" : ", ") + std::string(n);
    }
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(text) + "'; valid: " + valid);
}

// The name of an enumeration value with a names() list.
template <class Enum>
  requires std::is_enum_v<Enum>
constexpr std::string_view name(Enum value) {
  for (const auto& [n, v] : names(Enum{}))
    if (v == value) return n;
  return "?";
}

}  // namespace genetic
