# Tests by library; the file name's prefix gives the CTest label:
# unit_*.cpp, verification_*.cpp (exact solutions, identities, convergence),
# regression_*.cpp, validation_*.cpp (published experiments, fast versions).
find_package(GTest REQUIRED)
include(GoogleTest)

function(seaflood_add_tests lib)
  foreach(label unit verification regression validation)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/${label}_*.cpp)
    if(srcs)
      set(exe test_${lib}_${label})
      add_executable(${exe} ${srcs})
      target_link_libraries(${exe} PRIVATE ${ARGN} GTest::gtest_main)
      target_compile_definitions(${exe} PRIVATE
        SEAFLOOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SEAFLOOD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/${lib}/data"
        SEAFLOOD_CLI="$<TARGET_FILE:seaflood>"
        SEAFLOOD_MPIEXEC="$<$<BOOL:${MPI_CXX_FOUND}>:${MPIEXEC_EXECUTABLE}>")
      # Label = the kind of test (ctest -L unit); the name starts with the library
      # (ctest -R "^ns[.]").
      gtest_discover_tests(${exe} TEST_PREFIX "${lib}." PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endfunction()

seaflood_add_tests(core seaflood_core)
seaflood_add_tests(seakeeping seaflood_seakeeping)
if(TARGET seaflood_ns)
  seaflood_add_tests(ns seaflood_ns)
endif()
if(TARGET seaflood_coupling)
  seaflood_add_tests(coupling seaflood_coupling)
endif()
# Command-line tests (exit codes, no partial output) call the built seaflood binary.
seaflood_add_tests(tools seaflood_seakeeping)
