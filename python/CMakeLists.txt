# The Python module pkm: python/pkm (the package, stubs) + python/src (the bindings over the
# library pkm::pkm: no algorithm of its own) -> build/python/pkm, importable with
# PYTHONPATH=build/python. Its tests (python/tests, pytest) run under CTest as python.pytest.
set(PKM_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/pkm)
file(GLOB PKM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation of the module (the library is not built with it) and no strip
pybind11_add_module(pkm_python MODULE NO_EXTRAS ${PKM_PYTHON_SOURCES})
set_target_properties(pkm_python PROPERTIES OUTPUT_NAME _pkm LIBRARY_OUTPUT_DIRECTORY ${PKM_PYTHON_PACKAGE}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(pkm_python PRIVATE pkm::pkm pkm_warnings)
target_compile_definitions(pkm_python PRIVATE PKM_VERSION="${PROJECT_VERSION}")
# the pure-Python part of the package, copied next to the compiled module (re-copied on change)
file(GLOB PKM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pkm/*)
foreach(f ${PKM_PYTHON_FILES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${PKM_PYTHON_PACKAGE}/${n} COPYONLY)
endforeach()

if(PKM_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE pkm_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(pkm_no_pytest)
    message(WARNING "python3-pytest or python3-numpy not found for ${Python_EXECUTABLE}: python.pytest is not "
                    "registered (run scripts/setup.sh)")
  else()
    # -p no:cacheprovider: nothing written into the source tree
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python.pytest PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PKM_BIN=$<TARGET_FILE:pkm_cli>;MPLBACKEND=Agg;OMP_NUM_THREADS=2"
      TIMEOUT 900)
  endif()
endif()
