# Shared checks for the tests/app/*.cmake smoke scripts (include()d, not a
# test itself: the test glob is not recursive).

# Fails unless `path` is a PNG of exactly width x height. PNG: an 8-byte
# signature, then the IHDR chunk (length, "IHDR", width, height as
# big-endian 32-bit integers) -- bytes 16..23.
function(expect_png_size path width height)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "${path} was not written")
  endif()
  file(READ ${path} header LIMIT 24 HEX)
  string(SUBSTRING "${header}" 0 16 signature)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${path} is not a PNG (signature ${signature})")
  endif()
  string(SUBSTRING "${header}" 32 8 w_hex)
  string(SUBSTRING "${header}" 40 8 h_hex)
  math(EXPR w "0x${w_hex}")
  math(EXPR h "0x${h_hex}")
  if(NOT w EQUAL width OR NOT h EQUAL height)
    message(FATAL_ERROR "${path} is ${w}x${h}, expected ${width}x${height}")
  endif()
endfunction()

# Fails unless lo <= value <= hi (integers), naming `what`.
function(expect_between what value lo hi)
  if(NOT (value GREATER_EQUAL lo AND value LESS_EQUAL hi))
    message(FATAL_ERROR "${what} = ${value}, expected in [${lo}, ${hi}]")
  endif()
  message(STATUS "${what} = ${value} in [${lo}, ${hi}]")
endfunction()
