#pragma once
// The inverse of an enum's to_string (found by argument-dependent lookup): the value
// among `all` whose name is `name`; throws lagat::Error naming the valid names otherwise.
#include <initializer_list>
#include <string>

#include "lagat/util/error.hpp"

namespace lagat {

template <class E>
E parse_enum_name(const std::string& name, std::initializer_list<E> all, const char* what) {
  std::string valid;
  for (E e : all) {
    if (name == to_string(e)) return e;
    valid += std::string(valid.empty() ? "" : ", ") + to_string(e);
  }
  throw Error(std::string("unknown ") + what + " '" + name + "' (valid: " + valid + ")");
}

}  // namespace lagat
