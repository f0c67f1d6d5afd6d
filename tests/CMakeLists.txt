# Every tests/**/test_*.c is one test executable; every tests/**/test_*.sh is a
# CLI test run as `bash test.sh MAGLEV_BINARY SOURCE_DIR WORK_DIR`.
file(GLOB_RECURSE MAGLEV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.c)
foreach(src ${MAGLEV_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests
                             ${SUNDIALS_INCLUDE_DIR} ${LAPACKE_INCLUDE_DIR} ${FFTW_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE ${MAGLEV_WARNINGS})
  target_compile_definitions(${name} PRIVATE MG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             MG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE maglev ${SUNDIALS_LIBS} ${LAPACKE_LIB} ${OPENBLAS_LIB} ${FFTW_LIB})
  add_test(NAME ${group}.${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

file(GLOB_RECURSE MAGLEV_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.sh)
foreach(script ${MAGLEV_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  get_filename_component(dir ${script} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  # tests/long: studies of many minutes, only with -DMAGLEV_LONG_TESTS=ON (label long)
  if(group STREQUAL "long" AND NOT MAGLEV_LONG_TESTS)
    continue()
  endif()
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${group}.${name})
  add_test(NAME ${group}.${name}
           COMMAND bash ${script} $<TARGET_FILE:maglev_cli> ${CMAKE_SOURCE_DIR} ${work})
  # the interpreter with numpy, h5py, scipy (Debian's: docs/python.md); the
  # MPI launcher of a build with MPI (empty without); exit code 77: skipped
  set(env "MAGLEV_MPIEXEC=${MAGLEV_MPIEXEC}")
  if(MAGLEV_PYTHON_EXECUTABLE)
    list(APPEND env "MAGLEV_PYTHON=${MAGLEV_PYTHON_EXECUTABLE}")
  endif()
  set_tests_properties(${group}.${name} PROPERTIES ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
  if(group STREQUAL "long")
    set_tests_properties(${group}.${name} PROPERTIES LABELS long TIMEOUT 7200)
  endif()
endforeach()

# The shipped Monte-Carlo study (scripts/cme_sweep_study.sh, docs/cme-validation.md
# "Monte Carlo over irregularity seeds"): hours of CPU, so only on request:
#   ctest -C study -L study      (STUDY_FULL=1 in the environment: the full grid)
add_test(NAME study.cme_sweep CONFIGURATIONS study
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/cme_sweep_study.sh $<TARGET_FILE:maglev_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/work/study.cme_sweep ${CMAKE_CURRENT_BINARY_DIR}/work/study.cme_sweep/figures)
set_tests_properties(study.cme_sweep PROPERTIES LABELS study TIMEOUT 43200
                     ENVIRONMENT "MAGLEV_PYTHON=${MAGLEV_PYTHON_EXECUTABLE}")

# the Python module: tests/python/test_*.py through pytest, one test per file
if(MAGLEV_PYTHON_FOUND)
  execute_process(COMMAND ${MAGLEV_PYTHON_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE MG_HAVE_PYTEST OUTPUT_QUIET ERROR_QUIET)
  if(MG_HAVE_PYTEST EQUAL 0)
    file(GLOB MAGLEV_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(t ${MAGLEV_PY_TESTS})
      get_filename_component(name ${t} NAME_WE)
      set(work ${CMAKE_CURRENT_BINARY_DIR}/work/python.${name})
      file(MAKE_DIRECTORY ${work})
      add_test(NAME python.${name}
               COMMAND ${MAGLEV_PYTHON_EXECUTABLE} -m pytest -q -s -p no:cacheprovider
                       --basetemp=${work}/tmp ${t}
               WORKING_DIRECTORY ${work})
      set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${MAGLEV_PYTHON_BUILD_DIR};MAGLEV_SOURCE_DIR=${CMAKE_SOURCE_DIR};MAGLEV_CLI=$<TARGET_FILE:maglev_cli>;MPLBACKEND=Agg")
    endforeach()
  else()
    message(WARNING "pytest not found for ${MAGLEV_PYTHON_EXECUTABLE} (python3-pytest): no Python tests")
  endif()
endif()

# Long studies (label `long`, registered with -DMAGLEV_LONG_TESTS=ON, run by
# `ctest -L long`): the full forms of tests whose short forms run above.
if(MAGLEV_LONG_TESTS)
  add_test(NAME tr08.test_tr08_compare_62s COMMAND test_tr08_compare 62
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tr08.test_tr08_compare_62s PROPERTIES LABELS long TIMEOUT 7200)
endif()
