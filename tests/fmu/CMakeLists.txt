# The plant as an FMU (docs/fmu.md): its FMI functions in process (gtest), and the packed FMU as an
# importer sees it, through fmpy (validation, open loop against nhms-sim, closed loop against
# nhms-run, bad calls), run by the venv's python that cmake/Fmi.cmake found.
nhms_add_test(fmu_test SOURCES fmu_test.cc LIBS nhms_fmu)

# fmpy loads the FMU's library into a python without the sanitizers' runtime: release builds only.
if(NHMS_PYTHON_WITH_FMPY AND NOT NHMS_SANITIZE)
  add_test(NAME fmu_fmpy
    COMMAND ${NHMS_PYTHON_WITH_FMPY} ${CMAKE_CURRENT_SOURCE_DIR}/fmu_fmpy_test.py
            --bin ${CMAKE_BINARY_DIR}/bin --source ${CMAKE_SOURCE_DIR}
            --work ${CMAKE_CURRENT_BINARY_DIR}/fmu_fmpy)
  set_tests_properties(fmu_fmpy PROPERTIES TIMEOUT 300 ENVIRONMENT "PATH=${NHMS_TEST_PATH}")
endif()
