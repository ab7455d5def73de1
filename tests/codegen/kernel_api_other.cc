// A second translation unit that includes the same generated headers: they must link.
#include <cstddef>

#include "task1.hpp"
#include "task2.hpp"
#include "truncated.hpp"

double OtherTranslationUnitTask1(const double* states, std::size_t n) {
  return task1::phi1(states, n);
}
