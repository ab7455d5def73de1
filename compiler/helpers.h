// The helper code of the generated headers, embedded at build time from the real source files
// under compiler/helpers/ (cmake/EmbedHelpers.cmake): each is the text between the file's
// embed markers, copied into a header's `namespace detail` when a kernel uses it.
#pragma once

namespace tltl {

extern const char kHelperMinmax[];   // helpers/minmax.h: detail::min, max, min_fast, max_fast
extern const char kHelperSqrt[];     // helpers/sqrt.h: lane_sqrt, sqrt_lanes, scalar_sqrt
extern const char kHelperFma[];      // helpers/fma.h: mul_add, x * y + c (FMA where there is one)
extern const char kHelperGeneric[];  // helpers/generic.h: gv, gbuf, hard/soft/tape contexts

}  // namespace tltl
