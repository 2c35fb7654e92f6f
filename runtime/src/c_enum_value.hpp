#pragma once
// An enum a C caller filled in, as the int it holds. C lets any int through
// an enum type; C++ may not even read a value outside the enumeration's range
// as the enum (UBSan flags it), so the bytes are read as an int.
#include <cstring>

namespace sptune::runtime {

template <class Enum>
int c_enum_value(const Enum& e) {
  static_assert(sizeof(Enum) == sizeof(int), "a C enum of this ABI is an int");
  int value = 0;
  std::memcpy(&value, &e, sizeof value);
  return value;
}

}  // namespace sptune::runtime
