# cmake -DHEADERS="a.hpp;b.hpp" -P LcmGenStringCheck.cmake
#
# Makes lcm-gen 1.3.1's C++ decode refuse a string whose length field is below 1. The generated
# decode checks only that the length fits the buffer, then copies `length - 1` bytes: a length of
# INT32_MIN overflows that subtraction (undefined behaviour; in practice a 2 GB read past the
# buffer: one 55-byte packet on a project channel crashed the receiver), and 0 or a negative
# length made std::string throw. A valid length always counts the terminating NUL, so >= 1.
# Run on the headers right after lcm-gen; fails if a header has a string but not the check it
# patches, so a different lcm-gen is noticed rather than left unpatched.

foreach(header IN LISTS HEADERS)
  file(READ "${header}" text)
  string(REGEX MATCHALL "if\\(__[A-Za-z0-9_]+_len__ > maxlen - pos\\) return -1;" checks "${text}")
  string(REGEX MATCHALL "std::string|\\.assign\\(" strings "${text}")
  if(strings AND NOT checks)
    message(FATAL_ERROR "${header}: a string field without lcm-gen 1.3.1's length check to patch")
  endif()
  string(REGEX REPLACE "if\\(__([A-Za-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
                       "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" text "${text}")
  file(WRITE "${header}" "${text}")
endforeach()
