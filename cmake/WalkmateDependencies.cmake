# Finds walkmate's dependencies (Debian 12 packages) and exposes each as an imported target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)          # Eigen3::Eigen
find_package(octomap 1.9 REQUIRED)                   # octomap, octomath
find_package(ccd REQUIRED)                           # ccd (libccd, FCL's GJK/EPA backend)
find_package(fcl 0.7 REQUIRED)                       # fcl
find_package(NLopt 2.7 REQUIRED)                     # NLopt::nlopt
find_package(yaml-cpp 0.7 REQUIRED)                  # yaml-cpp
find_package(PNG 1.6 REQUIRED)                       # PNG::PNG (libpng: PNG map images)
find_package(Threads REQUIRED)

# Debian's omplConfig.cmake appends Boost libraries (boost_system, ...) that Debian 12 does not
# ship, and it exports no target. libompl.so records its own Boost/ODE dependencies (DT_NEEDED),
# so we wrap just the library and its headers in an imported target.
find_path(WALKMATE_OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATH_SUFFIXES ompl-1.6 ompl-1.5 REQUIRED)
find_library(WALKMATE_OMPL_LIBRARY NAMES ompl REQUIRED)
find_package(Boost 1.70 REQUIRED)                    # OMPL's headers include Boost headers
if(NOT TARGET walkmate_ompl)
  add_library(walkmate_ompl SHARED IMPORTED GLOBAL)
  set_target_properties(walkmate_ompl PROPERTIES
    IMPORTED_LOCATION "${WALKMATE_OMPL_LIBRARY}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${WALKMATE_OMPL_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${WALKMATE_OMPL_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "Boost::headers;Eigen3::Eigen")
  add_library(walkmate::ompl ALIAS walkmate_ompl)
endif()
message(STATUS "walkmate: OMPL ${WALKMATE_OMPL_LIBRARY} (${WALKMATE_OMPL_INCLUDE_DIR})")
