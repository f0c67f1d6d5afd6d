# Benchmarks: every bench/bench_*.c is one executable (not run by ctest).
file(GLOB MAGLEV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.c)
foreach(src ${MAGLEV_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${SUNDIALS_INCLUDE_DIR}
                             ${LAPACKE_INCLUDE_DIR} ${FFTW_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE ${MAGLEV_WARNINGS})
  target_compile_definitions(${name} PRIVATE MG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE maglev ${SUNDIALS_LIBS} ${LAPACKE_LIB} ${OPENBLAS_LIB} ${FFTW_LIB})
endforeach()

# bench/peers: the FE girder of a model as text for the SciPy/Octave peers
add_executable(peers_export_structure ${CMAKE_CURRENT_SOURCE_DIR}/peers/export_structure.c)
target_include_directories(peers_export_structure PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(peers_export_structure PRIVATE ${MAGLEV_WARNINGS})
target_link_libraries(peers_export_structure PRIVATE maglev ${SUNDIALS_LIBS} ${LAPACKE_LIB} ${OPENBLAS_LIB} ${FFTW_LIB})
