# seaflood_coupling: ship motion in the time domain (Cummins equation, radiation memory,
# floodwater models). SUNDIALS (CVODE) integrates the motion; NLopt fits the memory.
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(NLopt REQUIRED)

file(GLOB SEAFLOOD_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SEAFLOOD_COUPLING_SOURCES)
  add_library(seaflood_coupling STATIC ${SEAFLOOD_COUPLING_SOURCES})
  target_link_libraries(seaflood_coupling
    PUBLIC seaflood_seakeeping
    PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
            SUNDIALS::sunlinsoldense NLopt::nlopt Threads::Threads)
  if(TARGET seaflood_ns)
    target_link_libraries(seaflood_coupling PUBLIC seaflood_ns)
  endif()
endif()
