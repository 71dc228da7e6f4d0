include(GoogleTest)

# Every test runs with a foreign LCM's tools first on PATH: scripts named lcm-gen, lcm-logger,
# lcm-logplayer and lcm-spy that fail loudly. A test that started a tool from PATH rather than the
# configured LCM_LOGGER etc. (cmake/LCM.cmake) fails instead of silently using another LCM.
set(NHMS_FOREIGN_LCM_TOOLS ${CMAKE_BINARY_DIR}/foreign-lcm-tools)
foreach(tool IN ITEMS lcm-gen lcm-logger lcm-logplayer lcm-spy)
  file(WRITE ${NHMS_FOREIGN_LCM_TOOLS}/${tool}
       "#!/bin/sh\necho \"foreign ${tool} from PATH ($0): the tests must use the configured one\" >&2\nexit 97\n")
  file(CHMOD ${NHMS_FOREIGN_LCM_TOOLS}/${tool} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
       GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
set(NHMS_TEST_PATH "${NHMS_FOREIGN_LCM_TOOLS}:$ENV{PATH}")

# The build's own message key (XDG_CONFIG_HOME below), made here rather than by whichever program a
# test starts first: that one would say on stderr that it created the file, and tests read stderr.
set(NHMS_TEST_KEY ${CMAKE_BINARY_DIR}/test-config/nhms/key)
if(NOT EXISTS ${NHMS_TEST_KEY})
  string(RANDOM LENGTH 64 ALPHABET 0123456789abcdef test_key_digits)
  file(WRITE ${NHMS_TEST_KEY} "${test_key_digits}\n")
  file(CHMOD ${NHMS_TEST_KEY} PERMISSIONS OWNER_READ OWNER_WRITE)
endif()

# nhms_add_test(NAME [ALL_CORES] [WALL_CLOCK FILTER] [NOT_SANITIZED FILTER] SOURCES... LIBS...):
# one gtest executable,
# its tests registered with ctest. ALL_CORES: its tests keep every core busy (sweeps on all
# threads), so ctest -jN runs them alone, away from the tests that time real processes.
# WALL_CLOCK: the tests FILTER (a gtest filter) selects hold only if the machine gives real
# processes their CPU on time (a realtime rig's periods, the stock logger keeping up); labelled
# wall_clock, and scripts/test gives each of them up to three attempts (docs/testing.md).
# NOT_SANITIZED: the tests FILTER selects are not registered in a sanitizer build (too slow there).
cmake_host_system_information(RESULT NHMS_CORES QUERY NUMBER_OF_LOGICAL_CORES)
function(nhms_add_test name)
  cmake_parse_arguments(ARG "ALL_CORES" "WALL_CLOCK;NOT_SANITIZED" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" NHMS_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set(processors 1)
  if(ARG_ALL_CORES)
    set(processors ${NHMS_CORES})
  endif()
  # The programs a test starts by hand read the user's message key (transport/key_options.h):
  # the build's own, never the user's home. One variable per property: gtest_discover_tests
  # flattens PROPERTIES into a list, so a ';' inside a value would split it (and the properties
  # after it, LABELS among them, would be lost).
  set(properties TIMEOUT 300 PROCESSORS ${processors} ENVIRONMENT "PATH=${NHMS_TEST_PATH}"
    ENVIRONMENT_MODIFICATION "XDG_CONFIG_HOME=set:${CMAKE_BINARY_DIR}/test-config")
  if(ARG_WALL_CLOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_WALL_CLOCK}"
      PROPERTIES ${properties})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_WALL_CLOCK}"
      PROPERTIES ${properties} LABELS wall_clock)
  elseif(ARG_NOT_SANITIZED AND NHMS_SANITIZE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_NOT_SANITIZED}"
      PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(process)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(transport)
add_subdirectory(nodes)
add_subdirectory(experiment)
add_subdirectory(figures)
add_subdirectory(apps)
add_subdirectory(monitor)
add_subdirectory(robustness)
add_subdirectory(sweep)
add_subdirectory(analysis)
if(TARGET nhms_fmu)
  add_subdirectory(fmu)
endif()
add_subdirectory(datasheet)
add_subdirectory(identification)
add_subdirectory(tune)

# A fresh configure with the foreign tools first on PATH still finds LCM's own (cmake/LCM.cmake).
add_test(NAME build_ignores_foreign_lcm_tools
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-foreign-lcm-tools
          ${CMAKE_BINARY_DIR}/check-foreign-lcm-tools)
set_tests_properties(build_ignores_foreign_lcm_tools PROPERTIES TIMEOUT 300)

# No tracked file cites the specifications outside the repository; docs/ holds the project's own.
add_test(NAME doc_citations_stay_in_the_repository
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-doc-citations ${CMAKE_SOURCE_DIR})

# The install as an outside project uses it (scripts/check-install; README "Use it as a library").
# Not for a sanitizer build: its libraries need the sanitizer runtime, which a consumer's plain
# build does not link.
if(NOT NHMS_SANITIZE)
  add_test(NAME install_and_consume
    COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND}
            ${CMAKE_SOURCE_DIR}/scripts/check-install ${CMAKE_BINARY_DIR}
            ${CMAKE_BINARY_DIR}/check-install)
  set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)
endif()
# docs/results.md is generated (scripts/run-paper --results): it must match the code's paper digest
# and paper table.
add_test(NAME results_match_the_paper_digest
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-results $<TARGET_FILE:nhms-run>)
set_tests_properties(results_match_the_paper_digest PROPERTIES TIMEOUT 300)

# Every number of the paper scenario's traces and summaries against stored SHA-256 digests
# (tests/digest/paper.sha256 says how to update them when a change is meant to move numbers).
add_test(NAME paper_scenario_digest
  COMMAND ${CMAKE_COMMAND} -DNHMS_RUN=$<TARGET_FILE:nhms-run>
          -DDIGESTS=${CMAKE_CURRENT_SOURCE_DIR}/digest/paper.sha256
          -DWORK_DIR=${CMAKE_BINARY_DIR}/paper-digest -P ${CMAKE_CURRENT_SOURCE_DIR}/digest/paper_digest.cmake)
set_tests_properties(paper_scenario_digest PROPERTIES TIMEOUT 300 ENVIRONMENT "PATH=${NHMS_TEST_PATH}")

# Each room of src/nhms and each program links the rooms it includes and nothing more.
add_test(NAME rooms_link_what_they_include COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-room-links)
