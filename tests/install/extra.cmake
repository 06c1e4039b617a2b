# The installed headers are the public API and nothing else: `cmake --install` into a folder of
# the build, then no installed header may be a private one (detail/, sweep/detail.hpp,
# report/study.hpp), and the installed headers must compile against the installed tree alone
# (with Eigen, the one dependency the public headers use).
get_target_property(FF_INSTALL_EIGEN Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME install.only_public_headers
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DCXX=${CMAKE_CXX_COMPILER}
    "-DEIGEN=${FF_INSTALL_EIGEN}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-check
    -P ${CMAKE_CURRENT_LIST_DIR}/check.cmake)
