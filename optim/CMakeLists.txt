# The outer design-study layer: design variables, objectives, drivers (NLopt, Ipopt, DOE,
# ε-constraint, pagmo's NSGA-II), Pareto fronts, recorder.
file(GLOB BLADESAIL_OPTIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bladesail_optim ${BLADESAIL_OPTIM_SOURCES})
target_include_directories(bladesail_optim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bladesail_optim
  PUBLIC bladesail
  PRIVATE NLopt::nlopt PkgConfig::IPOPT Pagmo::pagmo SQLite::SQLite3 OpenMP::OpenMP_CXX)
