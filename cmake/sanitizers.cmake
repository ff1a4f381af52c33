# MAVSTACK_SANITIZE: a comma list of sanitizers for the project's own code, e.g. "address,undefined" or
# "thread" (scripts/sanitizers.sh builds both). Third-party libraries (Fast DDS, yaml-cpp, ...) stay
# uninstrumented; tests/sanitizers/ has the suppressions for findings inside them.
set(MAVSTACK_SANITIZE "" CACHE STRING "Sanitizers for the project's code: address,undefined or thread (empty: none)")
if(MAVSTACK_SANITIZE)
  string(REPLACE "," ";" mavstack_sanitizers "${MAVSTACK_SANITIZE}")
  if("thread" IN_LIST mavstack_sanitizers AND ("address" IN_LIST mavstack_sanitizers OR "leak" IN_LIST mavstack_sanitizers))
    message(FATAL_ERROR "MAVSTACK_SANITIZE: thread cannot be combined with address or leak")
  endif()
  # The stack traces of the reports need frame pointers; UB must fail the test, not only print.
  set(mavstack_sanitize_flags -fsanitize=${MAVSTACK_SANITIZE} -fno-omit-frame-pointer)
  if("undefined" IN_LIST mavstack_sanitizers)
    list(APPEND mavstack_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "${mavstack_sanitize_flags}")
  string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${CMAKE_REQUIRED_FLAGS}")
  set(CMAKE_REQUIRED_LINK_OPTIONS ${mavstack_sanitize_flags})
  check_cxx_source_compiles("int main() { return 0; }" MAVSTACK_SANITIZE_LINKS)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT MAVSTACK_SANITIZE_LINKS)
    message(FATAL_ERROR "MAVSTACK_SANITIZE=${MAVSTACK_SANITIZE}: ${CMAKE_CXX_COMPILER} cannot build with "
                        "${mavstack_sanitize_flags} (with clang-14 on Debian: apt-get install libclang-rt-14-dev)")
  endif()
  add_compile_options(${mavstack_sanitize_flags})
  add_link_options(${mavstack_sanitize_flags})
  message(STATUS "mavstack: sanitizers ${MAVSTACK_SANITIZE}")
endif()
