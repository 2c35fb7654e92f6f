#pragma once
// Config fields holding one of a fixed set of names ("rk4", "cvode_adams",
// ...) as an enum, parsed once when the document loads. The names are listed
// once, beside the enum, by a function `enum_names(E)` found by
// argument-dependent lookup:
//   enum class Colour { red, light_blue };
//   constexpr std::array<EnumName<Colour>, 2> enum_names(Colour) {
//     return {{{Colour::red, "red"}, {Colour::light_blue, "light_blue"}}};
//   }
// The loader refuses any other name at the field's key with a "did you mean"
// and the list, the saver writes the name back, the schema lists the names.
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sptune {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { *enum_names(e).begin() } -> std::convertible_to<const EnumName<E>&>;
};

// The name of `e` (every value of E is listed).
template <NamedEnum E>
std::string_view enum_name(E e) {
  for (const EnumName<E>& n : enum_names(E{}))
    if (n.value == e) return n.name;
  return "?";
}

// The value named `name`; nullopt when none is.
template <NamedEnum E>
std::optional<E> enum_from_name(std::string_view name) {
  for (const EnumName<E>& n : enum_names(E{}))
    if (n.name == name) return n.value;
  return std::nullopt;
}

// Every name, in the listed order.
template <NamedEnum E>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> all;
  for (const EnumName<E>& n : enum_names(E{})) all.emplace_back(n.name);
  return all;
}

}  // namespace sptune
