# One INTERFACE target carrying the project's warning flags (pbrt's
# pbrt_warnings). Linked PRIVATE by every marea target, never exported.
add_library(marea_warnings INTERFACE)
if(MSVC)
  target_compile_options(marea_warnings INTERFACE /W4)
  if(MAREA_WARNINGS_AS_ERRORS)
    target_compile_options(marea_warnings INTERFACE /WX)
  endif()
else()
  target_compile_options(marea_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough)
  if(MAREA_WARNINGS_AS_ERRORS)
    target_compile_options(marea_warnings INTERFACE -Werror)
  endif()
  # GCC 12 at -O3 reports -Wrestrict/-Wstringop-overflow false positives from
  # inside libstdc++'s std::string operator+ (GCC PR105329, PR105651); they
  # name no line of ours, so they stay warnings rather than errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(marea_warnings INTERFACE -Wno-error=restrict -Wno-error=stringop-overflow)
  endif()
endif()
