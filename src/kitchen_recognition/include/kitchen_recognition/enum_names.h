// The names the enums of the model files are written as: one table per enum
// (value, name) and the three look-ups every enum needs, instead of a switch
// and an if-chain per enum.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace kitchen_recognition
{
template <class Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, const char*>, N>;

/// The name of `value`; the first entry's name for a value not in the table.
template <class Enum, std::size_t N>
const char* nameOf(Enum value, const EnumNames<Enum, N>& names)
{
  for (const auto& [v, name] : names)
    if (v == value)
      return name;
  return names.front().second;
}

/// The value called `name`, or nothing.
template <class Enum, std::size_t N>
std::optional<Enum> valueNamed(const std::string& name, const EnumNames<Enum, N>& names)
{
  for (const auto& [v, n] : names)
    if (name == n)
      return v;
  return std::nullopt;
}

/// "a, b, c": the names of the table, for an error message.
template <class Enum, std::size_t N>
std::string knownNames(const EnumNames<Enum, N>& names)
{
  std::string list;
  for (const auto& entry : names)
    list += (list.empty() ? "" : ", ") + std::string(entry.second);
  return list;
}

/// The value called `name`; throws `Error` "unknown <what> '<name>' (known: a, b, ...)"
/// for another name.
template <class Error, class Enum, std::size_t N>
Enum requireValueNamed(const std::string& name, const EnumNames<Enum, N>& names, const std::string& what)
{
  if (const auto value = valueNamed(name, names))
    return *value;
  throw Error("unknown " + what + " '" + name + "' (known: " + knownNames(names) + ")");
}

}  // namespace kitchen_recognition
