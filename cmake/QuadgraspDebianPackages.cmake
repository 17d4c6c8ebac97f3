# Debian packages with CPack (`cpack --config <build>/CPackConfig.cmake`), one per component:
#   quadgrasp      the programs, and the bundled examples under /usr/share/doc/quadgrasp
#   quadgrasp-dev  headers, static libraries and the CMake package (find_package(quadgrasp))
# for the architecture this build tree compiles for (the default preset: amd64, aarch64: arm64).
# The packages' dependencies are written here, not found by dpkg-shlibdeps, which cannot read a
# cross build's programs; scripts/stages/70-package.sh checks them against the programs.

# Debian's name for the target architecture.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(QUADGRASP_DEB_ARCH amd64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(QUADGRASP_DEB_ARCH arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm" AND CMAKE_CXX_COMPILER MATCHES "gnueabihf")
  set(QUADGRASP_DEB_ARCH armhf)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(i.86)$")
  set(QUADGRASP_DEB_ARCH i386)
else()
  set(QUADGRASP_DEB_ARCH ${CMAKE_SYSTEM_PROCESSOR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME quadgrasp)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "quadgrasp")
set(CPACK_PACKAGE_CONTACT "quadgrasp maintainers <quadgrasp@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL programs dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${QUADGRASP_DEB_ARCH})
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/quadgrasp")

set(CPACK_DEBIAN_PROGRAMS_PACKAGE_NAME quadgrasp)
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_SECTION science)
# GCC 12's libstdc++ and Debian 12's C library: the programs need GLIBC_2.35 and
# GLIBCXX_3.4.30 at most (checked by the package stage).
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_DEPENDS "libc6 (>= 2.35), libstdc++6 (>= 12), libgcc-s1 (>= 3.0)")
# The first line is the synopsis, the rest the long description (no CPACK_PACKAGE_DESCRIPTION_SUMMARY:
# CPack would put it before each as a second synopsis).
string(CONCAT CPACK_DEBIAN_PROGRAMS_DESCRIPTION
    "real-time, fixed-memory grasp planner for parallel-jaw grippers\n"
    "quadgrasp plans a parallel-jaw grasp on one camera image of a planar part (the quadtree\n"
    "planner of Stanley, Wu and Gruver) and commands a CANopen CiA 402 gripper over SocketCAN.\n"
    "Programs: quadgrasp, quadgrasp-bench, quadgrasp-can-gripper, quadgrasp-gripper-sim.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME quadgrasp-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libstdc++-12-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_RECOMMENDS "cmake (>= 3.20), g++ (>= 4:12)")
string(CONCAT CPACK_DEBIAN_DEV_DESCRIPTION
    "grasp planner library: headers, static libraries and CMake package\n"
    "For programs that plan grasps with quadgrasp: find_package(quadgrasp) gives the targets\n"
    "quadgrasp::core, ::hal, ::host, ::canopen, ::gripper_sim and ::socketcan.")

include(CPack)
