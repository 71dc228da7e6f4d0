# The Python package nhms, assembled in <build>/python/nhms/ (PYTHONPATH=<build>/python): the
# module _nhms, the package's Python sources and stubs beside it, and lcm-gen's message types
# (lcm_types/, whose __init__.py starts from python/nhms/__init__.py). `pip install .`
# (pyproject.toml, scikit-build-core) builds the target nhms_python and installs its component.
pybind11_add_module(_nhms
  _nhms/module.cc
  _nhms/errors.cc
  _nhms/plant_bindings.cc
  _nhms/controller_bindings.cc
  _nhms/python_controller.cc
  _nhms/run_bindings.cc
  _nhms/sweep_bindings.cc)
target_link_libraries(_nhms PRIVATE nhms::core nhms::plant nhms::control nhms::nodes
                        nhms::experiment nhms::figures nhms::sweep nlohmann_json::nlohmann_json)
set(NHMS_PYTHON_PACKAGE_DIR ${NHMS_LCM_PYTHON_DIR}/nhms)
set_target_properties(_nhms PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${NHMS_PYTHON_PACKAGE_DIR})
# lcm-gen writes the package's __init__.py; the module lands after it.
add_dependencies(_nhms nhms_lcm_types_python)

set(NHMS_PYTHON_SOURCES _errors.py _files.py _plant.py _controllers.py _run.py _sweep.py
                          gym.py _nhms.pyi py.typed)
set(copied "")
foreach(source IN LISTS NHMS_PYTHON_SOURCES)
  add_custom_command(
    OUTPUT ${NHMS_PYTHON_PACKAGE_DIR}/${source}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/nhms/${source}
              ${NHMS_PYTHON_PACKAGE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nhms/${source} nhms_lcm_types_python
    VERBATIM)
  list(APPEND copied ${NHMS_PYTHON_PACKAGE_DIR}/${source})
endforeach()
add_custom_target(nhms_python ALL DEPENDS _nhms ${copied})

# The wheel (scikit-build-core sets SKBUILD): the package, and the models and configs its defaults
# name (nhms/data/, which __init__.py hands to the library, core/project_files.h).
if(SKBUILD)
  install(TARGETS _nhms LIBRARY DESTINATION nhms COMPONENT nhms_python)
  install(DIRECTORY ${NHMS_PYTHON_PACKAGE_DIR}/ DESTINATION nhms COMPONENT nhms_python
          FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed"
          PATTERN "__pycache__" EXCLUDE)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/config
          DESTINATION nhms/data COMPONENT nhms_python)
endif()
