// Facts about C++ identifiers that the spec's names must respect, shared by the front end
// (sema's name checks) and the back end (the names table).
#pragma once

#include <string_view>

namespace tltl {

/// True for the C++ keywords (C++20, alternative operator spellings included).
bool IsCppKeyword(std::string_view name);

}  // namespace tltl
