# nhms-tune (apps/nhms_tune.py) end to end with the build's nhms-sweep: better than its start,
# the same from its seed, resumed from its journal, bad input exit 2. pytest in the venv that
# runs nhms-tune; only where nhms-tune was built (apps/CMakeLists.txt), and not in a sanitizer
# build: the program under test is Python, the sweeps under it are the sweep tests' business.
if(NHMS_TUNE_PYTHON AND NOT NHMS_SANITIZE)
  add_test(NAME tune_program
    COMMAND ${NHMS_TUNE_PYTHON} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_tune.py)
  # PATH with the foreign LCM tools first, as every test (tests/CMakeLists.txt).
  set_tests_properties(tune_program PROPERTIES TIMEOUT 300 PROCESSORS 2 ENVIRONMENT
    "NHMS_TUNE=${CMAKE_BINARY_DIR}/bin/nhms-tune;NHMS_SWEEP=$<TARGET_FILE:nhms-sweep>"
    ENVIRONMENT_MODIFICATION "PATH=set:${NHMS_TEST_PATH}")
endif()
# The tuned configs of config/tuned/: stable on the tuning and held-out cases, better than the
# shipped config on both.
if(NHMS_TUNE_PYTHON AND NOT NHMS_SANITIZE)
  add_test(NAME tuned_configs
    COMMAND ${NHMS_TUNE_PYTHON} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_tuned_configs.py)
  set_tests_properties(tuned_configs PROPERTIES TIMEOUT 600 PROCESSORS 2 ENVIRONMENT
    "NHMS_SWEEP=$<TARGET_FILE:nhms-sweep>" ENVIRONMENT_MODIFICATION "PATH=set:${NHMS_TEST_PATH}")
endif()
